//! The task allocation strategies compared in §3.3.2–§3.3.4: a picker mechanism, a runner mode
//! and a runner mechanism.

use std::fmt;
use std::str::FromStr;

use serde::Serialize;

use crate::error::SimError;

/// How picking tasks are allocated (§3.3.2, §3.3.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PickerMechanism {
    /// Round robin: task i to picker i mod n, in the sorted orders.
    Rr,
    /// Ordered single item: tasks auctioned one by one in sorted order.
    Osi,
    /// Sequential single item: each round the cheapest (task, picker) bid of all wins.
    Ssi,
}

/// When transport tasks are allocated to runners (§3.3.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RunnerMode {
    /// Whilst scheduling picking: picker bids include the wait for a runner.
    W,
    /// Post scheduling picking: transport tasks auctioned in order of required time afterwards.
    P,
    /// Whilst executing picking: a task is offered when a picker actually reaches capacity.
    E,
}

/// How transport tasks are allocated among runners (§3.3.4). There is no SSI: in W and E only
/// one task is offered at a time, so SSI equals OSI, and P-SSI is undefined (it could reorder a
/// runner's tasks against the order pickers fill up and deadlock).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RunnerMechanism {
    /// Round robin over the runners, fastest first.
    Rr,
    /// Ordered single item: all runners bid, least delay to the picker wins.
    Osi,
}

/// One combination of picker mechanism, runner mode and runner mechanism (e.g. SSI_W-OSI).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub struct Strategy {
    /// Picking task allocation.
    pub picker_mechanism: PickerMechanism,
    /// When runners are scheduled.
    pub runner_mode: RunnerMode,
    /// Transport task allocation.
    pub runner_mechanism: RunnerMechanism,
}

impl Strategy {
    /// The paper's best combination, SSI_W-OSI (§5.2.2.3).
    pub const PAPER_BEST: Strategy = Strategy {
        picker_mechanism: PickerMechanism::Ssi,
        runner_mode: RunnerMode::W,
        runner_mechanism: RunnerMechanism::Osi,
    };

    /// A strategy from its three parts.
    pub const fn new(picker: PickerMechanism, mode: RunnerMode, runner: RunnerMechanism) -> Self {
        Self {
            picker_mechanism: picker,
            runner_mode: mode,
            runner_mechanism: runner,
        }
    }

    /// The nine combinations the paper compares in §5.2.2.3 (Fig. 15): each picker mechanism
    /// (RR, OSI, SSI) × each runner mode (W, P, E), all with `runner` as the runner mechanism.
    ///
    /// The paper names its combinations picker mechanism, mode and runner mechanism
    /// (SSI_WOSI, RR_POSI), builds RR and OSI for every mode (§3.3.4) and finds no significant
    /// difference between the two runner mechanisms (§5.2.2.2); we read its "all combinations"
    /// as these nine with OSI runners, the mechanism of both combinations it names, and offer
    /// the nine with RR runners as the other half of [`Strategy::all`].
    pub fn nine(runner: RunnerMechanism) -> Vec<Strategy> {
        Self::all()
            .into_iter()
            .filter(|s| s.runner_mechanism == runner)
            .collect()
    }

    /// All 18 defined combinations: 3 picker mechanisms × 3 runner modes × 2 runner mechanisms.
    pub fn all() -> Vec<Strategy> {
        let mut all = Vec::with_capacity(18);
        for p in [
            PickerMechanism::Rr,
            PickerMechanism::Osi,
            PickerMechanism::Ssi,
        ] {
            for m in [RunnerMode::W, RunnerMode::P, RunnerMode::E] {
                for r in [RunnerMechanism::Rr, RunnerMechanism::Osi] {
                    all.push(Strategy::new(p, m, r));
                }
            }
        }
        all
    }
}

impl fmt::Display for PickerMechanism {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PickerMechanism::Rr => "RR",
            PickerMechanism::Osi => "OSI",
            PickerMechanism::Ssi => "SSI",
        })
    }
}

impl fmt::Display for RunnerMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RunnerMode::W => "W",
            RunnerMode::P => "P",
            RunnerMode::E => "E",
        })
    }
}

impl fmt::Display for RunnerMechanism {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RunnerMechanism::Rr => "RR",
            RunnerMechanism::Osi => "OSI",
        })
    }
}

impl fmt::Display for Strategy {
    /// The paper's notation, e.g. `SSI_W-OSI`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}_{}-{}",
            self.picker_mechanism, self.runner_mode, self.runner_mechanism
        )
    }
}

impl FromStr for PickerMechanism {
    type Err = SimError;
    /// `rr`, `osi` or `ssi`, any case.
    fn from_str(s: &str) -> Result<Self, SimError> {
        match s.to_ascii_lowercase().as_str() {
            "rr" => Ok(Self::Rr),
            "osi" => Ok(Self::Osi),
            "ssi" => Ok(Self::Ssi),
            _ => Err(SimError::InvalidStrategy(format!(
                "picker mechanism {s:?} (expected rr, osi or ssi)"
            ))),
        }
    }
}

impl FromStr for RunnerMode {
    type Err = SimError;
    /// `w`, `p` or `e`, any case.
    fn from_str(s: &str) -> Result<Self, SimError> {
        match s.to_ascii_lowercase().as_str() {
            "w" => Ok(Self::W),
            "p" => Ok(Self::P),
            "e" => Ok(Self::E),
            _ => Err(SimError::InvalidStrategy(format!(
                "runner mode {s:?} (expected w, p or e)"
            ))),
        }
    }
}

impl FromStr for RunnerMechanism {
    type Err = SimError;
    /// `rr` or `osi`, any case; `ssi` is refused because it is OSI in W and E and undefined in P.
    fn from_str(s: &str) -> Result<Self, SimError> {
        match s.to_ascii_lowercase().as_str() {
            "rr" => Ok(Self::Rr),
            "osi" => Ok(Self::Osi),
            "ssi" => Err(SimError::InvalidStrategy(
                "runner mechanism ssi: in W and E it equals osi, and P-SSI is not defined (§3.3.4)"
                    .into(),
            )),
            _ => Err(SimError::InvalidStrategy(format!(
                "runner mechanism {s:?} (expected rr or osi)"
            ))),
        }
    }
}

impl FromStr for Strategy {
    type Err = SimError;
    /// The paper's notation as [`Strategy`]'s `Display` writes it (`SSI_W-OSI`), any case.
    fn from_str(s: &str) -> Result<Self, SimError> {
        let bad = || SimError::InvalidStrategy(format!("{s:?} (expected e.g. SSI_W-OSI)"));
        let (picker, rest) = s.split_once('_').ok_or_else(bad)?;
        let (mode, runner) = rest.split_once('-').ok_or_else(bad)?;
        Ok(Strategy::new(
            picker.parse()?,
            mode.parse()?,
            runner.parse()?,
        ))
    }
}
