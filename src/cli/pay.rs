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
    /// Write the payroll as CSV to this file (one row per worker and period, then totals).
    #[arg(long, value_name = "FILE")]
    pub out: Option<std::path::PathBuf>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub pay: PayArgs,
}

/// Pounds to whole pence (a rate of £0.855 is 86p).
fn pence(pounds: f64) -> i64 {
    (pounds * 100.0).round() as i64
}

/// The farm's rules for this run: the UK National Living Wage in force each day (or the
/// `--minimum-wage-per-h` given, for every day), the stored piece rates (or the flags').
async fn rules(db: &Db, args: &PayCommandArgs) -> Result<crate::pay::PayRules> {
    let rates = args.pay.read(db).await?;
    let mut rules = crate::pay::PayRules::uk(rates.piece_rate_per_kg.map(pence));
    if let Some(wage) = args.pay.minimum_wage_per_h {
        rules.minimum_wage = vec![(chrono::NaiveDate::MIN, pence(wage))];
    }
    rules.period = match args.period {
        PeriodName::Day => crate::pay::PayPeriod::Day,
        PeriodName::Week => crate::pay::PayPeriod::Week(args.week_starts),
    };
    rules.assessment = args.assess.rule();
    Ok(rules)
}

/// One worker's period as `--json` and the CSV write it.
#[derive(serde::Serialize)]
struct WorkerJson<'a> {
    worker_id: &'a str,
    name: &'a str,
    period_start: chrono::NaiveDate,
    hours: f64,
    hours_estimated: bool,
    kg: std::collections::BTreeMap<Fruit, f64>,
    trays: std::collections::BTreeMap<Fruit, u64>,
    piece_pay: crate::pay::Pence,
    minimum_pay: crate::pay::Pence,
    topup: crate::pay::Pence,
    total: crate::pay::Pence,
    topup_by_assessment: &'a std::collections::BTreeMap<crate::pay::Assessment, crate::pay::Pence>,
}

/// The sums of the lines.
#[derive(Default, serde::Serialize)]
struct Totals {
    hours: f64,
    piece_pay: crate::pay::Pence,
    minimum_pay: crate::pay::Pence,
    topup: crate::pay::Pence,
    total: crate::pay::Pence,
}

fn hours(paid_s: u64) -> f64 {
    (paid_s as f64 / 36.0).round() / 100.0
}

/// `harvest pay`: every worker's hours, piece pay, minimum and top-up per pay period.
pub async fn run(database_url: &str, args: &PayCommandArgs) -> Result<()> {
    if args.to < args.from {
        return Err(Error::Invalid(format!(
            "pay: --to {} is before --from {}",
            args.to, args.from
        )));
    }
    let db = super::connect(database_url).await?;
    let rules = rules(&db, args).await?;
    let start_s = settings::picking_start_s(&db).await?;
    let days = crate::db::pay::worker_days(&db, args.from, args.to).await?;
    let names = crate::db::names::worker_names(&db).await?;
    db.close().await;
    let lines =
        crate::pay::pay(&days, &rules, start_s).map_err(|e| Error::Invalid(format!("pay: {e}")))?;
    let workers: Vec<WorkerJson> = lines
        .iter()
        .map(|line| WorkerJson {
            worker_id: &line.worker_id,
            name: names.of(&line.worker_id),
            period_start: line.period_start,
            hours: hours(line.paid_s),
            hours_estimated: line.hours_estimated,
            kg: line
                .picked
                .iter()
                .map(|(&f, p)| (f, p.weight_g as f64 / 1000.0))
                .collect(),
            trays: line.picked.iter().map(|(&f, p)| (f, p.trays)).collect(),
            piece_pay: line.piece_pay,
            minimum_pay: line.minimum_pay,
            topup: line.topup,
            total: line.total,
            topup_by_assessment: &line.topup_by_assessment,
        })
        .collect();
    let mut totals = Totals::default();
    for line in &lines {
        totals.piece_pay.0 += line.piece_pay.0;
        totals.minimum_pay.0 += line.minimum_pay.0;
        totals.topup.0 += line.topup.0;
        totals.total.0 += line.total.0;
    }
    totals.hours = hours(lines.iter().map(|l| l.paid_s).sum());
    let periods: std::collections::BTreeSet<chrono::NaiveDate> =
        lines.iter().map(|l| l.period_start).collect();
    if let Some(path) = &args.out {
        std::fs::write(path, payroll_csv(&workers, &totals)?).map_err(|e| Error::io(path, e))?;
    }
    if args.json {
        return super::json_line(&serde_json::json!({
            "periods": periods,
            "assessment": args.assess.rule(),
            "workers": workers,
            "totals": totals,
        }));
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
    for w in &workers {
        let kg: f64 = w.kg.values().sum();
        let mark = if w.hours_estimated { "*" } else { " " };
        outln!(
            "{:<8} {:<22} {:<10} {:>6.2}{mark} {:>8.1} {:>9} {:>9} {:>8} {:>9}",
            w.worker_id,
            w.name,
            w.period_start,
            w.hours,
            kg,
            w.piece_pay.to_string(),
            w.minimum_pay.to_string(),
            w.topup.to_string(),
            w.total.to_string()
        );
    }
    outln!(
        "{:<8} {:<22} {:<10} {:>7.2} {:>8} {:>9} {:>9} {:>8} {:>9}",
        "total",
        "",
        "",
        totals.hours,
        "",
        totals.piece_pay.to_string(),
        totals.minimum_pay.to_string(),
        totals.topup.to_string(),
        totals.total.to_string()
    );
    let other: Vec<String> = crate::pay::Assessment::ALL
        .into_iter()
        .filter(|&a| a != args.assess.rule())
        .map(|a| {
            let topup: i64 = lines.iter().map(|l| l.topup_by_assessment[&a].0).sum();
            format!("per {} £{}", assessment_name(a), crate::pay::Pence(topup))
        })
        .collect();
    outln!(
        "Top-up assessed per {}; {} (* hours estimated from the scans).",
        assessment_name(args.assess.rule()),
        other.join(", ")
    );
    Ok(())
}

fn assessment_name(assessment: crate::pay::Assessment) -> &'static str {
    match assessment {
        crate::pay::Assessment::Spell => "spell",
        crate::pay::Assessment::Day => "day",
        crate::pay::Assessment::Period => "period",
    }
}

/// The payroll as CSV: a row per worker and period (kg per fruit in its own columns), then
/// the totals; the farm's text neutralised as the plan export's is.
fn payroll_csv(workers: &[WorkerJson], totals: &Totals) -> Result<Vec<u8>> {
    use crate::export::csv_text;
    let failed = |e: csv::Error| Error::Invalid(format!("pay: {e}"));
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header = vec![
        "worker_id",
        "name",
        "period_start",
        "hours",
        "hours_estimated",
    ];
    let kg_columns: Vec<String> = Fruit::ALL.iter().map(|f| format!("{f}_kg")).collect();
    header.extend(kg_columns.iter().map(String::as_str));
    header.extend(["piece_pay", "minimum_pay", "topup", "total"]);
    writer.write_record(&header).map_err(failed)?;
    for w in workers {
        let mut row = vec![
            csv_text(w.worker_id).into_owned(),
            csv_text(w.name).into_owned(),
            w.period_start.to_string(),
            format!("{:.2}", w.hours),
            if w.hours_estimated { "yes" } else { "no" }.to_owned(),
        ];
        row.extend(
            Fruit::ALL
                .iter()
                .map(|f| format!("{:.3}", w.kg.get(f).copied().unwrap_or(0.0))),
        );
        row.extend([w.piece_pay, w.minimum_pay, w.topup, w.total].map(|p| p.to_string()));
        writer.write_record(&row).map_err(failed)?;
    }
    let mut row = vec![
        "total".to_owned(),
        String::new(),
        String::new(),
        format!("{:.2}", totals.hours),
        String::new(),
    ];
    row.extend(Fruit::ALL.iter().map(|_| String::new()));
    row.extend(
        [
            totals.piece_pay,
            totals.minimum_pay,
            totals.topup,
            totals.total,
        ]
        .map(|p| p.to_string()),
    );
    writer.write_record(&row).map_err(failed)?;
    writer
        .into_inner()
        .map_err(|e| Error::Invalid(format!("pay: {e}")))
}
