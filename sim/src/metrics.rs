//! What a simulated day measures (§4.2), and the plain data for drawing a moment of it.

use serde::Serialize;

use crate::field::Point;

/// One picker's day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PickerMetrics {
    /// Index of the worker in the team.
    pub worker: usize,
    /// Fruit this picker picked.
    pub fruit_picked: u64,
    /// Seconds spent picking.
    pub picking_time_s: f64,
    /// Seconds spent waiting for a runner (from reaching capacity to the end of the handover).
    pub wait_time_s: f64,
    /// Metres walked.
    pub distance_m: f64,
    /// When this picker finished its last task, seconds.
    pub finished_s: f64,
    /// Most fruit ever held at once (never above capacity).
    pub max_held_fruit: u32,
    /// Trays or punnets filled.
    pub fills: u32,
    /// Productive share of the day: picking time ÷ execution time.
    pub efficiency: f64,
    /// How often the picker walks back into an aisle it has already worked in and left: what
    /// makes a field plan hard to follow (issue 12). See [`aisle_reentries`].
    pub aisle_reentries: u32,
}

/// Re-entries in a sequence of aisles worked in: consecutive tasks in one aisle are one visit,
/// and every visit to an aisle visited before counts once (`3, 3, 5, 3` → 1).
pub fn aisle_reentries(aisles: impl IntoIterator<Item = usize>) -> u32 {
    let mut seen = std::collections::BTreeSet::new();
    let mut last = None;
    let mut reentries = 0;
    for aisle in aisles {
        if last != Some(aisle) {
            if !seen.insert(aisle) {
                reentries += 1;
            }
            last = Some(aisle);
        }
    }
    reentries
}

/// One runner's day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunnerMetrics {
    /// Index of the worker in the team.
    pub worker: usize,
    /// Trays or punnets taken to a packing station.
    pub delivered: u32,
    /// Metres walked.
    pub distance_m: f64,
}

/// The measurements of one executed day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metrics {
    /// From the start until the last picker stopped picking, seconds (§4.2).
    pub execution_time_s: f64,
    /// Total time all pickers spent waiting for a runner, seconds (§4.2).
    pub wait_time_s: f64,
    /// Fruit picked by the busiest picker minus fruit picked by the least busy (§4.2 counts
    /// grams; multiply by the mean fruit weight for that).
    pub max_min_fruit_picked: u64,
    /// Fruit picked in total.
    pub fruit_picked: u64,
    /// Ripe fruit in the field at the start.
    pub fruit_available: u64,
    /// Metres walked by all workers.
    pub distance_walked_m: f64,
    /// When the plan expected the last picker to finish, seconds (the bids' estimate).
    pub planned_execution_time_s: f64,
    /// Per picker, in the team's fastest-first picker order.
    pub pickers: Vec<PickerMetrics>,
    /// Per runner, in the team's runner order.
    pub runners: Vec<RunnerMetrics>,
}

/// A patch as drawn: where, and how much ripe fruit is left.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PatchView {
    /// Middle of the patch on its side of the bed.
    pub position: Point,
    /// Ripe fruit still on it.
    pub ripe: u32,
}

/// The state of the field at one moment, for drawing (pickers as triangles, runners as circles,
/// patches coloured by ripe fruit, like the paper's Fig. 2).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Snapshot {
    /// Seconds since the start.
    pub time_s: f64,
    /// Every patch.
    pub patches: Vec<PatchView>,
    /// Where each picker is.
    pub pickers: Vec<Point>,
    /// Where each runner is.
    pub runners: Vec<Point>,
}

/// The fixed parts of the field, for drawing.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldLayout {
    /// Extent along the rows including both headlands, metres (x from −headland).
    pub length_m: f64,
    /// Extent across the rows, metres (y from 0).
    pub width_m: f64,
    /// Depth of each headland, metres.
    pub headland_m: f64,
    /// Each bed as (start, end) of its centre line.
    pub beds: Vec<(Point, Point)>,
    /// Width of a bed, metres.
    pub bed_width_m: f64,
    /// Packing stations.
    pub stations: Vec<Point>,
}
