//! A range's payroll from the store: `crate::pay`'s lines with the workers' names and the
//! totals, as one document (`harvest pay --json`, `GET /api/v1/pay`, the Pay page) and as the
//! payroll CSV or XLSX, at the pay rules it is given (the farm's dated ones, `db::settings`).

use std::collections::{BTreeMap, BTreeSet};

use chrono::NaiveDate;
use importers::Fruit;
use serde::Serialize;

use crate::db::{Db, names, settings};
use crate::error::{Error, Result};
use crate::export::csv_text;
use crate::pay::{Assessment, FruitFairness, PayRules, Pence};

/// One worker's period: a payroll row.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PayrollRow {
    /// The worker.
    pub worker_id: String,
    /// Their name, as the worker lists give it (else the id).
    pub name: String,
    /// The first day of the period.
    pub period_start: NaiveDate,
    /// Paid hours, to the hundredth.
    pub hours: f64,
    /// Whether any day's hours were estimated from the scans.
    pub hours_estimated: bool,
    /// Whether any day's hours are a manager's correction.
    pub hours_corrected: bool,
    /// Kilograms by fruit.
    pub kg: BTreeMap<Fruit, f64>,
    /// Trays by fruit.
    pub trays: BTreeMap<Fruit, u64>,
    /// The piece pay.
    pub piece_pay: Pence,
    /// The minimum wage for the hours.
    pub minimum_pay: Pence,
    /// The top-up under the request's assessment.
    pub topup: Pence,
    /// Piece pay plus top-up.
    pub total: Pence,
    /// The effective hourly rate: the total over the paid hours, to the penny (none without
    /// hours).
    pub per_hour: Option<Pence>,
    /// The top-up under each assessment.
    pub topup_by_assessment: BTreeMap<Assessment, Pence>,
}

/// The sums of the rows.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Totals {
    /// Paid hours.
    pub hours: f64,
    /// Piece pay.
    pub piece_pay: Pence,
    /// Minimum wage.
    pub minimum_pay: Pence,
    /// Top-up under the request's assessment.
    pub topup: Pence,
    /// Totals paid.
    pub total: Pence,
    /// Top-up under each assessment.
    pub topup_by_assessment: BTreeMap<Assessment, Pence>,
}

/// A range's payroll.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Payroll {
    /// The first day of every period, ascending.
    pub periods: BTreeSet<NaiveDate>,
    /// What the top-up was assessed over.
    pub assessment: Assessment,
    /// A row per worker and period, by worker then period.
    pub workers: Vec<PayrollRow>,
    /// The sums of the rows.
    pub totals: Totals,
    /// Per period and fruit, the average worker's hourly piece earnings against the fair
    /// multiple of the minimum.
    pub fairness: Vec<FruitFairness>,
}

/// Paid seconds as hours to the hundredth.
fn hours(paid_s: u64) -> f64 {
    (paid_s as f64 / 36.0).round() / 100.0
}

/// The payroll of the days `from` to `to` at `rules` (the farm's, or a command's flags over
/// them), of every worker or of `worker` alone: the rules' period and assessment group and
/// assess it.
pub async fn load(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
    rules: &PayRules,
    worker: Option<&str>,
) -> Result<Payroll> {
    if to < from {
        return Err(Error::Invalid(format!(
            "the last day {to} is before the first {from}"
        )));
    }
    let start_s = settings::picking_start_s(db).await?;
    let days = crate::db::pay::worker_days(db, from, to, worker).await?;
    let names = names::worker_names(db).await?;
    let lines =
        crate::pay::pay(&days, rules, start_s).map_err(|e| Error::Invalid(e.to_string()))?;
    let fairness = crate::pay::fairness(&lines, rules.fair_pct);
    let workers: Vec<PayrollRow> = lines
        .into_iter()
        .map(|line| PayrollRow {
            name: names.of(&line.worker_id).to_owned(),
            worker_id: line.worker_id,
            period_start: line.period_start,
            hours: hours(line.paid_s),
            hours_estimated: line.hours_estimated,
            hours_corrected: line.hours_corrected,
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
            per_hour: (line.paid_s > 0).then(|| {
                let paid_s = i64::try_from(line.paid_s).unwrap_or(i64::MAX);
                Pence((line.total.0 * 3600 + paid_s / 2).div_euclid(paid_s))
            }),
            topup_by_assessment: line.topup_by_assessment,
        })
        .collect();
    let sum = |figure: fn(&PayrollRow) -> Pence| Pence(workers.iter().map(|w| figure(w).0).sum());
    let totals = Totals {
        hours: (workers.iter().map(|w| w.hours).sum::<f64>() * 100.0).round() / 100.0,
        piece_pay: sum(|w| w.piece_pay),
        minimum_pay: sum(|w| w.minimum_pay),
        topup: sum(|w| w.topup),
        total: sum(|w| w.total),
        topup_by_assessment: Assessment::ALL
            .into_iter()
            .map(|a| {
                (
                    a,
                    Pence(workers.iter().map(|w| w.topup_by_assessment[&a].0).sum()),
                )
            })
            .collect(),
    };
    Ok(Payroll {
        periods: workers.iter().map(|w| w.period_start).collect(),
        assessment: rules.assessment,
        workers,
        totals,
        fairness,
    })
}

impl Payroll {
    /// The payroll as CSV: a row per worker and period (kg per fruit in its own columns), then
    /// the totals; the farm's text neutralised as the plan export's is.
    pub fn csv(&self) -> Result<Vec<u8>> {
        let failed = |e: csv::Error| Error::Invalid(format!("payroll: {e}"));
        let mut writer = csv::Writer::from_writer(Vec::new());
        writer.write_record(Self::header()).map_err(failed)?;
        for w in &self.workers {
            let mut row = vec![
                csv_text(&w.worker_id).into_owned(),
                csv_text(&w.name).into_owned(),
                w.period_start.to_string(),
                format!("{:.2}", w.hours),
                yes_no(w.hours_estimated).to_owned(),
                yes_no(w.hours_corrected).to_owned(),
            ];
            row.extend(
                Fruit::ALL
                    .iter()
                    .map(|f| format!("{:.3}", w.kg.get(f).copied().unwrap_or(0.0))),
            );
            row.extend([w.piece_pay, w.minimum_pay, w.topup, w.total].map(|p| p.to_string()));
            writer.write_record(&row).map_err(failed)?;
        }
        let t = &self.totals;
        let mut row = vec![
            "total".to_owned(),
            String::new(),
            String::new(),
            format!("{:.2}", t.hours),
            String::new(),
            String::new(),
        ];
        row.extend(Fruit::ALL.iter().map(|_| String::new()));
        row.extend([t.piece_pay, t.minimum_pay, t.topup, t.total].map(|p| p.to_string()));
        writer.write_record(&row).map_err(failed)?;
        writer
            .into_inner()
            .map_err(|e| Error::Invalid(format!("payroll: {e}")))
    }

    /// The columns of both files.
    fn header() -> Vec<String> {
        let mut header: Vec<String> = [
            "worker_id",
            "name",
            "period_start",
            "hours",
            "hours_estimated",
            "hours_corrected",
        ]
        .map(String::from)
        .to_vec();
        header.extend(Fruit::ALL.iter().map(|f| format!("{f}_kg")));
        header.extend(["piece_pay", "minimum_pay", "topup", "total"].map(String::from));
        header
    }

    /// The payroll as an XLSX workbook with the CSV's columns: hours, kilograms and money as
    /// numbers (money to two decimals, from the exact pence), the totals row last.
    pub fn xlsx(&self) -> Result<Vec<u8>> {
        use rust_xlsxwriter::{Format, Workbook};
        let failed = |e: rust_xlsxwriter::XlsxError| Error::Invalid(format!("payroll: {e}"));
        let mut workbook = Workbook::new();
        let bold = Format::new().set_bold();
        let money = Format::new().set_num_format("0.00");
        let sheet = workbook.add_worksheet();
        sheet.set_name("payroll").map_err(failed)?;
        for (col, name) in Self::header().iter().enumerate() {
            sheet
                .write_string_with_format(0, col as u16, name, &bold)
                .map_err(failed)?;
        }
        let pounds = |p: Pence| p.0 as f64 / 100.0;
        let first_fruit = 6;
        let last_fruit = first_fruit + Fruit::ALL.len() as u16;
        for (i, w) in self.workers.iter().enumerate() {
            let r = i as u32 + 1;
            sheet.write_string(r, 0, &w.worker_id).map_err(failed)?;
            sheet.write_string(r, 1, &w.name).map_err(failed)?;
            sheet
                .write_string(r, 2, w.period_start.to_string())
                .map_err(failed)?;
            sheet
                .write_number_with_format(r, 3, w.hours, &money)
                .map_err(failed)?;
            sheet
                .write_string(r, 4, yes_no(w.hours_estimated))
                .map_err(failed)?;
            sheet
                .write_string(r, 5, yes_no(w.hours_corrected))
                .map_err(failed)?;
            for (c, fruit) in Fruit::ALL.iter().enumerate() {
                let kg = w.kg.get(fruit).copied().unwrap_or(0.0);
                sheet
                    .write_number(r, first_fruit + c as u16, kg)
                    .map_err(failed)?;
            }
            for (c, p) in [w.piece_pay, w.minimum_pay, w.topup, w.total]
                .into_iter()
                .enumerate()
            {
                sheet
                    .write_number_with_format(r, last_fruit + c as u16, pounds(p), &money)
                    .map_err(failed)?;
            }
        }
        let r = self.workers.len() as u32 + 1;
        let t = &self.totals;
        sheet
            .write_string_with_format(r, 0, "total", &bold)
            .map_err(failed)?;
        sheet
            .write_number_with_format(r, 3, t.hours, &money)
            .map_err(failed)?;
        for (c, p) in [t.piece_pay, t.minimum_pay, t.topup, t.total]
            .into_iter()
            .enumerate()
        {
            sheet
                .write_number_with_format(r, last_fruit + c as u16, pounds(p), &money)
                .map_err(failed)?;
        }
        workbook.save_to_buffer().map_err(failed)
    }
}

fn yes_no(yes: bool) -> &'static str {
    if yes { "yes" } else { "no" }
}
