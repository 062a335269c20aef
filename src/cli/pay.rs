//! The pay-rate flags of the commands that compute pay or the top-up cost (`plan`, `evaluate`,
//! `pay`): each replaces one of the farm's stored, dated rates (the Settings page) for this
//! run only; and `harvest pay` itself.

use chrono::NaiveDate;
use clap::Args;
use importers::Fruit;

use crate::db::{Db, settings};
use crate::error::{Error, Result};
use crate::pay::{PayPeriod, PayRules, PieceRate};
use crate::planning::PayRates;

/// Pay rates for this run instead of the stored ones.
#[derive(Debug, Args)]
pub struct PayArgs {
    /// One hourly minimum wage in pounds for every day, e.g. `12.21` [default: the farm's
    /// dated table (Settings), unless changed the UK National Living Wage in force each day].
    #[arg(long, value_name = "POUNDS")]
    pub minimum_wage_per_h: Option<f64>,
    /// A fruit's one piece rate in pounds per kg for every day, e.g. `strawberry=0.85`
    /// (repeatable) [default: the farm's dated rates (Settings), unless changed strawberry
    /// 0.80, raspberry 2.00, blackberry 1.80, cherry 1.10 per kg].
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

    /// The farm's pay rates in force on `date` with these flags' replacements.
    pub async fn read(&self, db: &Db, date: NaiveDate) -> Result<PayRates> {
        self.over(&settings::pay_rates_on(db, date).await?)
    }

    /// `rules` with these flags' replacements for every date: a wage flag is the one minimum
    /// for every day, a rate flag its fruit's one rate per kg.
    pub fn over_rules(&self, mut rules: PayRules) -> Result<PayRules> {
        let pence = |pounds: f64| (pounds * 100.0).round() as i64;
        if let Some(wage) = self.minimum_wage_per_h {
            if !(wage.is_finite() && wage > 0.0) {
                return Err(Error::Invalid(format!(
                    "the minimum wage must be more than £0 per hour, not {wage}"
                )));
            }
            rules.minimum_wage = vec![(NaiveDate::MIN, pence(wage))];
        }
        for &(fruit, rate) in &self.piece_rate_per_kg {
            if !(rate.is_finite() && rate >= 0.0) {
                return Err(Error::Invalid(format!(
                    "the {fruit} piece rate must be £0 per kg or more, not {rate}"
                )));
            }
            rules.piece_rates.retain(|(_, f, _)| *f != fruit);
            rules
                .piece_rates
                .insert(0, (NaiveDate::MIN, fruit, PieceRate::per_kg(pence(rate))));
        }
        Ok(rules)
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

/// The payroll file's format, as `--format` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PayrollFormat {
    /// Comma-separated text.
    Csv,
    /// An Excel workbook.
    Xlsx,
}

/// Options of `pay`.
#[derive(Debug, Args)]
pub struct PayCommandArgs {
    /// The first day to pay.
    #[arg(long, value_name = "D")]
    pub from: NaiveDate,
    /// The last day to pay.
    #[arg(long, value_name = "D")]
    pub to: NaiveDate,
    /// How days group into pay periods [default: the farm's setting, else week].
    #[arg(long, value_enum)]
    pub period: Option<PeriodName>,
    /// The weekday a weekly pay period starts on [default: the farm's setting, else mon].
    #[arg(long, value_name = "DAY")]
    pub week_starts: Option<chrono::Weekday>,
    /// What the piece pay is held against the minimum over: each clock record (spell), each
    /// day, or the whole pay period [default: the farm's setting, else day].
    #[arg(long, value_enum)]
    pub assess: Option<AssessName>,
    /// Write the payroll to this file (one row per worker and period, then totals).
    #[arg(long, value_name = "FILE")]
    pub out: Option<std::path::PathBuf>,
    /// The file's format [default: xlsx when `--out`'s name ends in `.xlsx`, else csv].
    #[arg(long, value_enum, requires = "out")]
    pub format: Option<PayrollFormat>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub pay: PayArgs,
}

/// The farm's pay rules with this command's choices over them.
async fn rules_of(db: &Db, args: &PayCommandArgs) -> Result<PayRules> {
    let mut rules = args.pay.over_rules(settings::pay_rules(db).await?)?;
    let stored_first = match rules.period {
        PayPeriod::Week(day) => Some(day),
        PayPeriod::Day => None,
    };
    let first = args
        .week_starts
        .or(stored_first)
        .unwrap_or(chrono::Weekday::Mon);
    let daily = match args.period {
        Some(period) => period == PeriodName::Day,
        None => rules.period == PayPeriod::Day,
    };
    rules.period = if daily {
        PayPeriod::Day
    } else {
        PayPeriod::Week(first)
    };
    if let Some(assess) = args.assess {
        rules.assessment = assess.rule();
    }
    Ok(rules)
}

/// `harvest pay`: every worker's hours, piece pay, minimum and top-up per pay period.
pub async fn run(database_url: &str, args: &PayCommandArgs) -> Result<()> {
    let db = super::connect(database_url).await?;
    let rules = rules_of(&db, args).await?;
    let payroll = crate::payroll::load(&db, args.from, args.to, &rules, None)
        .await
        .map_err(|e| match e {
            Error::Invalid(message) => Error::Invalid(format!("pay: {message}")),
            other => other,
        })?;
    db.close().await;
    if let Some(path) = &args.out {
        let xlsx = match args.format {
            Some(format) => format == PayrollFormat::Xlsx,
            None => path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("xlsx")),
        };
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
        let mark = match (w.hours_corrected, w.hours_estimated) {
            (true, _) => "†",
            (false, true) => "*",
            (false, false) => " ",
        };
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
        .map(|a| format!("per {} £{}", a.as_str(), t.topup_by_assessment[&a]))
        .collect();
    outln!(
        "Top-up assessed per {}; {} (* hours estimated from the scans, † a correction).",
        payroll.assessment.as_str(),
        other.join(", ")
    );
    Ok(())
}
