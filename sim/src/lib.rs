//! In-field harvest simulation (Harman & Sklar 2022 §3.3; Seyyedhasani 2020; Peng 2021).
//! Plain data in, plain data out; every random draw comes from an explicit seed.
//!
//! A [`Scenario`] (field geometry, crop, team) becomes a [`Simulator`]. Each run draws a [`Day`]
//! from a seed (patches of ripe fruit, start positions, the slowest pickers as runners), makes a
//! [`Plan`] by auctions (pickers RR / OSI / SSI; runners W / P / E with RR / OSI), and executes
//! it step by step on the field grid with jump point search, measuring [`Metrics`]. A [`sweep`]
//! over runner shares and seeds recommends the split.
//!
//! [`robots`] is the other model: Seyyedhasani's and Peng's furrow block with pickers and
//! crop-transport robots (or runners) under reactive, predictive and stochastic scheduling.

mod agents;
mod error;
mod execution;
mod field;
mod grid;
pub mod heap;
mod jps;
mod metrics;
mod patches;
mod planning;
pub mod robots;
mod scenario;
mod simulate;
pub mod stats;
mod strategy;
mod sweep;
mod transport;

pub use agents::{Capacity, Picker, Runner, Worker, split_roles};
pub use error::SimError;
pub use execution::{Execution, ExecutionInput};
pub use field::{Field, FieldGeometry, Point, RowEnd};
pub use grid::{Cell, Grid};
pub use jps::{Path, PathFinder};
pub use metrics::{
    FieldLayout, Metrics, PatchView, PickerMetrics, RunnerMetrics, Snapshot, aisle_reentries,
};
pub use patches::{Crop, Patch, RowCount, empty_patches, fruit_count, generate_patches};
pub use planning::{Plan, PlanInput, PlannedFill, plan};
pub use scenario::{REENTRY_PENALTY_S, Scenario, TRAY_G, WALKING_SPEED_M_PER_S};
pub use simulate::{Day, Outcome, RunRecord, Simulator};
pub use strategy::{PickerMechanism, RunnerMechanism, RunnerMode, Strategy};
pub use sweep::{
    EVERY_COUNT_TEAM, Edge, Recommendation, SMALL_TEAM, SweepPoint, SweepReport,
    default_runner_counts, runner_counts_for_shares, share_range, sweep, sweep_past_edges,
    sweep_with_progress,
};
