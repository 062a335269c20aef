//! Crop-transport robots (Seyyedhasani et al. 2020 §3–4; Peng 2021 Ch. 2–3): a furrow model
//! of pickers and tray-transport robots, and the robots' schedulers.
//!
//! Unlike the auction simulator's grid, this is the papers' furrow model: a straight segment on
//! the headland plus one inside the furrow (Manhattan travel).
//!
//! The public API, for a built-in scenario or a planned team:
//! - a [`Block`] (from a farm's [`crate::FieldGeometry`] with [`Block::from_field`], or
//!   [`Block::peng_2021`]);
//! - the crew's [`CrewDistributions`] (each a [`Distribution`]: constant, normal or histogram;
//!   a planned team's fill time per tray is its tray weight over the picker's modelled speed);
//! - a [`RunSetup`]: the [`Policy`] (manual, predictive at a fill ratio with a [`Solver`], or
//!   MSA with [`MsaSettings`]) and the [`Carriers`] (robots or runners);
//! - for MSA, each picker's [`FillPrior`] (`CrewDistributions::fill_prior`), which the run
//!   updates with the picker's trays ([`FillEstimate`]);
//! - [`run`] one [`Harvest`] (drawn per picker and tray before the run) to a [`RunOutcome`] of
//!   [`TrayRecord`]s, measured by [`RunMetrics`]; or [`monte_carlo`] many in parallel to a
//!   [`RobotsReport`] of means with 95 % intervals.

mod block;
mod crew;
mod estimate;
mod metrics;
mod msa;
mod planned;
mod policy;
mod run;
mod scenario;
pub mod schedule;

pub use block::{Block, Place, Route, Section};
pub use crew::{CrewDistributions, Distribution, Harvest, TrayDraw};
pub use estimate::{DEFAULT_PRIOR_TRAYS, FillEstimate, FillPrior};
pub use metrics::{MOST_RUNS, RobotsReport, RunMetrics, monte_carlo, summarise, trays_per_picker};
pub use msa::{MsaContext, OpenRequest, msa_decision};
pub use planned::{PlannedCrew, monte_carlo_planned};
pub use policy::{Carriers, MsaSettings, Policy, RunSetup, Solver};
pub use run::{CarriedBy, RunOutcome, Searches, TrayRecord, run};
pub use scenario::{PENG_2021_PICKERS, peng_2021_crew};
