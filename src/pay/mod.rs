//! The day after, paid: each worker's hours, piece pay, the minimum wage for those hours and
//! the top-up that brings the piece pay up to it, per pay period (issue 26). Plain data in,
//! plain data out.
//!
//! **Money is exact.** Rates are whole pence (per kg, tray or punnet; per hour). Amounts are added exactly in
//! units of 1/3,600,000 of a penny (a gram at a rate per kg and a second at a rate per hour
//! are both whole numbers of it), and each figure of a line — a worker's period — is rounded
//! once, half a penny up, to pence: the piece pay, the minimum, the top-up. The total is the
//! line's piece pay plus its top-up, and a totals row is the sum of the lines.
//!
//! **Hours** are the paid time of the time clock's spells (clocked time less the unpaid
//! break). A day with no timesheet (or one whose clock-out was forgotten) is estimated from the
//! scans: from the first scan less one tray's fill time (the worker's median time between
//! trays that day, 30 minutes with one tray), but not before the farm's picking start, to the
//! last scan; such a day is marked `hours_estimated`. A manager's correction of a day's paid
//! time replaces both (`hours_corrected`); for the spell assessment it is one spell.
//!
//! **The top-up is assessed over a window**, a rule that farms and tools differ on: each spell
//! (its piece pay against the minimum for its hours), each day, or the whole pay period. A tray
//! belongs to the spell it was scanned in (else the last spell begun before it, else the
//! first). The line gives the farm's rule and, beside it, what the other two would pay.

use std::collections::BTreeMap;

use chrono::{Datelike, NaiveDate, Weekday};
use importers::Fruit;
use serde::{Serialize, Serializer};

#[cfg(test)]
mod tests;

/// A sum of money in whole pence. Written as pounds with two decimals (`32.00`), in JSON as
/// that decimal string.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct Pence(pub i64);

impl std::fmt::Display for Pence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sign = if self.0 < 0 { "-" } else { "" };
        write!(f, "{sign}{}.{:02}", self.0.abs() / 100, self.0.abs() % 100)
    }
}

impl Serialize for Pence {
    fn serialize<S: Serializer>(&self, to: S) -> Result<S::Ok, S::Error> {
        to.collect_str(self)
    }
}

/// Exact money: 1/3,600,000 of a penny, so that grams × pence per kg (× 3,600) and seconds ×
/// pence per hour (× 1,000) are whole.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
struct Exact(i128);

impl Exact {
    const PER_PENNY: i128 = 3_600_000;

    fn piece(weight_g: u64, pence_per_kg: i64) -> Exact {
        Exact(i128::from(weight_g) * i128::from(pence_per_kg) * 3_600)
    }

    fn time(seconds: u64, pence_per_h: i64) -> Exact {
        Exact(i128::from(seconds) * i128::from(pence_per_h) * 1_000)
    }

    /// To whole pence, half a penny up.
    fn rounded(self) -> Pence {
        let half = Exact::PER_PENNY / 2;
        Pence(((self.0 + half).div_euclid(Exact::PER_PENNY)) as i64)
    }
}

impl std::ops::Add for Exact {
    type Output = Exact;
    fn add(self, other: Exact) -> Exact {
        Exact(self.0 + other.0)
    }
}

impl std::iter::Sum for Exact {
    fn sum<I: Iterator<Item = Exact>>(items: I) -> Exact {
        items.fold(Exact::default(), |a, b| a + b)
    }
}

/// The UK National Living Wage (workers aged 21 and over), pence per hour, from the date each
/// applied: the default minimum-wage table (migration 0022 stores it), so that a day is paid at
/// the rate in force then.
pub const UK_NATIONAL_LIVING_WAGE: [(i32, u32, u32, i64); 3] =
    [(2024, 4, 1, 1144), (2025, 4, 1, 1221), (2026, 4, 1, 1271)];

/// What a piece rate is paid for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PieceUnit {
    /// Each kilogram, net.
    Kg,
    /// Each tray scanned, whatever it weighs.
    Tray,
    /// Each punnet, a tray holding this many.
    Punnet(u32),
}

/// A fruit's piece rate: pence for each unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct PieceRate {
    /// Pence a unit.
    pub pence: i64,
    /// The unit.
    pub per: PieceUnit,
}

impl PieceRate {
    /// Pence per kilogram.
    pub fn per_kg(pence: i64) -> PieceRate {
        PieceRate {
            pence,
            per: PieceUnit::Kg,
        }
    }

    /// What one tray of `weight_g` earns, exactly.
    fn of_tray(self, weight_g: u32) -> Exact {
        match self.per {
            PieceUnit::Kg => Exact::piece(u64::from(weight_g), self.pence),
            PieceUnit::Tray => Exact(i128::from(self.pence) * Exact::PER_PENNY),
            PieceUnit::Punnet(n) => {
                Exact(i128::from(self.pence) * i128::from(n) * Exact::PER_PENNY)
            }
        }
    }

    /// What `weight_g` in `trays` trays earn, rounded once to pence.
    pub fn pay_for(self, weight_g: u64, trays: u64) -> Pence {
        let units = match self.per {
            PieceUnit::Kg => return Exact::piece(weight_g, self.pence).rounded(),
            PieceUnit::Tray => i128::from(trays),
            PieceUnit::Punnet(n) => i128::from(trays) * i128::from(n),
        };
        Exact(units * i128::from(self.pence) * Exact::PER_PENNY).rounded()
    }

    /// Pence an hour for a picker of `speed_g_per_s` with trays of `tray_g` on average.
    pub fn pence_per_h(self, speed_g_per_s: f64, tray_g: f64) -> f64 {
        self.pounds_per_kg(tray_g) * 100.0 * speed_g_per_s * 3.6
    }

    /// Pounds per kilogram for a tray of `tray_g` on average: what the plans' top-up estimate
    /// (`planning::PayRates`) reads a rate per tray or punnet as.
    pub fn pounds_per_kg(self, tray_g: f64) -> f64 {
        let pence = match self.per {
            PieceUnit::Kg => return self.pence as f64 / 100.0,
            PieceUnit::Tray => self.pence as f64,
            PieceUnit::Punnet(n) => self.pence as f64 * f64::from(n),
        };
        pence / 100.0 / (tray_g / 1000.0)
    }
}

impl std::fmt::Display for PieceRate {
    /// `£0.80 per kg`, `£3.20 per tray`, `£0.40 per punnet (8 a tray)`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let pounds = Pence(self.pence);
        match self.per {
            PieceUnit::Kg => write!(f, "£{pounds} per kg"),
            PieceUnit::Tray => write!(f, "£{pounds} per tray"),
            PieceUnit::Punnet(n) => write!(f, "£{pounds} per punnet ({n} a tray)"),
        }
    }
}

/// The rules a period is paid by: the farm's dated minimum wage and piece rates, each in force
/// from its date until the next one's.
#[derive(Clone, Debug, PartialEq)]
pub struct PayRules {
    /// The hourly minimum wage in pence from each date, ascending.
    pub minimum_wage: Vec<(NaiveDate, i64)>,
    /// Each fruit's piece rate from each date, ascending by date.
    pub piece_rates: Vec<(NaiveDate, Fruit, PieceRate)>,
    /// How days are grouped into pay periods.
    pub period: PayPeriod,
    /// What the piece pay is held against the minimum over.
    pub assessment: Assessment,
    /// A fair piece rate gives the average worker this percentage of the minimum an hour
    /// (the UK's rated output work: 120; Australia's Horticulture Award: 115).
    pub fair_pct: u32,
}

impl PayRules {
    /// The UK table of [`UK_NATIONAL_LIVING_WAGE`] with these per-kg piece rates (pence, by
    /// [`Fruit::index`]) for every date, by day, assessed per day.
    pub fn uk(piece_rate_per_kg: [i64; 4]) -> PayRules {
        PayRules {
            minimum_wage: UK_NATIONAL_LIVING_WAGE
                .iter()
                .map(|&(y, m, d, pence)| (NaiveDate::from_ymd_opt(y, m, d).expect("a date"), pence))
                .collect(),
            piece_rates: Fruit::ALL
                .into_iter()
                .map(|f| {
                    (
                        NaiveDate::MIN,
                        f,
                        PieceRate::per_kg(piece_rate_per_kg[f.index()]),
                    )
                })
                .collect(),
            period: PayPeriod::Day,
            assessment: Assessment::Day,
            fair_pct: 120,
        }
    }

    /// The hourly minimum in force on `date`, pence; `None` before the table's first date.
    pub fn minimum_on(&self, date: NaiveDate) -> Option<i64> {
        self.minimum_wage
            .iter()
            .rev()
            .find(|(from, _)| *from <= date)
            .map(|&(_, pence)| pence)
    }

    /// `fruit`'s piece rate in force on `date`; `None` before its first.
    pub fn piece_rate_on(&self, date: NaiveDate, fruit: Fruit) -> Option<PieceRate> {
        self.piece_rates
            .iter()
            .rev()
            .find(|(from, f, _)| *f == fruit && *from <= date)
            .map(|&(_, _, rate)| rate)
    }
}

/// How days are grouped into pay periods.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PayPeriod {
    /// Each day on its own.
    Day,
    /// Weeks beginning on this weekday.
    Week(Weekday),
}

impl std::fmt::Display for PayPeriod {
    /// `by day`, `by week from Monday`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PayPeriod::Day => f.write_str("by day"),
            PayPeriod::Week(first) => write!(f, "by week from {}", weekday_name(*first)),
        }
    }
}

/// A weekday's English name, `Monday`.
pub fn weekday_name(day: Weekday) -> &'static str {
    match day {
        Weekday::Mon => "Monday",
        Weekday::Tue => "Tuesday",
        Weekday::Wed => "Wednesday",
        Weekday::Thu => "Thursday",
        Weekday::Fri => "Friday",
        Weekday::Sat => "Saturday",
        Weekday::Sun => "Sunday",
    }
}

impl PayPeriod {
    /// The first day of the period that holds `date`.
    pub fn start_of(self, date: NaiveDate) -> NaiveDate {
        match self {
            PayPeriod::Day => date,
            PayPeriod::Week(first) => {
                let back =
                    (7 + date.weekday().num_days_from_monday() - first.num_days_from_monday()) % 7;
                date - chrono::Days::new(u64::from(back))
            }
        }
    }
}

/// What the piece pay is held against the minimum over.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Assessment {
    /// Each clock record.
    Spell,
    /// Each day.
    Day,
    /// The whole pay period.
    Period,
}

impl Assessment {
    /// Every rule, in the order they are shown.
    pub const ALL: [Assessment; 3] = [Assessment::Spell, Assessment::Day, Assessment::Period];

    /// The name stored and written in flags, JSON and forms: `spell`, `day`, `period`.
    pub fn as_str(self) -> &'static str {
        match self {
            Assessment::Spell => "spell",
            Assessment::Day => "day",
            Assessment::Period => "period",
        }
    }

    /// Reads [`Assessment::as_str`]'s name.
    pub fn parse(text: &str) -> Option<Assessment> {
        Assessment::ALL.into_iter().find(|a| a.as_str() == text)
    }
}

/// A spell of paid time, seconds after midnight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Spell {
    /// Clocked in.
    pub start_s: u32,
    /// Clocked out.
    pub end_s: u32,
    /// Unpaid seconds inside.
    pub break_s: u32,
}

impl Spell {
    fn paid_s(self) -> u64 {
        u64::from(
            self.end_s
                .saturating_sub(self.start_s)
                .saturating_sub(self.break_s),
        )
    }
}

/// A tray as pay reads it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tray {
    /// Scanned, seconds after midnight.
    pub time_s: u32,
    /// Its fruit.
    pub fruit: Fruit,
    /// Net weight, grams.
    pub weight_g: u32,
}

/// One worker's day: their spells on the time clock (none: estimated from the trays) and their
/// trays.
#[derive(Clone, Debug, PartialEq)]
pub struct WorkerDay {
    /// The worker's id.
    pub worker_id: String,
    /// The day.
    pub date: NaiveDate,
    /// The time clock's spells; empty when the day has no (usable) timesheet.
    pub spells: Vec<Spell>,
    /// The trays scanned, in time order.
    pub trays: Vec<Tray>,
    /// A manager's correction of the day's paid seconds, which replaces the spells.
    pub corrected_paid_s: Option<u32>,
}

/// Where a day's hours come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum HoursFrom {
    Clock,
    Scans,
    Correction,
}

/// When no timesheet says: one tray's fill time with a single tray, seconds.
pub const ONE_TRAY_S: u32 = 30 * 60;

impl WorkerDay {
    /// The day's spells and where they come from: a correction as one spell of its paid
    /// time, else the time clock's, else the one estimated from the trays, as the module doc
    /// says. `None` for a day with none of them.
    fn spells(&self, picking_start_s: u32) -> Option<(Vec<Spell>, HoursFrom)> {
        if let Some(paid_s) = self.corrected_paid_s {
            let spell = Spell {
                start_s: 0,
                end_s: paid_s,
                break_s: 0,
            };
            return Some((vec![spell], HoursFrom::Correction));
        }
        if !self.spells.is_empty() {
            return Some((self.spells.clone(), HoursFrom::Clock));
        }
        let first = self.trays.first()?.time_s;
        let last = self.trays.last()?.time_s;
        let mut gaps: Vec<u32> = self
            .trays
            .windows(2)
            .map(|t| t[1].time_s - t[0].time_s)
            .collect();
        gaps.sort_unstable();
        let fill_s = gaps.get(gaps.len() / 2).copied().unwrap_or(ONE_TRAY_S);
        let start_s = first.saturating_sub(fill_s).max(picking_start_s.min(first));
        Some((
            vec![Spell {
                start_s,
                end_s: last,
                break_s: 0,
            }],
            HoursFrom::Scans,
        ))
    }
}

/// The kilograms and trays of one fruit, its piece pay, and the paid time spent on it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Picked {
    /// Net weight, grams.
    pub weight_g: u64,
    /// Trays.
    pub trays: u64,
    /// The piece pay for them, rounded once.
    pub piece_pay: Pence,
    /// The paid seconds spent on the fruit: each day's paid time shared among its fruits by
    /// their trays' fill times (the gap since the tray before; the first tray of a day counts
    /// the day's median gap, or [`ONE_TRAY_S`] alone).
    pub paid_s: u64,
}

/// A day's paid seconds shared among the fruits of its `trays` (in time order) by fill time,
/// as [`Picked::paid_s`] says; the shares add up to `paid_s`.
fn fruit_seconds(trays: &[Tray], paid_s: u64) -> BTreeMap<Fruit, u64> {
    let mut gaps: Vec<u32> = trays
        .windows(2)
        .map(|t| t[1].time_s - t[0].time_s)
        .collect();
    let mut sorted = gaps.clone();
    sorted.sort_unstable();
    let first = sorted.get(sorted.len() / 2).copied().unwrap_or(ONE_TRAY_S);
    gaps.insert(0, first);
    let mut fill: BTreeMap<Fruit, u64> = BTreeMap::new();
    for (tray, gap) in trays.iter().zip(gaps) {
        *fill.entry(tray.fruit).or_default() += u64::from(gap.max(1));
    }
    let total: u64 = fill.values().sum();
    let mut shares: BTreeMap<Fruit, u64> = fill
        .iter()
        .map(|(&f, &w)| {
            (
                f,
                (u128::from(paid_s) * u128::from(w) / u128::from(total.max(1))) as u64,
            )
        })
        .collect();
    let left = paid_s - shares.values().sum::<u64>();
    if let Some((&most, _)) = fill.iter().max_by_key(|&(_, w)| *w) {
        *shares.entry(most).or_default() += left;
    }
    shares
}

/// One worker's pay for one period: a payroll line.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PayLine {
    /// The worker.
    pub worker_id: String,
    /// The first day of the period.
    pub period_start: NaiveDate,
    /// Paid seconds.
    pub paid_s: u64,
    /// Whether any day's hours were estimated from the scans.
    pub hours_estimated: bool,
    /// Whether any day's hours are a manager's correction.
    pub hours_corrected: bool,
    /// What was picked, by fruit name.
    pub picked: BTreeMap<Fruit, Picked>,
    /// The piece pay.
    pub piece_pay: Pence,
    /// The minimum wage for the hours, at the rates in force each day.
    pub minimum_pay: Pence,
    /// The top-up under the rules' assessment.
    pub topup: Pence,
    /// Piece pay plus top-up.
    pub total: Pence,
    /// The top-up each assessment would pay, the rules' one among them.
    pub topup_by_assessment: BTreeMap<Assessment, Pence>,
}

/// Why a period cannot be paid.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PayError {
    /// A day before the minimum-wage table's first date.
    #[error("no minimum wage is set for {0}: the table starts later")]
    NoMinimumWage(NaiveDate),
    /// A fruit picked on a day before its first piece rate.
    #[error("no {1} piece rate is set for {0}: its first starts later")]
    NoPieceRate(NaiveDate, Fruit),
}

/// The exact piece pay and minimum of one assessed window.
#[derive(Clone, Copy, Default)]
struct Window {
    piece: Exact,
    minimum: Exact,
}

impl Window {
    fn topup(self) -> Exact {
        Exact((self.minimum.0 - self.piece.0).max(0))
    }
}

/// Every worker's line for every period `days` fall in, by worker then period. `days` may come
/// in any order; `picking_start_s` bounds an estimated day's start.
pub fn pay(
    days: &[WorkerDay],
    rules: &PayRules,
    picking_start_s: u32,
) -> Result<Vec<PayLine>, PayError> {
    let mut grouped: BTreeMap<(&str, NaiveDate), Vec<&WorkerDay>> = BTreeMap::new();
    for day in days {
        grouped
            .entry((day.worker_id.as_str(), rules.period.start_of(day.date)))
            .or_default()
            .push(day);
    }
    grouped
        .into_iter()
        .map(|((worker_id, period_start), mut days)| {
            days.sort_by_key(|d| d.date);
            line(worker_id, period_start, &days, rules, picking_start_s)
        })
        .collect()
}

fn line(
    worker_id: &str,
    period_start: NaiveDate,
    days: &[&WorkerDay],
    rules: &PayRules,
    picking_start_s: u32,
) -> Result<PayLine, PayError> {
    let mut picked: BTreeMap<Fruit, Picked> = BTreeMap::new();
    let mut piece_by_fruit: BTreeMap<Fruit, Exact> = BTreeMap::new();
    let (mut paid_s, mut estimated, mut corrected) = (0, false, false);
    let mut spells: Vec<Window> = Vec::new();
    let mut by_day: Vec<Window> = Vec::new();
    for day in days {
        let Some((day_spells, from)) = day.spells(picking_start_s) else {
            continue;
        };
        estimated |= from == HoursFrom::Scans;
        corrected |= from == HoursFrom::Correction;
        let wage = rules
            .minimum_on(day.date)
            .ok_or(PayError::NoMinimumWage(day.date))?;
        let mut windows: Vec<Window> = day_spells
            .iter()
            .map(|s| Window {
                piece: Exact::default(),
                minimum: Exact::time(s.paid_s(), wage),
            })
            .collect();
        let day_paid_s: u64 = day_spells.iter().map(|s| s.paid_s()).sum();
        paid_s += day_paid_s;
        for (fruit, seconds) in fruit_seconds(&day.trays, day_paid_s) {
            picked.entry(fruit).or_default().paid_s += seconds;
        }
        for tray in &day.trays {
            let entry = picked.entry(tray.fruit).or_default();
            entry.weight_g += u64::from(tray.weight_g);
            entry.trays += 1;
            let value = rules
                .piece_rate_on(day.date, tray.fruit)
                .ok_or(PayError::NoPieceRate(day.date, tray.fruit))?
                .of_tray(tray.weight_g);
            let at = day_spells
                .iter()
                .position(|s| s.start_s <= tray.time_s && tray.time_s <= s.end_s)
                .or_else(|| day_spells.iter().rposition(|s| s.start_s <= tray.time_s))
                .unwrap_or(0);
            windows[at].piece = windows[at].piece + value;
            let fruit_piece = piece_by_fruit.entry(tray.fruit).or_default();
            *fruit_piece = *fruit_piece + value;
        }
        by_day.push(Window {
            piece: windows.iter().map(|w| w.piece).sum(),
            minimum: windows.iter().map(|w| w.minimum).sum(),
        });
        spells.extend(windows);
    }
    let period = Window {
        piece: by_day.iter().map(|w| w.piece).sum(),
        minimum: by_day.iter().map(|w| w.minimum).sum(),
    };
    let topup_of = |windows: &[Window]| windows.iter().map(|w| w.topup()).sum::<Exact>().rounded();
    let topup_by_assessment: BTreeMap<Assessment, Pence> = [
        (Assessment::Spell, topup_of(&spells)),
        (Assessment::Day, topup_of(&by_day)),
        (Assessment::Period, topup_of(&[period])),
    ]
    .into();
    for (fruit, piece) in piece_by_fruit {
        picked.entry(fruit).or_default().piece_pay = piece.rounded();
    }
    let piece_pay = period.piece.rounded();
    let topup = topup_by_assessment[&rules.assessment];
    Ok(PayLine {
        worker_id: worker_id.to_owned(),
        period_start,
        paid_s,
        hours_estimated: estimated,
        hours_corrected: corrected,
        picked,
        piece_pay,
        minimum_pay: period.minimum.rounded(),
        topup,
        total: Pence(piece_pay.0 + topup.0),
        topup_by_assessment,
    })
}

/// Whether a fruit's piece rate was fair in a period: what the average worker who picked it
/// earned by it an hour, against the fair multiple of the minimum.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FruitFairness {
    /// The period.
    pub period_start: NaiveDate,
    /// The fruit.
    pub fruit: Fruit,
    /// The workers who picked it.
    pub workers: usize,
    /// The mean over them of their piece pay at the fruit per paid hour spent on it.
    pub earns_per_h: Pence,
    /// The rules' fair percentage of the mean of their minimum wages an hour.
    pub fair_per_h: Pence,
    /// Whether the average worker earned at least that.
    pub fair: bool,
}

/// Per period and fruit of `lines`, the average worker's hourly piece earnings at the fruit
/// (the mean over its workers of [`Picked::piece_pay`] per [`Picked::paid_s`]) against
/// `fair_pct` of the mean of their hourly minimum (a line's minimum pay per paid hour, so a
/// rate change inside the period counts by its hours). Figures are rounded to pence once.
pub fn fairness(lines: &[PayLine], fair_pct: u32) -> Vec<FruitFairness> {
    let mut groups: BTreeMap<(NaiveDate, Fruit), (usize, f64, f64)> = BTreeMap::new();
    for line in lines.iter().filter(|l| l.paid_s > 0) {
        let minimum_per_h = line.minimum_pay.0 as f64 * 3600.0 / line.paid_s as f64;
        for (&fruit, picked) in line.picked.iter().filter(|(_, p)| p.paid_s > 0) {
            let group = groups.entry((line.period_start, fruit)).or_default();
            group.0 += 1;
            group.1 += picked.piece_pay.0 as f64 * 3600.0 / picked.paid_s as f64;
            group.2 += minimum_per_h;
        }
    }
    groups
        .into_iter()
        .map(|((period_start, fruit), (workers, earns, minimum))| {
            let earns_per_h = Pence((earns / workers as f64).round() as i64);
            let fair_per_h =
                Pence((minimum / workers as f64 * f64::from(fair_pct) / 100.0).round() as i64);
            FruitFairness {
                period_start,
                fruit,
                workers,
                earns_per_h,
                fair_per_h,
                fair: earns_per_h >= fair_per_h,
            }
        })
        .collect()
}
