//! What a run is asked to do: the transport policy, the carriers (robots or human runners)
//! and the model's constants.

use serde::Serialize;

use crate::error::SimError;

/// The deterministic scheduler of the predictive policies (Peng Ch. 2 §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Solver {
    /// SRPT-CONVERT (the default; Ch. 2 §4.2).
    SrptConvert,
    /// Exact branch and bound (Ch. 2 §4.1); slow beyond a dozen open requests.
    BranchAndBound,
}

/// The stochastic policy's prediction error and scenario count (Peng Ch. 3 §2–4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MsaSettings {
    /// Fill ratio at which a request is predicted (Ch. 3 §5: 0.7).
    pub fill_ratio: f64,
    /// M, scenarios per decision (Ch. 3 §6.3: 50).
    pub scenarios: usize,
    /// p_e: a tray's bias is U(−p_e, p_e) · mean Δt_pick (Ch. 3 §4: ≤ 0.10).
    pub bias_fraction: f64,
    /// σ_e: standard deviation of the predicted fill time around its biased mean, s (30 s).
    pub sigma_s: f64,
    /// l: location noise U(−l, l) on the predicted full-tray point, m (0.5 m, SBAS).
    pub location_noise_m: f64,
    /// The robot waits this far short of the predicted point, m (Ch. 3 §3: 5 m); requests
    /// predicted to fill nearer than this to the furrow's end are rejected (§2.2).
    pub safety_m: f64,
}

impl MsaSettings {
    /// Peng Ch. 3's settings: FR 0.7, 50 scenarios, p_e 0.10, σ_e 30 s, 0.5 m, 5 m.
    pub const PAPER: MsaSettings = MsaSettings {
        fill_ratio: 0.7,
        scenarios: 50,
        bias_fraction: 0.10,
        sigma_s: 30.0,
        location_noise_m: 0.5,
        safety_m: 5.0,
    };
}

/// How full trays reach the collection station.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Policy {
    /// All-manual: every picker carries every tray (Seyyedhasani §4.2.1).
    Manual,
    /// Deterministic predictive scheduling (Peng Ch. 2 §3–5): a request with its exact fill
    /// time and place enters at `fill_ratio` (FR 1 is reactive scheduling); pickers always wait
    /// for their robot.
    Predictive {
        /// FR at which the request enters, 0 < FR ≤ 1.
        fill_ratio: f64,
        /// The scheduler.
        solver: Solver,
    },
    /// Stochastic predictive scheduling by MSA with rejection (Peng Ch. 3).
    Msa(MsaSettings),
}

impl Policy {
    /// Reactive scheduling: a request when the tray is full, scheduled by SRPT-CONVERT.
    pub const REACTIVE: Policy = Policy::Predictive {
        fill_ratio: 1.0,
        solver: Solver::SrptConvert,
    };

    /// The fill ratio at which requests enter (None for all-manual).
    pub fn fill_ratio(&self) -> Option<f64> {
        match self {
            Policy::Manual => None,
            Policy::Predictive { fill_ratio, .. } => Some(*fill_ratio),
            Policy::Msa(m) => Some(m.fill_ratio),
        }
    }

    /// A short name: manual, reactive, srpt, bab or msa.
    pub fn name(&self) -> &'static str {
        match self {
            Policy::Manual => "manual",
            Policy::Predictive { fill_ratio, .. } if *fill_ratio >= 1.0 => "reactive",
            Policy::Predictive {
                solver: Solver::SrptConvert,
                ..
            } => "srpt",
            Policy::Predictive {
                solver: Solver::BranchAndBound,
                ..
            } => "bab",
            Policy::Msa(_) => "msa",
        }
    }
}

/// Who carries the trays besides the pickers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Carriers {
    /// Nobody: all-manual.
    None,
    /// Tray-transport robots with separate headland and furrow speeds (Peng Ch. 2: 1.5 m/s
    /// both; Ch. 3: 0.4 on the headland, 1.2 in the furrows — its summary says 0.5).
    Robots {
        /// Number of robots.
        count: usize,
        /// Speed on the headland, m/s.
        headland_speed_m_per_s: f64,
        /// Speed inside a furrow, m/s.
        furrow_speed_m_per_s: f64,
    },
    /// k of the crew as runners, scheduled like robots, walking at the crew's mean walking
    /// speed and carrying one tray (the crew picks with N − k).
    Runners {
        /// Number of runners taken from the crew (the last k of it).
        count: usize,
    },
}

impl Carriers {
    /// Number of robots (0 unless robots).
    pub fn robots(&self) -> usize {
        match self {
            Carriers::Robots { count, .. } => *count,
            _ => 0,
        }
    }

    /// Number of runners (0 unless runners).
    pub fn runners(&self) -> usize {
        match self {
            Carriers::Runners { count } => *count,
            _ => 0,
        }
    }
}

/// One run's settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RunSetup {
    /// The transport policy.
    pub policy: Policy,
    /// Robots, runners or nobody.
    pub carriers: Carriers,
    /// Δt_L: tray exchange between picker and robot, s (Peng Ch. 2 §7.3: 5 s).
    pub load_s: f64,
    /// Δt_UL: the station worker's service of a robot's tray (unloading it and loading an
    /// empty one), s; a robot that finds the station busy waits in its line first (the line is
    /// shared with pickers carrying trays). Peng Ch. 2 §3 takes Δt_UL "based on idle time of
    /// pickers at collection station" in manual harvest, and Ch. 4 §4.3.1 observed about 8 s;
    /// with the line modelled that idle time is a service plus a wait, and the picker's service
    /// fitted to the 84.5 s manual figure has a mean of 6 s (with its 2.1 s mean wait, 8.1 s at
    /// the station; [`super::peng_2021_crew`]). The same worker serves a robot's tray: 6 s.
    pub unload_s: f64,
    /// Δt: the time step, s (Peng and Seyyedhasani: 0.5 s).
    pub step_s: f64,
}

impl RunSetup {
    /// The papers' constants (Δt_L 5 s, Δt 0.5 s) and Δt_UL 6 s with this policy and carriers.
    pub fn new(policy: Policy, carriers: Carriers) -> Self {
        Self {
            policy,
            carriers,
            load_s: 5.0,
            unload_s: 6.0,
            step_s: 0.5,
        }
    }

    /// Checks that the policy and carriers go together and the numbers make sense.
    pub fn validate(&self, crew: usize) -> Result<(), SimError> {
        let bad = |m: String| Err(SimError::InvalidStrategy(m));
        let carriers = self.carriers.robots() + self.carriers.runners();
        match (self.policy, carriers) {
            (Policy::Manual, 0) => {}
            (Policy::Manual, _) => {
                return bad("all-manual harvest has no robots or runners".into());
            }
            (_, 0) => {
                return bad(format!(
                    "policy {} needs robots or runners",
                    self.policy.name()
                ));
            }
            _ => {}
        }
        let out_of_range = |m: String| Err(SimError::InvalidSetting(m));
        if let Some(fr) = self.policy.fill_ratio()
            && !(0.0..=1.0).contains(&fr)
        {
            return out_of_range(format!("the fill ratio must be from 0 to 1, not {fr}"));
        }
        if let Policy::Msa(m) = self.policy {
            if m.scenarios == 0 {
                return out_of_range("MSA needs at least one scenario".into());
            }
            for (name, value) in [
                ("the bias fraction", m.bias_fraction),
                ("the prediction error", m.sigma_s),
                ("the safety distance", m.safety_m),
                ("the location noise", m.location_noise_m),
            ] {
                if !(value.is_finite() && value >= 0.0) {
                    return out_of_range(format!(
                        "{name} must be a number of 0 or more, not {value}"
                    ));
                }
            }
        }
        if let Carriers::Robots {
            headland_speed_m_per_s: h,
            furrow_speed_m_per_s: f,
            ..
        } = self.carriers
            && !(h > 0.0 && f > 0.0 && h.is_finite() && f.is_finite())
        {
            return out_of_range(format!(
                "robot speeds must be positive, not {h} and {f} m/s"
            ));
        }
        if self.carriers.runners() >= crew {
            return Err(SimError::InvalidTeam(format!(
                "{} runners leave no pickers in a crew of {crew}",
                self.carriers.runners()
            )));
        }
        if !(self.step_s > 0.0 && self.load_s >= 0.0 && self.unload_s >= 0.0) {
            return out_of_range(
                "the step must be positive and the tray times non-negative".into(),
            );
        }
        Ok(())
    }
}
