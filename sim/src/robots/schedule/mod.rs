//! The robots' scheduling problem (Peng 2021 Ch. 2 §3): transport requests as jobs on parallel
//! machines (the robots) with release dates, minimising the sum of completion times
//! (Pm | r_i | Σ C_i). All times are seconds from the decision instant (t = 0).
//!
//! Machine availability Δt_A (Eq. 9, Eq. 16) is a slice `available_s`, one entry per robot:
//! a job on robot k starts no earlier than `available_s[k]` and no earlier than its release.
//!
//! - [`srpt_convert`]: the default, Phillips, Stein and Wein's CONVERT of preemptive SRPT on one
//!   fast machine (Ch. 2 §4.2).
//! - [`branch_and_bound`]: exact for small sets (Ch. 2 §4.1), with the bound [`lower_bound`].
//! - [`srlpt`], [`consensus`], [`msa`]: Ch. 3's scenario heuristic with rejection and the
//!   consensus of scenario plans (Ch. 3 §2.2–2.3); [`scenario_optimum`] is its exact reference.

mod bab;
mod bound;
mod scenario;
mod srpt;

pub use bab::{Search, branch_and_bound, branch_and_bound_limited};
pub use bound::lower_bound;
pub use scenario::{
    Consensus, MAX_EXACT_REQUESTS, ScenarioJob, ScenarioPlan, consensus, msa, scenario_cost_s,
    scenario_optimum, srlpt,
};
pub use srpt::srpt_convert;

use thiserror::Error;

/// Slack allowed when comparing computed times (they are sums of the inputs), s.
const TIME_EPS_S: f64 = 1e-9;

/// One tray-transport request as a scheduling job (Peng Ch. 2 §3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Job {
    /// The request's id, as the caller numbers them.
    pub id: usize,
    /// Release delay Δt_r (Eq. 10): the earliest a robot may leave the station for it, s from now.
    pub release_s: f64,
    /// Processing time Δt_p (Eq. 7): out, exchange, back and unload, s.
    pub processing_s: f64,
}

/// One job placed on one machine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assignment {
    /// The job's [`Job::id`].
    pub job: usize,
    /// The machine (robot), an index into the availability slice.
    pub machine: usize,
    /// When the robot leaves the station, s from now (≥ release and ≥ the machine's availability).
    pub start_s: f64,
}

/// A schedule of every job given to a scheduler.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Schedule {
    /// One entry per job, in start order.
    pub assignments: Vec<Assignment>,
}

/// Why a schedule is not a feasible schedule of the given jobs (see [`Schedule::check`]).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ScheduleError {
    /// Two jobs given to the scheduler share an id.
    #[error("job id {0} is given twice")]
    DuplicateJob(usize),
    /// A job is not in the schedule.
    #[error("job {0} is not scheduled")]
    Missing(usize),
    /// A job is scheduled more than once.
    #[error("job {0} is scheduled more than once")]
    Repeated(usize),
    /// The schedule names a job that was not given.
    #[error("job {0} is scheduled but was not given")]
    Unknown(usize),
    /// The schedule uses a machine index beyond the availability slice.
    #[error("job {job} is on machine {machine}, but there are only {machines} machines")]
    NoSuchMachine {
        /// The job.
        job: usize,
        /// Its machine index.
        machine: usize,
        /// How many machines there are.
        machines: usize,
    },
    /// A job starts before its release (Eq. 16).
    #[error("job {job} starts at {start_s} s, before its release at {release_s} s")]
    BeforeRelease {
        /// The job.
        job: usize,
        /// Its start.
        start_s: f64,
        /// Its release.
        release_s: f64,
    },
    /// A job starts before its machine is available (Eq. 16).
    #[error(
        "job {job} starts at {start_s} s, before machine {machine} is available at {available_s} s"
    )]
    BeforeAvailable {
        /// The job.
        job: usize,
        /// Its machine.
        machine: usize,
        /// Its start.
        start_s: f64,
        /// The machine's availability.
        available_s: f64,
    },
    /// Two jobs overlap on one machine (Eq. 19).
    #[error("jobs {first} and {second} overlap on machine {machine}")]
    Overlap {
        /// The machine.
        machine: usize,
        /// The job that starts first.
        first: usize,
        /// The job that starts before the first one is done.
        second: usize,
    },
}

impl Schedule {
    /// Σ C_i, the objective of Ch. 2 Eq. 11–14: each assignment's start plus its job's
    /// processing time. NaN if an assignment names a job not in `jobs` (see [`Schedule::check`]).
    pub fn sum_completion_s(&self, jobs: &[Job]) -> f64 {
        self.assignments
            .iter()
            .map(|a| {
                jobs.iter()
                    .find(|j| j.id == a.job)
                    .map_or(f64::NAN, |j| a.start_s + j.processing_s)
            })
            .sum()
    }

    /// Checks that this is a feasible schedule of `jobs` on machines available at `available_s`:
    /// each job exactly once (Eq. 12–13), no start before its release or its machine's
    /// availability (Eq. 16), no two jobs overlapping on one machine (Eq. 19).
    pub fn check(&self, jobs: &[Job], available_s: &[f64]) -> Result<(), ScheduleError> {
        for (i, job) in jobs.iter().enumerate() {
            if jobs[..i].iter().any(|j| j.id == job.id) {
                return Err(ScheduleError::DuplicateJob(job.id));
            }
        }
        let mut seen = vec![false; jobs.len()];
        for a in &self.assignments {
            let index = jobs
                .iter()
                .position(|j| j.id == a.job)
                .ok_or(ScheduleError::Unknown(a.job))?;
            if std::mem::replace(&mut seen[index], true) {
                return Err(ScheduleError::Repeated(a.job));
            }
            let job = &jobs[index];
            let available = *available_s
                .get(a.machine)
                .ok_or(ScheduleError::NoSuchMachine {
                    job: a.job,
                    machine: a.machine,
                    machines: available_s.len(),
                })?;
            if a.start_s < job.release_s - TIME_EPS_S {
                return Err(ScheduleError::BeforeRelease {
                    job: a.job,
                    start_s: a.start_s,
                    release_s: job.release_s,
                });
            }
            if a.start_s < available - TIME_EPS_S {
                return Err(ScheduleError::BeforeAvailable {
                    job: a.job,
                    machine: a.machine,
                    start_s: a.start_s,
                    available_s: available,
                });
            }
        }
        if let Some(index) = seen.iter().position(|s| !s) {
            return Err(ScheduleError::Missing(jobs[index].id));
        }
        for machine in 0..available_s.len() {
            // (start, end, job) of this machine's jobs in start order.
            let mut spans: Vec<(f64, f64, usize)> = self
                .assignments
                .iter()
                .filter(|a| a.machine == machine)
                .filter_map(|a| {
                    let job = jobs.iter().find(|j| j.id == a.job)?;
                    Some((a.start_s, a.start_s + job.processing_s, a.job))
                })
                .collect();
            spans.sort_by(|x, y| x.0.total_cmp(&y.0));
            for pair in spans.windows(2) {
                if pair[1].0 < pair[0].1 - TIME_EPS_S {
                    return Err(ScheduleError::Overlap {
                        machine,
                        first: pair[0].2,
                        second: pair[1].2,
                    });
                }
            }
        }
        Ok(())
    }
}

/// Places `order` (indices into `jobs`) one by one, each on the machine that is free first
/// (lowest index on ties), starting at the later of its release and that machine's free time:
/// the list scheduling of CONVERT (Ch. 2 §4.2) and SRLPT's "first available robot".
fn list_schedule(jobs: &[Job], available_s: &[f64], order: &[usize]) -> Schedule {
    let mut free_s = available_s.to_vec();
    let mut assignments = Vec::with_capacity(order.len());
    for &index in order {
        let Some(machine) = first_free(&free_s) else {
            break;
        };
        let job = &jobs[index];
        let start_s = job.release_s.max(free_s[machine]);
        free_s[machine] = start_s + job.processing_s;
        assignments.push(Assignment {
            job: job.id,
            machine,
            start_s,
        });
    }
    sort_by_start(&mut assignments);
    Schedule { assignments }
}

/// The machine that is free first, lowest index on ties; `None` without machines.
fn first_free(free_s: &[f64]) -> Option<usize> {
    (0..free_s.len()).min_by(|&a, &b| free_s[a].total_cmp(&free_s[b]).then(a.cmp(&b)))
}

/// Start order, machine index on ties (the order [`Schedule::assignments`] promises).
fn sort_by_start(assignments: &mut [Assignment]) {
    assignments.sort_by(|a, b| {
        a.start_s
            .total_cmp(&b.start_s)
            .then(a.machine.cmp(&b.machine))
    });
}
