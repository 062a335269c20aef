//! The one error type of the simulator.

use thiserror::Error;

/// Why a simulation could not be set up or run.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimError {
    /// The field geometry cannot be turned into a grid.
    #[error("invalid field: {0}")]
    InvalidField(String),
    /// The crop (yield, fruit weight, row counts) is unusable.
    #[error("invalid crop: {0}")]
    InvalidCrop(String),
    /// The team or one of its workers is unusable.
    #[error("invalid team: {0}")]
    InvalidTeam(String),
    /// A strategy name or combination the paper does not define (e.g. P-SSI, §3.3.4).
    #[error("unknown or undefined strategy: {0}")]
    InvalidStrategy(String),
    /// A number of the setup out of its range (a fill ratio, a speed, an error, the runs).
    #[error("invalid setting: {0}")]
    InvalidSetting(String),
    /// Two places of the field are not connected by any walkable path.
    #[error("no path from ({0}, {1}) to ({2}, {3}) on the field grid")]
    Unreachable(i32, i32, i32, i32),
    /// The execution made no progress before the time limit (should not happen; a guard).
    #[error("execution stalled at {0:.0} s")]
    Stalled(f64),
}
