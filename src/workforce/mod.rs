//! The worker model: picking speeds per fruit and expertise levels (Harman & Sklar 2022 §3.1).
//!
//! The pipeline is plain data in, plain data out:
//! 1. [`picking_days`] folds raw tray check-ins into per-day aggregates ([`PickingDay`]); the
//!    database computes the same aggregates in SQL for large seasons.
//! 2. [`measure_speeds`] turns the days into one measured speed per worker and fruit.
//! 3. [`WorkerModelParams::fit`] clusters the measured speeds per fruit into expertise levels
//!    and gives every worker–fruit pair a modelled speed ([`WorkerModel`]).

mod clustering;
mod days;
mod model;
mod params;
mod speeds;

pub use days::{FruitCheckIn, PickingDay, picking_days};
pub use model::{FruitClusters, LevelOverride, WorkerFruitDetail, WorkerModel};
pub use params::{WorkerModelParams, WorkerModelValidParams};
pub use speeds::{MeasuredSpeed, SpeedTallies, SpeedTally, measure_speeds};

use importers::Fruit;

/// The expertise level of a worker–fruit pair whose speed is unknown (§3.1).
pub const UNKNOWN_LEVEL: i8 = -1;

/// What can go wrong when building a worker model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The number of expertise levels must be between 1 and 100.
    #[error("the number of expertise levels must be between 1 and 100, not {0}")]
    Levels(usize),
    /// The default-speed factor must lie strictly between 0 and 1.
    #[error("the default-speed factor must be above 0 and below 1, not {0}")]
    DefaultFactor(f64),
    /// The fallback speed must be a positive, finite number of grams per second.
    #[error("the fallback speed must be positive and finite, not {0} g/s")]
    FallbackSpeed(f64),
    /// k-means needs at least one iteration.
    #[error("k-means needs at least one iteration")]
    Iterations,
    /// A manager's override names a level outside −1 and the configured levels.
    #[error("worker {worker_id}: level {level} for {fruit} is not between -1 and {max_level}")]
    OverrideLevel {
        /// The overridden worker.
        worker_id: String,
        /// The fruit of the override.
        fruit: Fruit,
        /// The level asked for.
        level: i8,
        /// The highest configured level.
        max_level: i8,
    },
    /// The clustering library refused the data (it should not on finite speeds).
    #[error("k-means failed for {fruit}: {reason}")]
    Clustering {
        /// The fruit whose speeds were being clustered.
        fruit: Fruit,
        /// The library's message.
        reason: String,
    },
}
