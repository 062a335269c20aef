//! Measured picking speeds: one per worker and fruit, from the per-day aggregates (§3.1).

use std::collections::BTreeMap;

use importers::Fruit;
use serde::Serialize;

use super::PickingDay;

/// A worker's measured picking speed for one fruit, with the evidence behind it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeasuredSpeed {
    /// The worker's id.
    pub worker_id: String,
    /// The fruit.
    pub fruit: Fruit,
    /// The mean over the usable days of each day's speed; `None` when no day was usable.
    pub speed_g_per_s: Option<f64>,
    /// Days that gave a speed (at least two trays over a positive duration).
    pub days_used: u32,
    /// Trays checked in on the days used, first trays included.
    pub trays_used: u32,
    /// Days with any tray of this fruit, usable or not.
    pub days_picked: u32,
}

/// Measures one speed per worker and fruit present in `days`, sorted by worker then fruit.
///
/// A day's speed is the weight checked in after the first tray divided by the time from the
/// first to the last check-in. The first tray is left out because its picking began at an
/// unknown time before its check-in (the worker's start is not recorded, §3.1), whereas each
/// later tray was picked between the previous check-in and its own. Hence a day needs at least
/// two trays (§3.1 footnote 4). Days whose duration is not positive (two trays scanned in the
/// same second, or a malformed aggregate whose last check-in precedes its first) say nothing
/// about speed and are skipped, as are days with fewer than two trays.
pub fn measure_speeds(days: &[PickingDay]) -> Vec<MeasuredSpeed> {
    let mut tallies = SpeedTallies::default();
    for day in days {
        tallies.add(day);
    }
    tallies.measured()
}

/// What [`measure_speeds`] counts per worker and fruit, kept so that days can be added one
/// at a time: the live season replay adds each date's days and measures again, instead of
/// measuring every prefix of the season from scratch. Adding days in the order of a slice and
/// then measuring gives exactly what [`measure_speeds`] of that slice gives (the same sums in
/// the same order).
///
/// The database keeps the tallies of the days before the latest date (`db::speed_tallies`),
/// so that a nightly file refits the model from one tally per worker and fruit and one day's
/// aggregates rather than from the season; adding the later days to those tallies in date
/// order is exact for the same reason.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SpeedTallies {
    /// Per worker, one tally per fruit (indexed by [`Fruit::index`]), `None` until a day of
    /// that fruit is added.
    workers: BTreeMap<String, [Option<SpeedTally>; Fruit::ALL.len()]>,
}

/// What one worker's days at one fruit add up to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpeedTally {
    /// The sum of the usable days' speeds, added in date order.
    pub speed_sum: f64,
    /// Days that gave a speed.
    pub days_used: u32,
    /// Trays checked in on the days used.
    pub trays_used: u32,
    /// Days with any tray of the fruit.
    pub days_picked: u32,
}

impl SpeedTallies {
    /// Counts one more day.
    pub fn add(&mut self, day: &PickingDay) {
        let fruits = match self.workers.get_mut(day.worker_id.as_str()) {
            Some(fruits) => fruits,
            None => self.workers.entry(day.worker_id.clone()).or_default(),
        };
        let tally = fruits[day.fruit.index()].get_or_insert_with(SpeedTally::default);
        if day.trays == 0 {
            return;
        }
        tally.days_picked += 1;
        if let Some(speed_g_per_s) = day.speed_g_per_s() {
            tally.speed_sum += speed_g_per_s;
            tally.days_used += 1;
            tally.trays_used = tally.trays_used.saturating_add(day.trays);
        }
    }

    /// Sets one worker's tally at one fruit (as it was kept).
    pub fn insert(&mut self, worker_id: String, fruit: Fruit, tally: SpeedTally) {
        self.workers.entry(worker_id).or_default()[fruit.index()] = Some(tally);
    }

    /// Every tally with a day picked, by worker then fruit.
    pub fn iter(&self) -> impl Iterator<Item = (&str, Fruit, &SpeedTally)> {
        self.workers.iter().flat_map(|(worker_id, fruits)| {
            Fruit::ALL
                .into_iter()
                .zip(fruits)
                .filter_map(|(fruit, tally)| {
                    tally
                        .as_ref()
                        .filter(|tally| tally.days_picked > 0)
                        .map(|tally| (worker_id.as_str(), fruit, tally))
                })
        })
    }

    /// One speed per worker and fruit counted so far, sorted by worker then fruit: what
    /// [`measure_speeds`] gives for the days added.
    pub fn measured(&self) -> Vec<MeasuredSpeed> {
        self.iter()
            .map(|(worker_id, fruit, tally)| MeasuredSpeed {
                worker_id: worker_id.to_owned(),
                fruit,
                speed_g_per_s: (tally.days_used > 0)
                    .then(|| tally.speed_sum / f64::from(tally.days_used)),
                days_used: tally.days_used,
                trays_used: tally.trays_used,
                days_picked: tally.days_picked,
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use chrono::NaiveDate;
    use proptest::prelude::*;

    use super::*;

    fn day(
        worker: &str,
        fruit: Fruit,
        trays: u32,
        first: u32,
        last: u32,
        after: u64,
    ) -> PickingDay {
        PickingDay {
            worker_id: worker.to_owned(),
            fruit,
            date: NaiveDate::from_ymd_opt(2020, 5, 4).unwrap(),
            trays,
            first_time_s: first,
            last_time_s: last,
            weight_after_first_g: after,
        }
    }

    #[test]
    fn the_speed_is_the_mean_of_the_daily_speeds_computed_by_hand() {
        // Day 1: 3 trays, 8 000 g after the first over 07:00–08:00 → 8000/3600 = 2.2222 g/s.
        // Day 2: 2 trays, 4 000 g after the first over 1 000 s → 4 g/s.
        // Mean: (2.2222 + 4) / 2 = 3.1111 g/s, from 2 days and 5 trays.
        let speeds = measure_speeds(&[
            day("001", Fruit::Strawberry, 3, 25_200, 28_800, 8_000),
            day("001", Fruit::Strawberry, 2, 30_000, 31_000, 4_000),
        ]);
        assert_eq!(speeds.len(), 1);
        let speed = speeds[0].speed_g_per_s.unwrap();
        assert!((speed - (8_000.0 / 3_600.0 + 4.0) / 2.0).abs() < 1e-12);
        assert_eq!((speeds[0].days_used, speeds[0].trays_used), (2, 5));
    }

    #[test]
    fn single_tray_and_zero_duration_days_give_no_speed_but_count_as_picked() {
        let speeds = measure_speeds(&[
            day("001", Fruit::Raspberry, 1, 100, 100, 0),
            day("001", Fruit::Raspberry, 2, 500, 500, 3_000),
            day("001", Fruit::Raspberry, 2, 900, 400, 3_000),
        ]);
        assert_eq!(speeds[0].speed_g_per_s, None);
        assert_eq!((speeds[0].days_used, speeds[0].days_picked), (0, 3));
    }

    #[test]
    fn each_worker_and_fruit_is_measured_separately() {
        let speeds = measure_speeds(&[
            day("002", Fruit::Strawberry, 2, 0, 100, 300),
            day("001", Fruit::Cherry, 2, 0, 100, 100),
            day("001", Fruit::Strawberry, 2, 0, 100, 200),
        ]);
        let got: Vec<_> = speeds
            .iter()
            .map(|s| (s.worker_id.as_str(), s.fruit, s.speed_g_per_s))
            .collect();
        assert_eq!(
            got,
            vec![
                ("001", Fruit::Strawberry, Some(2.0)),
                ("001", Fruit::Cherry, Some(1.0)),
                ("002", Fruit::Strawberry, Some(3.0)),
            ]
        );
    }

    proptest! {
        #[test]
        fn a_speed_lies_between_the_slowest_and_fastest_usable_day(
            raw in prop::collection::vec((2u32..20, 0u32..40_000, 1u32..20_000, 1u64..100_000), 1..20)
        ) {
            let days: Vec<_> = raw
                .iter()
                .map(|&(trays, first, len, after)| day("w", Fruit::Cherry, trays, first, first + len, after))
                .collect();
            let daily: Vec<f64> = days
                .iter()
                .map(|d| d.weight_after_first_g as f64 / f64::from(d.last_time_s - d.first_time_s))
                .collect();
            let speed = measure_speeds(&days)[0].speed_g_per_s.unwrap();
            let lo = daily.iter().cloned().fold(f64::INFINITY, f64::min);
            let hi = daily.iter().cloned().fold(0.0, f64::max);
            prop_assert!(speed >= lo * (1.0 - 1e-12) && speed <= hi * (1.0 + 1e-12));
        }
    }
}
