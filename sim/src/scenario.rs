//! A day to simulate: field, crop, team and the constants of the model; the paper's two
//! built-in scenarios (§4.1) and a constructor for a real team.

use serde::Serialize;

use crate::agents::{Capacity, Worker};
use crate::error::SimError;
use crate::field::{FieldGeometry, Point};
use crate::patches::{Crop, RowCount};

/// Everything about a day except the seed, the split and the strategy.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Scenario {
    /// A short name for reports.
    pub name: String,
    /// The field.
    pub field: FieldGeometry,
    /// The day's ripe fruit.
    pub crop: Crop,
    /// Mean weight of one fruit, grams (turns g/s into fruit/s and yield into fruit).
    pub fruit_weight_g: f64,
    /// Length of a patch along a bed, metres (patches are cut on both sides of every bed).
    pub patch_length_m: f64,
    /// s_o = factor · s_u: how much slower hidden fruit is picked (0 < factor ≤ 1).
    pub occluded_speed_factor: f64,
    /// What a picker carries before a runner must swap it.
    pub capacity: Capacity,
    /// Seconds a runner and a picker spend swapping a tray.
    pub handover_s: f64,
    /// Length of one execution step, seconds.
    pub step_s: f64,
    /// Seconds added to a picking bid for a patch in an aisle the picker has already worked in
    /// and left (issue 12): the auction's price for a field plan that sends a picker back and
    /// forth. Not a time anyone spends; 0 gives the paper's bid (§3.3.3). See
    /// [`REENTRY_PENALTY_S`].
    pub reentry_penalty_s: f64,
    /// The team, in the farm's order (indices are reported back as `worker`).
    pub workers: Vec<Worker>,
}

/// Walking speed of every worker in the built-in scenarios: "roughly 1 m/s" (§4.1.1).
pub const WALKING_SPEED_M_PER_S: f64 = 1.0;

/// A standard tray, grams (§4.1.1).
pub const TRAY_G: f64 = 4_000.0;

/// The re-entry penalty of every scenario, seconds: see [`Scenario::reentry_penalty_s`].
pub const REENTRY_PENALTY_S: f64 = 60.0;

impl Scenario {
    /// The small research field (§4.1.2): a 7-worker team, 20-fruit punnets, fruit counted
    /// per row and dropped into random patches of their row.
    ///
    /// The paper gives the team size, the capacity and the method; the rest is ours and only
    /// plausible: 8 beds of 25 m at 1.5 m spacing under one polytunnel, a 3 m headland with the
    /// packing station in the middle of the near one, 2.5 m patches, per-row counts of a big
    /// picking day (about 520 fruit a row, a fifth hidden), 15 g fruit, picking speeds of
    /// 3.2–8 g/s, hidden fruit picked at half speed, 5 s to swap a punnet, 1 m/s walking.
    pub fn small_field() -> Self {
        let counts = [
            (402, 118),
            (377, 96),
            (455, 131),
            (349, 88),
            (418, 124),
            (391, 103),
            (436, 97),
            (362, 115),
        ];
        Self {
            name: "small-field".into(),
            field: FieldGeometry {
                rows: counts.len(),
                row_length_m: 25.0,
                row_spacing_m: 1.5,
                headland_m: 3.0,
                stations: vec![Point::new(-1.5, 6.0)],
            },
            crop: Crop::RowCounts(
                counts
                    .iter()
                    .map(|&(unoccluded, occluded)| RowCount {
                        unoccluded,
                        occluded,
                    })
                    .collect(),
            ),
            fruit_weight_g: 15.0,
            patch_length_m: 2.5,
            occluded_speed_factor: 0.5,
            capacity: Capacity::Fruit(20),
            handover_s: 5.0,
            step_s: 1.0,
            reentry_penalty_s: REENTRY_PENALTY_S,
            workers: [8.0, 7.0, 6.2, 5.5, 4.8, 4.0, 3.2]
                .iter()
                .map(|&g| Worker {
                    picking_speed_g_per_s: g,
                    speed_m_per_s: WALKING_SPEED_M_PER_S,
                })
                .collect(),
        }
    }

    /// The large commercial field (§4.1.1, §4.4): 102 workers, 4,000 g trays, 1 m/s, the
    /// estimated yield spread uniformly over patches.
    ///
    /// The paper gives the team size, tray, speed and the uniform spread; the rest is ours:
    /// 60 beds of 150 m at 1.5 m spacing (1.35 ha), a 6 m headland with one packing station in
    /// the middle of the near one, 10 m patches, 2,500 kg estimated (a peak day), 15 g fruit of
    /// which a fifth is hidden and picked at half speed, 10 s to swap a tray. Picking speeds
    /// follow the worker model's seven levels (−1 for new workers, then 0–5) at 1.8, 2.5, 3.5,
    /// 4.5, 5.5, 6.5 and 8 g/s with 6, 12, 18, 24, 20, 14 and 8 workers.
    pub fn large_field() -> Self {
        let levels = [
            (1.8, 6),
            (2.5, 12),
            (3.5, 18),
            (4.5, 24),
            (5.5, 20),
            (6.5, 14),
            (8.0, 8),
        ];
        let mut workers = Vec::with_capacity(102);
        // Interleave the levels so worker indices do not follow speed (as in a farm's list).
        let mut left: Vec<(f64, usize)> = levels.to_vec();
        while workers.len() < 102 {
            for (speed, n) in left.iter_mut().rev() {
                if *n > 0 {
                    *n -= 1;
                    workers.push(Worker {
                        picking_speed_g_per_s: *speed,
                        speed_m_per_s: WALKING_SPEED_M_PER_S,
                    });
                }
            }
        }
        Self {
            name: "large-field".into(),
            field: FieldGeometry {
                rows: 60,
                row_length_m: 150.0,
                row_spacing_m: 1.5,
                headland_m: 6.0,
                stations: vec![Point::new(-3.0, 45.0)],
            },
            crop: Crop::EstimatedYield {
                yield_g: 2_500_000.0,
                occluded_share: 0.2,
            },
            fruit_weight_g: 15.0,
            patch_length_m: 10.0,
            occluded_speed_factor: 0.5,
            capacity: Capacity::Grams(TRAY_G),
            handover_s: 10.0,
            step_s: 1.0,
            reentry_penalty_s: REENTRY_PENALTY_S,
            workers,
        }
    }

    /// A real team on a real field: geometry, the day's estimated yield, mean fruit weight and
    /// each worker's picking speed (g/s, from the worker model). Everything else takes the
    /// large field's values (4,000 g trays, 1 m/s, 10 m patches, a fifth of fruit hidden and
    /// picked at half speed, 10 s handovers); the fields are public to change them.
    pub fn custom(
        field: FieldGeometry,
        estimated_yield_g: f64,
        fruit_weight_g: f64,
        picking_speeds_g_per_s: &[f64],
    ) -> Result<Self, SimError> {
        let scenario = Self {
            name: "custom".into(),
            field,
            crop: Crop::EstimatedYield {
                yield_g: estimated_yield_g,
                occluded_share: 0.2,
            },
            fruit_weight_g,
            patch_length_m: 10.0,
            occluded_speed_factor: 0.5,
            capacity: Capacity::Grams(TRAY_G),
            handover_s: 10.0,
            step_s: 1.0,
            reentry_penalty_s: REENTRY_PENALTY_S,
            workers: picking_speeds_g_per_s
                .iter()
                .map(|&g| Worker {
                    picking_speed_g_per_s: g,
                    speed_m_per_s: WALKING_SPEED_M_PER_S,
                })
                .collect(),
        };
        scenario.validate()?;
        Ok(scenario)
    }

    /// Checks the constants of the model (the field and crop are checked when built).
    pub fn validate(&self) -> Result<(), SimError> {
        crate::agents::validate_workers(&self.workers)?;
        if self.workers.len() < 2 {
            return Err(SimError::InvalidTeam(format!(
                "a team needs at least 2 workers, got {}",
                self.workers.len()
            )));
        }
        if !(self.occluded_speed_factor > 0.0 && self.occluded_speed_factor <= 1.0) {
            return Err(SimError::InvalidTeam(format!(
                "occluded speed factor must be in (0, 1], got {}",
                self.occluded_speed_factor
            )));
        }
        if !(self.handover_s.is_finite() && self.handover_s >= 0.0) {
            return Err(SimError::InvalidTeam(format!(
                "handover must be 0 s or more, got {}",
                self.handover_s
            )));
        }
        if !(self.reentry_penalty_s.is_finite() && self.reentry_penalty_s >= 0.0) {
            return Err(SimError::InvalidTeam(format!(
                "re-entry penalty must be 0 s or more, got {}",
                self.reentry_penalty_s
            )));
        }
        if !(self.step_s.is_finite() && self.step_s > 0.0) {
            return Err(SimError::InvalidTeam(format!(
                "step must be positive, got {}",
                self.step_s
            )));
        }
        crate::patches::fruit_count(0.0, self.fruit_weight_g)?;
        self.capacity.fruit(self.fruit_weight_g)?;
        Ok(())
    }
}
