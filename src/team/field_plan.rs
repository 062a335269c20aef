//! A planned team's field plan at one split: who picks which patches when (read as one line
//! per aisle visited, with its re-entries), who takes whose trays, and when the day ends —
//! from one seeded run of the simulator, stored and read on every view of the team's pages.

use serde::{Deserialize, Serialize};
use sim::{Simulator, Strategy, SweepReport};

use super::TeamError;
use crate::format::hours;

/// A strategy in stored JSON as the paper writes it (`SSI_W-OSI`), as field plans always
/// stored it.
mod notation {
    use serde::{Deserialize, Deserializer, Serializer};
    use sim::Strategy;

    pub fn serialize<S: Serializer>(strategy: &Strategy, to: S) -> Result<S::Ok, S::Error> {
        to.collect_str(strategy)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(from: D) -> Result<Strategy, D::Error> {
        let text = String::deserialize(from)?;
        text.parse().map_err(serde::de::Error::custom)
    }
}

/// One patch in a picker's day.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PatchTask {
    /// The row (bed), counted from 1.
    pub row: usize,
    /// The aisle the picker stands in to pick it, counted from 0 (aisle `a` lies between
    /// rows `a` and `a + 1`). Absent from plans stored before it was recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub aisle: Option<usize>,
    /// How far along the row the patch's middle is, metres.
    pub along_m: f64,
    /// When the picker is expected to start it, seconds after the start of the day.
    pub start_s: f64,
    /// When the picker is expected to finish it.
    pub finish_s: f64,
}

/// A picker's patches in order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PickerPlan {
    /// The worker.
    pub worker_id: String,
    /// Patches in picking order.
    pub patches: Vec<PatchTask>,
}

/// A picker's consecutive patches in one aisle (one row, or both rows either side of it), read
/// as one instruction: "rows 9–10, 0:38 to 1:49". For plans stored without aisles, consecutive
/// patches within two neighbouring rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Stint {
    /// The lower row, counted from 1.
    pub first_row: usize,
    /// The upper row (equal to `first_row` for one row).
    pub last_row: usize,
    /// When the first patch starts, seconds after the start of the day.
    pub start_s: f64,
    /// When the last patch finishes.
    pub finish_s: f64,
}

impl Stint {
    /// `row 9` or `rows 9–10`.
    pub fn rows(&self) -> String {
        if self.first_row == self.last_row {
            format!("row {}", self.first_row)
        } else {
            format!("rows {}", self.row_span())
        }
    }

    /// `9` or `9–10`: the rows without the word, for compact (printed) lists.
    pub fn row_span(&self) -> String {
        if self.first_row == self.last_row {
            self.first_row.to_string()
        } else {
            format!("{}–{}", self.first_row, self.last_row)
        }
    }

    /// `9–10 0:38`: the rows and when the picker moves to them, for compact (printed) lists.
    pub fn label(&self) -> String {
        format!("{} {}", self.row_span(), self.start_clock())
    }

    /// Whether `row` is within two neighbouring rows together with the stint's rows.
    fn takes(&self, row: usize) -> bool {
        self.last_row.max(row) - self.first_row.min(row) <= 1
    }

    /// Whether `patch` continues this stint, which began in `aisle`.
    fn continues(&self, aisle: Option<usize>, patch: &PatchTask) -> bool {
        match (aisle, patch.aisle) {
            (Some(a), Some(b)) => a == b,
            _ => self.takes(patch.row),
        }
    }

    /// The stint widened to `row`, ending at `finish_s`.
    fn extend(&mut self, row: usize, finish_s: f64) {
        self.first_row = self.first_row.min(row);
        self.last_row = self.last_row.max(row);
        self.finish_s = finish_s;
    }

    fn at(row: usize, start_s: f64, finish_s: f64) -> Stint {
        Stint {
            first_row: row,
            last_row: row,
            start_s,
            finish_s,
        }
    }

    /// The start as `h:mm`: after the start of picking, or the time of day once
    /// [`FieldPlan::starting_at`] moved the plan.
    pub fn start_clock(&self) -> String {
        hours(self.start_s)
    }

    /// The finish as `h:mm`, like [`Stint::start_clock`].
    pub fn finish_clock(&self) -> String {
        hours(self.finish_s)
    }
}

impl PickerPlan {
    /// The patches as stints: consecutive patches in one aisle merged. What a person reads —
    /// where to start, then each move with its time; the patches themselves stay in the JSON.
    pub fn stints(&self) -> Vec<Stint> {
        let mut stints: Vec<(Option<usize>, Stint)> = Vec::new();
        for patch in &self.patches {
            match stints.last_mut() {
                Some((aisle, last)) if last.continues(*aisle, patch) => {
                    last.extend(patch.row, patch.finish_s)
                }
                _ => stints.push((
                    patch.aisle,
                    Stint::at(patch.row, patch.start_s, patch.finish_s),
                )),
            }
        }
        stints.into_iter().map(|(_, stint)| stint).collect()
    }

    /// How often the picker walks back into an aisle already worked in and left (`None` for a
    /// plan stored without aisles).
    pub fn aisle_reentries(&self) -> Option<u32> {
        let aisles: Option<Vec<usize>> = self.patches.iter().map(|p| p.aisle).collect();
        aisles.map(sim::aisle_reentries)
    }

    /// When the picker is expected to finish the last patch, as `h:mm`.
    pub fn finish_clock(&self) -> String {
        hours(self.patches.last().map_or(0.0, |p| p.finish_s))
    }
}

/// One tray a runner takes from a picker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pickup {
    /// Whose tray.
    pub picker_id: String,
    /// Which of that picker's trays, from 1.
    pub tray: u32,
    /// The row where the picker will be, counted from 1.
    pub row: usize,
    /// When the runner is expected to reach the picker, seconds after the start of the day.
    pub at_s: f64,
}

impl Pickup {
    /// When, as `h:mm`: after the start of picking, or the time of day once
    /// [`FieldPlan::starting_at`] moved the plan.
    pub fn at_clock(&self) -> String {
        hours(self.at_s)
    }
}

/// A runner's pickups in order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunnerPlan {
    /// The worker.
    pub worker_id: String,
    /// Trays to collect, in schedule order (empty when runners are dispatched during the day,
    /// mode E).
    pub pickups: Vec<Pickup>,
}

/// A team's day in its field at one split, from one seeded run of the simulator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FieldPlan {
    /// The field simulated (the team's largest of the day).
    pub field_id: String,
    /// The strategy, stored as the paper writes it (`SSI_W-OSI`).
    #[serde(with = "notation")]
    pub strategy: Strategy,
    /// The seed of the patch layout and start positions.
    pub seed: u64,
    /// When the last picker is expected to finish, seconds after the start (the simulated
    /// execution of the plan).
    pub finish_s: f64,
    /// The plan's own estimate of the finish, before execution.
    pub planned_finish_s: f64,
    /// Pickers, fastest first.
    pub pickers: Vec<PickerPlan>,
    /// Runners, fastest walker first.
    pub runners: Vec<RunnerPlan>,
}

/// A runner's consecutive pickups from one picker within two neighbouring rows: "W012,
/// rows 9–10, 3 trays, 0:40–1:15". `span` runs from the first pickup to the last.
#[derive(Clone, Debug, PartialEq)]
pub struct PickupStint {
    /// Whose trays.
    pub picker_id: String,
    /// How many trays.
    pub trays: usize,
    /// The rows and the times of the first and the last pickup.
    pub span: Stint,
}

impl PickupStint {
    /// `0:40` for one pickup, `0:40–1:15` for several.
    pub fn times(&self) -> String {
        if self.trays == 1 {
            self.span.start_clock()
        } else {
            format!("{}–{}", self.span.start_clock(), self.span.finish_clock())
        }
    }

    /// `0:40–1:15 W012 ×3 r9–10` (`×` only for several trays), for compact (printed) lists.
    pub fn label(&self) -> String {
        let trays = if self.trays > 1 {
            format!(" ×{}", self.trays)
        } else {
            String::new()
        };
        format!(
            "{} {}{trays} r{}",
            self.times(),
            self.picker_id,
            self.span.row_span()
        )
    }
}

impl RunnerPlan {
    /// The pickups condensed: consecutive pickups from the same picker within two
    /// neighbouring rows merged into one stint.
    pub fn stints(&self) -> Vec<PickupStint> {
        let mut stints: Vec<PickupStint> = Vec::new();
        for pickup in &self.pickups {
            match stints.last_mut() {
                Some(last) if last.picker_id == pickup.picker_id && last.span.takes(pickup.row) => {
                    last.trays += 1;
                    last.span.extend(pickup.row, pickup.at_s);
                }
                _ => stints.push(PickupStint {
                    picker_id: pickup.picker_id.clone(),
                    trays: 1,
                    span: Stint::at(pickup.row, pickup.at_s, pickup.at_s),
                }),
            }
        }
        stints
    }

    /// The first and the last pickup as `0:13–6:30` (empty without pickups).
    pub fn times(&self) -> String {
        match (self.pickups.first(), self.pickups.last()) {
            (Some(first), Some(last)) => format!("{}–{}", first.at_clock(), last.at_clock()),
            _ => String::new(),
        }
    }

    /// The rows served as ranges, e.g. `1–12, 14, 16–44`.
    pub fn rows_served(&self) -> String {
        let rows: std::collections::BTreeSet<usize> = self.pickups.iter().map(|p| p.row).collect();
        let mut ranges: Vec<Stint> = Vec::new();
        for row in rows {
            match ranges.last_mut() {
                Some(last) if last.last_row + 1 == row => last.last_row = row,
                _ => ranges.push(Stint::at(row, 0.0, 0.0)),
            }
        }
        ranges
            .iter()
            .map(Stint::row_span)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// How many different pickers the runner serves.
    pub fn pickers_served(&self) -> usize {
        let pickers: std::collections::BTreeSet<&str> =
            self.pickups.iter().map(|p| p.picker_id.as_str()).collect();
        pickers.len()
    }
}

impl FieldPlan {
    /// The plan with every time moved from "seconds after the start of picking" to seconds
    /// after midnight, picking starting `start_s` after midnight: what a team's page shows as
    /// clock times. The stored plan keeps the times from the start.
    pub fn starting_at(mut self, start_s: f64) -> FieldPlan {
        self.finish_s += start_s;
        self.planned_finish_s += start_s;
        for patch in self.pickers.iter_mut().flat_map(|p| p.patches.iter_mut()) {
            patch.start_s += start_s;
            patch.finish_s += start_s;
        }
        for pickup in self.runners.iter_mut().flat_map(|r| r.pickups.iter_mut()) {
            pickup.at_s += start_s;
        }
        self
    }

    /// The worker ids of the runners.
    pub fn runner_ids(&self) -> Vec<&str> {
        self.runners.iter().map(|r| r.worker_id.as_str()).collect()
    }

    /// The expected finish as `h:mm`: after the start of picking, or the time of day once
    /// [`FieldPlan::starting_at`] moved the plan.
    pub fn finish_clock(&self) -> String {
        hours(self.finish_s)
    }
}

/// The field plan of `runners` runners under `strategy` for `seed`. `worker_ids` names the
/// scenario's workers in order. Times are rounded to whole seconds and positions to 10 cm:
/// the plan is stored and read on every view of the team leader's page.
pub fn field_plan(
    sim: &Simulator,
    field_id: &str,
    worker_ids: &[String],
    runners: usize,
    strategy: Strategy,
    seed: u64,
) -> Result<FieldPlan, TeamError> {
    if worker_ids.len() != sim.team_size() {
        return Err(TeamError::WorkerIds {
            given: worker_ids.len(),
            team: sim.team_size(),
        });
    }
    let day = sim.day(runners, seed)?;
    let plan = sim.plan(&day, strategy);
    let metrics = sim.execution(&day, &plan, strategy).run()?;
    let picker_id = |p: usize| worker_ids[day.pickers[p].worker].clone();
    let pickers = plan
        .picker_tasks
        .iter()
        .zip(&plan.picker_task_times_s)
        .enumerate()
        .map(|(p, (tasks, times))| PickerPlan {
            worker_id: picker_id(p),
            patches: tasks
                .iter()
                .zip(times)
                .map(|(&k, &(start_s, finish_s))| PatchTask {
                    row: day.patches[k].row + 1,
                    aisle: sim.field().aisle_of(day.patches[k].pick_cell),
                    along_m: (day.patches[k].position.x_m * 10.0).round() / 10.0,
                    start_s: start_s.round(),
                    finish_s: finish_s.round(),
                })
                .collect(),
        })
        .collect();
    let runners = plan
        .runner_tasks
        .iter()
        .zip(&plan.runner_arrivals_s)
        .enumerate()
        .map(|(r, (tasks, arrivals))| RunnerPlan {
            worker_id: worker_ids[day.runners[r].worker].clone(),
            pickups: tasks
                .iter()
                .zip(arrivals)
                .filter_map(|(&(p, fill), &at_s)| {
                    let planned = plan
                        .fills
                        .iter()
                        .find(|f| f.picker == p && f.fill == fill)?;
                    Some(Pickup {
                        picker_id: picker_id(p),
                        tray: fill,
                        row: day.patches[planned.patch].row + 1,
                        at_s: at_s.round(),
                    })
                })
                .collect(),
        })
        .collect();
    Ok(FieldPlan {
        field_id: field_id.to_owned(),
        strategy,
        seed,
        finish_s: metrics.execution_time_s,
        planned_finish_s: plan.planned_end_s,
        pickers,
        runners,
    })
}

/// The field plan at a sweep's recommendation, for its first seed.
pub fn recommended_field_plan(
    sim: &Simulator,
    field_id: &str,
    worker_ids: &[String],
    report: &SweepReport,
    seed: u64,
) -> Result<FieldPlan, TeamError> {
    let r = &report.recommendation;
    let strategy = Strategy::new(r.picker_mechanism, r.runner_mode, r.runner_mechanism);
    field_plan(sim, field_id, worker_ids, r.runners, strategy, seed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use sim::{PickerMechanism, RunnerMechanism, RunnerMode, Scenario};

    fn ids(n: usize) -> Vec<String> {
        (0..n).map(|i| format!("W{i:02}")).collect()
    }

    #[test]
    fn the_field_plan_names_every_worker_once_with_the_slowest_pickers_running() {
        let sim = Simulator::new(Scenario::small_field()).unwrap();
        let strategy = Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi);
        let plan = field_plan(&sim, "F1", &ids(7), 2, strategy, 3).unwrap();

        let mut everyone: Vec<&str> = plan
            .pickers
            .iter()
            .map(|p| p.worker_id.as_str())
            .chain(plan.runner_ids())
            .collect();
        everyone.sort_unstable();
        assert_eq!(
            everyone,
            ids(7).iter().map(String::as_str).collect::<Vec<_>>()
        );
        // The small field's speeds fall with the index: the last two are the slowest.
        let mut runners = plan.runner_ids();
        runners.sort_unstable();
        assert_eq!(runners, ["W05", "W06"]);
        assert!(plan.pickers.iter().all(|p| !p.patches.is_empty()));
        let pickups: usize = plan.runners.iter().map(|r| r.pickups.len()).sum();
        assert!(pickups > 0);
        for runner in &plan.runners {
            for pair in runner.pickups.windows(2) {
                assert!(pair[0].at_s <= pair[1].at_s, "{pair:?}");
            }
        }
        assert!(plan.finish_s > 0.0 && plan.planned_finish_s > 0.0);
        assert_eq!(plan.strategy.to_string(), "SSI_W-OSI");
    }

    #[test]
    fn consecutive_patches_within_two_neighbouring_rows_read_as_one_stint() {
        let task = |row, start_s, finish_s| PatchTask {
            row,
            aisle: None,
            along_m: 0.0,
            start_s,
            finish_s,
        };
        let stint = |first_row, last_row, start_s, finish_s| Stint {
            first_row,
            last_row,
            start_s,
            finish_s,
        };
        let picker = PickerPlan {
            worker_id: "W1".into(),
            patches: vec![
                task(10, 0.0, 60.0),
                task(9, 70.0, 120.0),
                task(10, 130.0, 200.0),
                task(11, 210.0, 300.0),
                task(11, 310.0, 400.0),
                task(4, 500.0, 600.0),
            ],
        };
        let stints = picker.stints();
        assert_eq!(
            stints,
            vec![
                stint(9, 10, 0.0, 200.0),
                stint(11, 11, 210.0, 400.0),
                stint(4, 4, 500.0, 600.0)
            ]
        );
        assert_eq!(stints[0].rows(), "rows 9–10");
        assert_eq!(stints[1].rows(), "row 11");
        assert_eq!(stints[0].label(), "9–10 0:00");
        assert_eq!(stints[2].label(), "4 0:08");
        assert_eq!(picker.finish_clock(), "0:10");
    }

    #[test]
    fn a_stint_is_one_aisle_and_walking_back_into_an_aisle_is_a_reentry() {
        let task = |row, aisle, start_s| PatchTask {
            row,
            aisle: Some(aisle),
            along_m: 0.0,
            start_s,
            finish_s: start_s + 50.0,
        };
        // Aisle 9 lies between rows 9 and 10; rows 10 then 11 from aisle 10 are another aisle
        // even though rows 9–10 and 10 neighbour each other.
        let picker = PickerPlan {
            worker_id: "W1".into(),
            patches: vec![
                task(9, 9, 0.0),
                task(10, 9, 60.0),
                task(10, 10, 120.0),
                task(11, 10, 180.0),
                task(9, 9, 240.0),
                task(9, 9, 300.0),
            ],
        };

        let rows: Vec<String> = picker.stints().iter().map(Stint::rows).collect();

        assert_eq!(rows, ["rows 9–10", "rows 10–11", "row 9"]);
        assert_eq!(picker.aisle_reentries(), Some(1));
        let stored_before = PickerPlan {
            worker_id: "W1".into(),
            patches: vec![PatchTask {
                aisle: None,
                ..task(9, 9, 0.0)
            }],
        };
        assert_eq!(stored_before.aisle_reentries(), None);
    }

    #[test]
    fn a_runners_consecutive_pickups_from_one_picker_in_neighbouring_rows_read_as_one_stint() {
        let pickup = |picker: &str, row, at_s| Pickup {
            picker_id: picker.into(),
            tray: 1,
            row,
            at_s,
        };
        let runner = RunnerPlan {
            worker_id: "W9".into(),
            pickups: vec![
                pickup("W1", 3, 60.0),
                pickup("W1", 4, 600.0),
                pickup("W2", 4, 700.0),
                pickup("W1", 4, 900.0),
                pickup("W1", 7, 1_500.0),
                pickup("W3", 12, 2_400.0),
            ],
        };

        let stints = runner.stints();

        let labels: Vec<String> = stints.iter().map(PickupStint::label).collect();
        assert_eq!(
            labels,
            [
                "0:01–0:10 W1 ×2 r3–4",
                "0:12 W2 r4",
                "0:15 W1 r4",
                "0:25 W1 r7",
                "0:40 W3 r12"
            ]
        );
        assert_eq!(stints[0].trays, 2);
        assert_eq!(runner.times(), "0:01–0:40");
        assert_eq!(runner.rows_served(), "3–4, 7, 12");
        assert_eq!(runner.pickers_served(), 3);
        let idle = RunnerPlan {
            worker_id: "W8".into(),
            pickups: Vec::new(),
        };
        assert_eq!(
            (idle.times(), idle.rows_served()),
            (String::new(), String::new())
        );
    }

    #[test]
    fn a_stored_plan_keeps_its_strategy_in_the_papers_notation() {
        let sim = Simulator::new(Scenario::small_field()).unwrap();
        let plan = field_plan(&sim, "F1", &ids(7), 2, Strategy::PAPER_BEST, 3).unwrap();
        let json = serde_json::to_string(&plan).unwrap();
        assert!(json.contains(r#""strategy":"SSI_W-OSI""#), "{json}");
        let read: FieldPlan = serde_json::from_str(&json).unwrap();
        assert_eq!(read, plan);
        let bad = json.replace("SSI_W-OSI", "SSI_Q-OSI");
        assert!(serde_json::from_str::<FieldPlan>(&bad).is_err());
    }

    #[test]
    fn a_wrong_number_of_worker_ids_is_refused() {
        let sim = Simulator::new(Scenario::small_field()).unwrap();
        let strategy = Strategy::new(PickerMechanism::Rr, RunnerMode::W, RunnerMechanism::Rr);
        assert!(field_plan(&sim, "F1", &ids(3), 2, strategy, 1).is_err());
    }

    #[test]
    fn a_plan_moved_to_its_picking_start_reads_in_clock_times_with_the_same_rows() {
        let patch = |row, start_s, finish_s| PatchTask {
            row,
            aisle: None,
            along_m: 0.0,
            start_s,
            finish_s,
        };
        let plan = FieldPlan {
            field_id: "F1".into(),
            strategy: Strategy::PAPER_BEST,
            seed: 1,
            finish_s: 16_200.0,
            planned_finish_s: 15_000.0,
            pickers: vec![PickerPlan {
                worker_id: "W1".into(),
                patches: vec![patch(3, 0.0, 1_800.0), patch(7, 1_800.0, 16_200.0)],
            }],
            runners: vec![RunnerPlan {
                worker_id: "W2".into(),
                pickups: vec![Pickup {
                    picker_id: "W1".into(),
                    tray: 1,
                    row: 3,
                    at_s: 900.0,
                }],
            }],
        };

        // 6:00, the farm's default picking start.
        let at_six = plan.clone().starting_at(6.0 * 3600.0);

        assert_eq!(plan.finish_clock(), "4:30");
        assert_eq!(at_six.finish_clock(), "10:30");
        assert_eq!(at_six.planned_finish_s, 36_600.0);
        let stints = at_six.pickers[0].stints();
        assert_eq!(
            stints.iter().map(Stint::label).collect::<Vec<_>>(),
            ["3 6:00", "7 6:30"]
        );
        assert_eq!(at_six.runners[0].pickups[0].at_clock(), "6:15");
        assert_eq!(
            at_six.pickers[0].stints().len(),
            plan.pickers[0].stints().len()
        );
    }
}
