//! Per-day aggregates of a worker's trays of one fruit.

use std::collections::BTreeMap;

use chrono::NaiveDate;
use importers::Fruit;
use serde::Serialize;

/// One tray check-in with its fruit already known (from the field it came from).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct FruitCheckIn {
    /// The worker's id as the farm writes it.
    pub worker_id: String,
    /// The fruit of the field the tray came from.
    pub fruit: Fruit,
    /// The date of the scan.
    pub date: NaiveDate,
    /// The time of the scan, in whole seconds since midnight.
    pub time_s: u32,
    /// The tray's net weight in whole grams.
    pub weight_g: u32,
}

/// What one worker checked in of one fruit on one date.
///
/// The database computes these in SQL; [`picking_days`] computes them from raw check-ins.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PickingDay {
    /// The worker's id.
    pub worker_id: String,
    /// The fruit.
    pub fruit: Fruit,
    /// The date.
    pub date: NaiveDate,
    /// How many trays were checked in.
    pub trays: u32,
    /// The time of the first check-in, in seconds since midnight.
    pub first_time_s: u32,
    /// The time of the last check-in, in seconds since midnight.
    pub last_time_s: u32,
    /// The total weight of every tray but the first one, in grams.
    pub weight_after_first_g: u64,
}

impl PickingDay {
    /// The day's picking speed in g/s: the weight after the first tray over the time from the
    /// first to the last check-in; `None` for a day with fewer than two trays or no positive
    /// duration, which says nothing about speed (see [`super::measure_speeds`]).
    pub fn speed_g_per_s(&self) -> Option<f64> {
        let duration_s = self.last_time_s.saturating_sub(self.first_time_s);
        (self.trays >= 2 && duration_s > 0)
            .then(|| self.weight_after_first_g as f64 / f64::from(duration_s))
    }
}

/// A worker, fruit and date.
type DayKey<'a> = (&'a str, Fruit, NaiveDate);

/// Folds raw check-ins into one [`PickingDay`] per worker, fruit and date, sorted by those.
///
/// The first tray of a day is the earliest check-in; when several share the earliest second,
/// the lightest of them counts as the first (any fixed rule would do; this one keeps the
/// result independent of the input order, and the SQL aggregate must use the same rule).
pub fn picking_days(check_ins: &[FruitCheckIn]) -> Vec<PickingDay> {
    // (time_s, weight_g) of each tray, per worker, fruit and date.
    let mut groups: BTreeMap<DayKey, Vec<(u32, u32)>> = BTreeMap::new();
    for check_in in check_ins {
        groups
            .entry((check_in.worker_id.as_str(), check_in.fruit, check_in.date))
            .or_default()
            .push((check_in.time_s, check_in.weight_g));
    }
    groups
        .into_iter()
        .filter_map(|((worker_id, fruit, date), mut trays)| {
            trays.sort_unstable();
            let (first_time_s, first_weight_g) = *trays.first()?;
            let (last_time_s, _) = *trays.last()?;
            let total_g: u64 = trays.iter().map(|&(_, weight_g)| u64::from(weight_g)).sum();
            Some(PickingDay {
                worker_id: worker_id.to_owned(),
                fruit,
                date,
                trays: u32::try_from(trays.len()).unwrap_or(u32::MAX),
                first_time_s,
                last_time_s,
                weight_after_first_g: total_g - u64::from(first_weight_g),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_in(worker: &str, fruit: Fruit, day: u32, time_s: u32, weight_g: u32) -> FruitCheckIn {
        FruitCheckIn {
            worker_id: worker.to_owned(),
            fruit,
            date: NaiveDate::from_ymd_opt(2020, 5, day).unwrap(),
            time_s,
            weight_g,
        }
    }

    #[test]
    fn a_day_excludes_the_earliest_tray_from_the_weight_whatever_the_input_order() {
        let days = picking_days(&[
            check_in("001", Fruit::Strawberry, 4, 9_000, 4_200),
            check_in("001", Fruit::Strawberry, 4, 7_200, 3_900),
            check_in("001", Fruit::Strawberry, 4, 8_100, 4_000),
        ]);
        assert_eq!(
            days,
            vec![PickingDay {
                worker_id: "001".into(),
                fruit: Fruit::Strawberry,
                date: NaiveDate::from_ymd_opt(2020, 5, 4).unwrap(),
                trays: 3,
                first_time_s: 7_200,
                last_time_s: 9_000,
                weight_after_first_g: 8_200,
            }]
        );
    }

    #[test]
    fn days_are_split_by_worker_fruit_and_date() {
        let days = picking_days(&[
            check_in("002", Fruit::Raspberry, 5, 100, 1),
            check_in("001", Fruit::Raspberry, 5, 100, 1),
            check_in("001", Fruit::Strawberry, 5, 100, 1),
            check_in("001", Fruit::Strawberry, 6, 100, 1),
        ]);
        let keys: Vec<_> = days
            .iter()
            .map(|d| {
                (
                    d.worker_id.as_str(),
                    d.fruit,
                    d.date.format("%d").to_string(),
                )
            })
            .collect();
        assert_eq!(
            keys,
            vec![
                ("001", Fruit::Strawberry, "05".to_string()),
                ("001", Fruit::Strawberry, "06".to_string()),
                ("001", Fruit::Raspberry, "05".to_string()),
                ("002", Fruit::Raspberry, "05".to_string()),
            ]
        );
        assert!(
            days.iter()
                .all(|d| d.trays == 1 && d.weight_after_first_g == 0)
        );
    }

    #[test]
    fn trays_in_the_same_first_second_count_the_lightest_as_first() {
        let days = picking_days(&[
            check_in("001", Fruit::Cherry, 4, 600, 5_000),
            check_in("001", Fruit::Cherry, 4, 600, 3_000),
        ]);
        assert_eq!(days[0].weight_after_first_g, 5_000);
        assert_eq!(days[0].first_time_s, days[0].last_time_s);
    }
}
