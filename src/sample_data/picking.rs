//! One team picking one field until its ripe fruit is gone: every picker fills trays
//! continuously at their speed of the day, walks each full tray to the packing station,
//! and hands in a part-full last tray when the field is finished.

use std::collections::BinaryHeap;

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use sim::heap::{HeapKey, MinFirst, TotalF64};

use super::farm::{mean_one, normal};
use super::season::TrayScan;

/// A nominal tray holds 4,000 g; pickers fill by eye, so net weights spread around it
/// (σ 100 g per tray plus each picker's habit), clipped to what a tray can hold.
const TRAY_G: f64 = 4000.0;
const TRAY_SPREAD_G: f64 = 100.0;
const TRAY_MIN_G: f64 = 3600.0;
const TRAY_MAX_G: f64 = 4500.0;
/// Spread of how long one tray takes around its expected time (mean-1 on the duration, so
/// weight ÷ time over a day is the picker's speed of the day).
const TRAY_TIME_SIGMA: f64 = 0.1;
/// Walking a full tray to the station and queueing to scan it: 1–4 minutes, uniform, so
/// the delay between filling and scanning is the same on average at both ends of a day.
const WALK_S: std::ops::Range<f64> = 60.0..240.0;

/// A picker on the day: who, and how fast they pick the field's fruit today.
#[derive(Clone, Copy, Debug)]
pub(super) struct Picker {
    /// Index of the worker.
    pub worker: u32,
    /// Today's picking speed on this field's fruit, g/s.
    pub speed_g_per_s: f64,
    /// The picker's habitual over- or under-fill, g.
    pub tray_bias_g: f64,
    /// When the picker is ready to start on this field, seconds since midnight.
    pub ready_s: f64,
    /// The time of the picker's last scan, so that scans of one picker never go backwards.
    pub last_scan_s: u32,
}

/// What picking one field came to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Picked {
    /// When the last fruit was picked (or the day closed), seconds since midnight.
    pub end_s: f64,
    /// Total weight scanned from the field, whole grams.
    pub weight_g: u64,
}

#[derive(Clone, Copy, Debug)]
struct Tray {
    started_s: f64,
    rate_g_per_s: f64,
    weight_g: f64,
}

/// The next thing that happens to a picker: they start, or their tray is full.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Event {
    at_s: f64,
    picker: usize,
}

impl HeapKey for Event {
    type Key = (TotalF64, usize);

    // Earliest first; ties go to the lower picker index (determinism).
    fn key(&self) -> Self::Key {
        (TotalF64(self.at_s), self.picker)
    }
}

/// Picks `yield_g` of fruit from field `field` with `pickers`, no later than `close_s`.
/// The field is finished the moment the team's combined picking reaches the yield; scans
/// are appended to `scans`.
pub(super) fn pick_field(
    rng: &mut ChaCha8Rng,
    pickers: &mut [Picker],
    field: u32,
    yield_g: f64,
    close_s: f64,
    scans: &mut Vec<TrayScan>,
) -> Picked {
    let mut trays: Vec<Option<Tray>> = vec![None; pickers.len()];
    let mut events: BinaryHeap<MinFirst<Event>> = pickers
        .iter()
        .enumerate()
        .map(|(picker, p)| {
            MinFirst(Event {
                at_s: p.ready_s,
                picker,
            })
        })
        .collect();
    let mut now = events.peek().map_or(close_s, |e| e.0.at_s.min(close_s));
    let mut remaining = yield_g;
    let mut flow_g_per_s = 0.0;
    let mut weight_g = 0;
    let end_s = loop {
        let Some(&MinFirst(Event { at_s, picker })) = events.peek() else {
            break now;
        };
        let until = at_s.min(close_s);
        let flow = flow_g_per_s * (until - now);
        if flow >= remaining {
            // Nothing left (an empty field ends before anyone starts).
            break if remaining > 0.0 {
                now + remaining / flow_g_per_s
            } else {
                now
            };
        }
        if until >= close_s {
            break close_s;
        }
        events.pop();
        remaining -= flow;
        now = until;
        if let Some(full) = trays[picker] {
            flow_g_per_s -= full.rate_g_per_s;
            weight_g += scan(rng, &mut pickers[picker], field, now, full.weight_g, scans);
        }
        let p = &pickers[picker];
        let weight = (TRAY_G + p.tray_bias_g + TRAY_SPREAD_G * normal(rng))
            .clamp(TRAY_MIN_G, TRAY_MAX_G)
            .round();
        let duration_s = weight / p.speed_g_per_s * mean_one(rng, TRAY_TIME_SIGMA);
        let tray = Tray {
            started_s: now,
            rate_g_per_s: weight / duration_s,
            weight_g: weight,
        };
        flow_g_per_s += tray.rate_g_per_s;
        trays[picker] = Some(tray);
        events.push(MinFirst(Event {
            at_s: now + duration_s,
            picker,
        }));
    };
    for (picker, tray) in trays.iter().enumerate() {
        if let Some(tray) = tray {
            let part_g = (tray.rate_g_per_s * (end_s - tray.started_s)).round();
            if part_g >= 1.0 {
                weight_g += scan(rng, &mut pickers[picker], field, end_s, part_g, scans);
            }
        }
    }
    Picked { end_s, weight_g }
}

/// The picker walks a tray filled at `filled_s` to the station; returns its weight.
fn scan(
    rng: &mut ChaCha8Rng,
    picker: &mut Picker,
    field: u32,
    filled_s: f64,
    weight_g: f64,
    scans: &mut Vec<TrayScan>,
) -> u64 {
    let at_s = ((filled_s + rng.gen_range(WALK_S)).round() as u32).max(picker.last_scan_s + 1);
    picker.last_scan_s = at_s;
    let weight_g = weight_g as u32;
    scans.push(TrayScan {
        worker: picker.worker,
        field,
        time_s: at_s,
        weight_g,
    });
    u64::from(weight_g)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn team(speeds: &[f64]) -> Vec<Picker> {
        speeds
            .iter()
            .enumerate()
            .map(|(i, &speed_g_per_s)| Picker {
                worker: i as u32,
                speed_g_per_s,
                tray_bias_g: 0.0,
                ready_s: 21_600.0,
                last_scan_s: 0,
            })
            .collect()
    }

    #[test]
    fn a_field_is_picked_to_its_yield_within_rounding() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut pickers = team(&[4.0, 3.0, 6.0, 5.0]);
        let mut scans = Vec::new();
        let picked = pick_field(&mut rng, &mut pickers, 0, 250_000.0, 72_000.0, &mut scans);
        assert!(picked.weight_g.abs_diff(250_000) <= pickers.len() as u64);
        let scanned: u64 = scans.iter().map(|s| u64::from(s.weight_g)).sum();
        assert_eq!(scanned, picked.weight_g);
        // 250 kg at 18 g/s takes about 3.9 h.
        let hours = (picked.end_s - 21_600.0) / 3600.0;
        assert!((3.3..4.5).contains(&hours), "{hours} h");
    }

    #[test]
    fn an_empty_field_is_done_at_once_without_trays() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut pickers = team(&[4.0, 3.0]);
        let mut scans = Vec::new();
        let picked = pick_field(&mut rng, &mut pickers, 0, 0.0, 72_000.0, &mut scans);
        assert_eq!(picked.end_s, 21_600.0);
        assert_eq!(picked.weight_g, 0);
        assert!(scans.is_empty());
    }

    #[test]
    fn a_day_that_runs_out_leaves_fruit_in_the_field() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut pickers = team(&[2.0]);
        let mut scans = Vec::new();
        let picked = pick_field(&mut rng, &mut pickers, 0, 1.0e6, 72_000.0, &mut scans);
        assert_eq!(picked.end_s, 72_000.0);
        assert!(picked.weight_g < 1_000_000);
    }

    #[test]
    fn scans_of_one_picker_never_go_back_in_time() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let mut pickers = team(&[8.0, 1.5]);
        let mut scans = Vec::new();
        pick_field(&mut rng, &mut pickers, 0, 120_000.0, 72_000.0, &mut scans);
        for worker in 0..2 {
            let times: Vec<u32> = scans
                .iter()
                .filter(|s| s.worker == worker)
                .map(|s| s.time_s)
                .collect();
            assert!(times.len() > 2);
            assert!(times.windows(2).all(|w| w[0] < w[1]));
        }
    }
}
