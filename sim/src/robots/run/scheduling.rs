//! Scheduling the open requests — SRPT-CONVERT or branch and bound (Peng Ch. 2), or MSA
//! (Ch. 3) — and dispatching robots at the instants the schedule sets.

use super::{Request, RequestState, Robot, RobotMode, World};
use crate::error::SimError;
use crate::robots::block::{Place, Section};
use crate::robots::msa::{MsaContext, OpenRequest, msa_decision};
use crate::robots::policy::{MsaSettings, Policy, Solver};
use crate::robots::schedule::{self, Job};

/// Nodes the branch-and-bound solver may visit per decision before it settles for the best
/// schedule found (it starts from SRPT-CONVERT's): with many open requests at a low fill ratio
/// the exact search would not end in a simulation's lifetime.
const BAB_NODE_LIMIT: u64 = 200_000;

impl World<'_> {
    pub(super) fn schedule(&mut self) -> Result<(), SimError> {
        if !self.dirty
            || !self
                .robots
                .iter()
                .any(|r| matches!(r.mode, RobotMode::Available))
        {
            return Ok(());
        }
        self.dirty = false;
        let open: Vec<usize> = (0..self.requests.len())
            .filter(|&i| self.requests[i].state == RequestState::Open)
            .collect();
        if open.is_empty() {
            self.table.clear();
            return Ok(());
        }
        let available: Vec<f64> = (0..self.robots.len())
            .map(|r| self.available_in_s(r))
            .collect();
        match self.setup.policy {
            Policy::Manual => {}
            Policy::Predictive { solver, .. } => {
                self.schedule_deterministic(&open, &available, solver)
            }
            Policy::Msa(m) => self.schedule_msa(&open, &available, m),
        }
        Ok(())
    }

    /// Pm | r_i | Σ C_i over the open requests (Peng Ch. 2 §3, Eq. 7–16).
    fn schedule_deterministic(&mut self, open: &[usize], available: &[f64], solver: Solver) {
        let (l, ul) = (self.setup.load_s, self.setup.unload_s);
        let jobs: Vec<Job> = open
            .iter()
            .map(|&id| {
                let req = self.requests[id];
                let u = self.carrier_time_s(self.station(req.place.section), req.place);
                Job {
                    id,
                    release_s: (req.fill_at_s - self.t - u).max(0.0),
                    processing_s: 2.0 * u + l + ul,
                }
            })
            .collect();
        let schedule = match solver {
            Solver::SrptConvert => schedule::srpt_convert(&jobs, available),
            Solver::BranchAndBound => {
                let search = schedule::branch_and_bound_limited(&jobs, available, BAB_NODE_LIMIT);
                self.searches.decisions += 1;
                self.searches.proven += u64::from(search.proven_optimal);
                search.schedule
            }
        };
        self.table = schedule
            .assignments
            .iter()
            .map(|a| (a.job, self.t + a.start_s))
            .collect();
        self.table.sort_by(|a, b| a.1.total_cmp(&b.1));
    }

    /// MSA (Peng Ch. 3 §2): M sampled scenarios, each solved by SRLPT with rejection, combined
    /// by consensus; the first requests of the consensus go to the free robots at their
    /// expected release instants.
    fn schedule_msa(&mut self, open: &[usize], available: &[f64], m: MsaSettings) {
        let requests: Vec<OpenRequest> = open
            .iter()
            .map(|&id| {
                let req = self.requests[id];
                let picker = self.pickers[req.picker];
                OpenRequest {
                    id,
                    mean_fill_s: (req.fill_at_s - self.t).max(0.0),
                    sd_fill_s: req.fill_sd_s,
                    picker_at: picker.spot,
                    pick_speed_m_per_s: self.draws[req.picker][picker.tray].pick_speed_m_per_s,
                }
            })
            .collect();
        let ctx = MsaContext {
            block: self.block,
            stations: [self.station(Section::Lower), self.station(Section::Upper)],
            headland_speed_m_per_s: self.headland_speed,
            furrow_speed_m_per_s: self.furrow_speed,
            self_speed_m_per_s: self.mean_walk_speed,
            load_s: self.setup.load_s,
            unload_s: self.setup.unload_s,
        };
        let order = msa_decision(&ctx, &requests, available, &m, &mut self.rng);
        let free = self
            .robots
            .iter()
            .filter(|r| matches!(r.mode, RobotMode::Available))
            .count();
        self.table = order
            .into_iter()
            .take(free)
            .map(|id| {
                let req = self.requests[id];
                let u = self.carrier_time_s(self.station(req.place.section), self.wait_place(req));
                (id, self.t + (req.fill_at_s - self.t - u).max(0.0))
            })
            .collect();
        self.table.sort_by(|a, b| a.1.total_cmp(&b.1));
    }

    /// Where a robot waits for `req`: its predicted place, or 5 m short of it under MSA.
    fn wait_place(&self, req: Request) -> Place {
        let mut place = req.place;
        if let Policy::Msa(m) = self.setup.policy {
            place.depth_m = (place.depth_m - m.safety_m).max(0.0);
        }
        place
    }

    pub(super) fn dispatch(&mut self) {
        while let Some(&(id, at)) = self.table.first() {
            if at > self.t + 1e-9 {
                return;
            }
            let Some(r) = self
                .robots
                .iter()
                .position(|r| matches!(r.mode, RobotMode::Available))
            else {
                return;
            };
            self.table.remove(0);
            if self.requests[id].state != RequestState::Open {
                continue;
            }
            let req = self.requests[id];
            let to = self.wait_place(req);
            let station = self.station(to.section);
            self.requests[id].state = RequestState::Dispatched;
            self.robots[r] = Robot {
                mode: RobotMode::ToDispatch {
                    leg: self.carrier_leg(station, to),
                    request: id,
                },
                at: to,
            };
        }
    }
}
