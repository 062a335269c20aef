//! The pay-rate flags of the commands that compute the top-up cost (`plan`, `evaluate`): each
//! replaces one of the farm's stored rates (the Settings page) for this run only.

use clap::Args;
use importers::Fruit;

use crate::db::{Db, settings};
use crate::error::{Error, Result};
use crate::planning::PayRates;

/// Pay rates for this run instead of the stored ones.
#[derive(Debug, Args)]
pub struct PayArgs {
    /// The hourly minimum wage in pounds, e.g. `12.21` [default: the stored setting, else
    /// the UK National Living Wage from 1 April 2024, 11.44].
    #[arg(long, value_name = "POUNDS")]
    pub minimum_wage_per_h: Option<f64>,
    /// A fruit's piece rate in pounds per kg, e.g. `strawberry=0.85` (repeatable)
    /// [default: the stored setting, else strawberry 0.80, raspberry 2.00, blackberry 1.80,
    /// cherry 1.10].
    #[arg(long, value_name = "FRUIT=POUNDS", value_parser = parse_piece_rate)]
    pub piece_rate_per_kg: Vec<(Fruit, f64)>,
}

fn parse_piece_rate(text: &str) -> std::result::Result<(Fruit, f64), String> {
    let (fruit, rate) = text
        .split_once('=')
        .ok_or_else(|| format!("'{text}': write FRUIT=POUNDS, e.g. strawberry=0.85"))?;
    let fruit = Fruit::parse(fruit).ok_or_else(|| {
        format!("'{text}': '{fruit}' is not a fruit: strawberry, raspberry, blackberry or cherry")
    })?;
    let rate = rate
        .trim()
        .parse()
        .map_err(|_| format!("'{text}': the rate must be a number of pounds per kg"))?;
    Ok((fruit, rate))
}

impl PayArgs {
    /// `stored` with the rates these flags give replaced; rates with a problem are
    /// [`Error::Invalid`].
    pub fn over(&self, stored: &PayRates) -> Result<PayRates> {
        let mut pay = stored.clone();
        if let Some(wage) = self.minimum_wage_per_h {
            pay.minimum_wage_per_h = wage;
        }
        for &(fruit, rate) in &self.piece_rate_per_kg {
            pay.piece_rate_per_kg[fruit.index()] = rate;
        }
        match pay.problem() {
            Some(problem) => Err(Error::Invalid(problem)),
            None => Ok(pay),
        }
    }

    /// The farm's stored pay rates with these flags' replacements.
    pub async fn read(&self, db: &Db) -> Result<PayRates> {
        self.over(&settings::pay_rates(db).await?)
    }
}

/// How days are grouped into pay periods, as `--period` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PeriodName {
    /// Each day on its own.
    Day,
    /// Weeks starting on `--week-starts`.
    Week,
}

/// What the top-up is assessed over, as `--assess` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AssessName {
    /// Each clock record.
    Spell,
    /// Each day.
    Day,
    /// The whole pay period.
    Period,
}

impl AssessName {
    fn rule(self) -> crate::pay::Assessment {
        match self {
            AssessName::Spell => crate::pay::Assessment::Spell,
            AssessName::Day => crate::pay::Assessment::Day,
            AssessName::Period => crate::pay::Assessment::Period,
        }
    }
}

/// Options of `pay`.
#[derive(Debug, Args)]
pub struct PayCommandArgs {
    /// The first day to pay.
    #[arg(long, value_name = "D")]
    pub from: chrono::NaiveDate,
    /// The last day to pay.
    #[arg(long, value_name = "D")]
    pub to: chrono::NaiveDate,
    /// The pay period the minimum is assessed over when `--assess period`.
    #[arg(long, value_enum, default_value_t = PeriodName::Week)]
    pub period: PeriodName,
    /// The weekday a weekly pay period starts on.
    #[arg(long, value_name = "DAY", default_value = "mon")]
    pub week_starts: chrono::Weekday,
    /// What the piece pay is held against the minimum over: each clock record (spell), each
    /// day, or the whole pay period.
    #[arg(long, value_enum, default_value_t = AssessName::Day)]
    pub assess: AssessName,
    /// Write the payroll to this file: XLSX when its name ends in `.xlsx`, else CSV (one row
    /// per worker and period, then totals).
    #[arg(long, value_name = "FILE")]
    pub out: Option<std::path::PathBuf>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub pay: PayArgs,
}

/// `harvest pay`: every worker's hours, piece pay, minimum and top-up per pay period.
pub async fn run(database_url: &str, args: &PayCommandArgs) -> Result<()> {
    let request = crate::payroll::Request {
        from: args.from,
        to: args.to,
        period: match args.period {
            PeriodName::Day => crate::pay::PayPeriod::Day,
            PeriodName::Week => crate::pay::PayPeriod::Week(args.week_starts),
        },
        assessment: args.assess.rule(),
        minimum_wage_per_h: args.pay.minimum_wage_per_h,
    };
    let db = super::connect(database_url).await?;
    let rates = args.pay.read(&db).await?;
    let payroll = crate::payroll::load(&db, &request, &rates)
        .await
        .map_err(|e| match e {
            Error::Invalid(message) => Error::Invalid(format!("pay: {message}")),
            other => other,
        })?;
    db.close().await;
    if let Some(path) = &args.out {
        let xlsx = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xlsx"));
        let bytes = if xlsx {
            payroll.xlsx()?
        } else {
            payroll.csv()?
        };
        std::fs::write(path, bytes).map_err(|e| Error::io(path, e))?;
    }
    if args.json {
        return super::json_line(&payroll);
    }
    outln!(
        "{:<8} {:<22} {:<10} {:>7} {:>8} {:>9} {:>9} {:>8} {:>9}",
        "worker",
        "name",
        "period",
        "hours",
        "kg",
        "piece £",
        "min £",
        "top-up £",
        "total £"
    );
    for w in &payroll.workers {
        let kg: f64 = w.kg.values().sum();
        let mark = if w.hours_estimated { "*" } else { " " };
        outln!(
            "{:<8} {:<22} {:<10} {:>6.2}{mark} {:>8.1} {:>9} {:>9} {:>8} {:>9}",
            w.worker_id,
            w.name,
            w.period_start.to_string(),
            w.hours,
            kg,
            w.piece_pay.to_string(),
            w.minimum_pay.to_string(),
            w.topup.to_string(),
            w.total.to_string()
        );
    }
    let t = &payroll.totals;
    outln!(
        "{:<8} {:<22} {:<10} {:>7.2} {:>8} {:>9} {:>9} {:>8} {:>9}",
        "total",
        "",
        "",
        t.hours,
        "",
        t.piece_pay.to_string(),
        t.minimum_pay.to_string(),
        t.topup.to_string(),
        t.total.to_string()
    );
    let other: Vec<String> = crate::pay::Assessment::ALL
        .into_iter()
        .filter(|&a| a != payroll.assessment)
        .map(|a| {
            format!(
                "per {} £{}",
                crate::payroll::assessment_name(a),
                t.topup_by_assessment[&a]
            )
        })
        .collect();
    outln!(
        "Top-up assessed per {}; {} (* hours estimated from the scans).",
        crate::payroll::assessment_name(payroll.assessment),
        other.join(", ")
    );
    Ok(())
}
