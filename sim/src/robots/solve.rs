//! The model's own small schedulers, used until `schedule/` (written on another branch) has
//! them: SRPT-CONVERT for Pm | r_i | Σ C_i (Peng Ch. 2 §4.2), and SRLPT with rejection for one
//! sampled scenario of the stochastic policy (Peng Ch. 3 §2.2).

use super::schedule::{Assignment, Job, Schedule};

/// SRPT-CONVERT (Phillips, Stein & Wein 1998, as Peng Ch. 2 §4.2 uses it): preemptive SRPT on
/// one machine m times as fast as one robot, then the jobs list-scheduled in the order they
/// complete there, each on the machine where it can start first (not before its release nor
/// the machine's availability).
pub fn srpt_convert(jobs: &[Job], available_s: &[f64]) -> Schedule {
    if jobs.is_empty() || available_s.is_empty() {
        return Schedule::default();
    }
    let speed = available_s.len() as f64;
    let mut remaining: Vec<f64> = jobs.iter().map(|j| j.processing_s / speed).collect();
    let mut done = vec![false; jobs.len()];
    let mut order = Vec::with_capacity(jobs.len());
    let mut t = 0.0f64;
    while order.len() < jobs.len() {
        let running = (0..jobs.len())
            .filter(|&i| !done[i] && jobs[i].release_s <= t + 1e-9)
            .min_by(|&a, &b| remaining[a].total_cmp(&remaining[b]).then(a.cmp(&b)));
        let next_release = jobs
            .iter()
            .enumerate()
            .filter(|(i, j)| !done[*i] && j.release_s > t + 1e-9)
            .map(|(_, j)| j.release_s)
            .fold(f64::INFINITY, f64::min);
        match running {
            None => t = next_release,
            Some(i) => {
                let finish = t + remaining[i];
                if finish <= next_release {
                    t = finish;
                    remaining[i] = 0.0;
                    done[i] = true;
                    order.push(i);
                } else {
                    remaining[i] -= next_release - t;
                    t = next_release;
                }
            }
        }
    }
    let mut free = available_s.to_vec();
    let assignments = order
        .into_iter()
        .map(|i| {
            let job = jobs[i];
            let machine = (0..free.len())
                .min_by(|&a, &b| {
                    free[a]
                        .max(job.release_s)
                        .total_cmp(&free[b].max(job.release_s))
                        .then(a.cmp(&b))
                })
                .unwrap_or(0);
            let start_s = free[machine].max(job.release_s);
            free[machine] = start_s + job.processing_s;
            Assignment {
                job: job.id,
                machine,
                start_s,
            }
        })
        .collect();
    Schedule { assignments }
}

/// One request of a sampled scenario for SRLPT with rejection (Peng Ch. 3 §2, Table 7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScenarioJob {
    /// The request's id.
    pub id: usize,
    /// Δt_f: time until the tray is full, s from now.
    pub fill_s: f64,
    /// Δt_u: robot's one-way travel time to the dispatch point, s.
    pub travel_s: f64,
    /// Δt_p = 2 Δt_u + Δt_L + Δt_UL (Eq 7), s.
    pub processing_s: f64,
    /// Δt_L, s.
    pub load_s: f64,
    /// Δt_T = 2 Δt_uP + Δt_UL (Eq 23): what carrying the tray costs the picker, s.
    pub self_transport_s: f64,
    /// The full-tray point is less than 5 m from the furrow's end: rejected outright (§2.2).
    pub near_end: bool,
}

/// A scenario's plan: requests served, in start order, and requests rejected.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScenarioPlan {
    /// Ids of the requests a robot serves, in the order the robots start them.
    pub served: Vec<usize>,
    /// Ids of the requests the pickers carry themselves.
    pub rejected: Vec<usize>,
}

/// SRLPT with rejection (Peng Ch. 3 §2.2): whenever a robot is free, of the requests whose
/// release (Δt_f − Δt_u) has come, the one with the longest processing time goes to it —
/// unless the robot would give the picker back an empty tray later than carrying the tray
/// would (t^CR > t^CP, Eq 24–25), in which case that request is rejected. Requests nearer
/// than 5 m to the furrow's end are rejected first.
pub fn srlpt_with_rejection(jobs: &[ScenarioJob], available_s: &[f64]) -> ScenarioPlan {
    let mut plan = ScenarioPlan::default();
    let mut pending: Vec<ScenarioJob> = Vec::with_capacity(jobs.len());
    for j in jobs {
        if j.near_end {
            plan.rejected.push(j.id);
        } else {
            pending.push(*j);
        }
    }
    if available_s.is_empty() {
        plan.rejected.extend(pending.iter().map(|j| j.id));
        return plan;
    }
    let mut free = available_s.to_vec();
    let release = |j: &ScenarioJob| (j.fill_s - j.travel_s).max(0.0);
    while !pending.is_empty() {
        let machine = (0..free.len())
            .min_by(|&a, &b| free[a].total_cmp(&free[b]))
            .unwrap_or(0);
        let mut at = free[machine];
        if pending.iter().all(|j| release(j) > at) {
            at = pending.iter().map(release).fold(f64::INFINITY, f64::min);
        }
        let pick = pending
            .iter()
            .enumerate()
            .filter(|(_, j)| release(j) <= at)
            .max_by(|(_, a), (_, b)| a.processing_s.total_cmp(&b.processing_s))
            .map(|(i, _)| i)
            .unwrap_or(0);
        let job = pending.swap_remove(pick);
        let start = at.max(release(&job));
        let robot_back_s = start + job.travel_s + job.load_s;
        let self_back_s = job.fill_s + job.self_transport_s;
        if robot_back_s > self_back_s {
            plan.rejected.push(job.id);
        } else {
            free[machine] = start + job.processing_s;
            plan.served.push(job.id);
        }
    }
    plan
}

/// The consensus of scenario plans (Peng Ch. 3 §2.3): each request scores −1 in a scenario
/// that rejects it and N − O_i in one that serves it O_i-th (1-based) of N served; the order is
/// by total score, best first (ties by id). The paper's score alone would never send a robot
/// to a lone request (served first of one scores 0), so a request is kept when more scenarios
/// serve it than reject it, and the others are left to their pickers.
pub fn consensus(plans: &[ScenarioPlan]) -> Vec<usize> {
    // id → (score, scenarios serving it minus scenarios rejecting it)
    let mut score: std::collections::BTreeMap<usize, (i64, i64)> = Default::default();
    for plan in plans {
        let n = plan.served.len() as i64;
        for (o, id) in plan.served.iter().enumerate() {
            let e = score.entry(*id).or_default();
            e.0 += n - (o as i64 + 1);
            e.1 += 1;
        }
        for id in &plan.rejected {
            let e = score.entry(*id).or_default();
            e.0 -= 1;
            e.1 -= 1;
        }
    }
    let mut ranked: Vec<(usize, i64)> = score
        .into_iter()
        .filter(|(_, (_, majority))| *majority > 0)
        .map(|(id, (s, _))| (id, s))
        .collect();
    ranked.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    ranked.into_iter().map(|(id, _)| id).collect()
}

/// The most open requests [`branch_and_bound`] solves exactly; beyond it, SRPT-CONVERT.
pub const EXACT_LIMIT: usize = 10;

/// Exact Pm | r_i | Σ C_i by depth-first branch and bound over schedules built in order of
/// start time (every schedule whose jobs start as early as their machine and release allow
/// can be built so, and one of those is optimal for Σ C_i). The bound adds, for each job not
/// yet placed, its release or the earliest start still possible plus its processing time — a
/// relaxation of both machine capacity and release (valid, never above the optimum). Above
/// [`EXACT_LIMIT`] jobs it returns SRPT-CONVERT's schedule.
pub fn branch_and_bound(jobs: &[Job], available_s: &[f64]) -> Schedule {
    let upper = srpt_convert(jobs, available_s);
    if jobs.len() > EXACT_LIMIT || available_s.is_empty() {
        return upper;
    }
    let cost = |s: &Schedule| -> f64 {
        s.assignments
            .iter()
            .map(|a| {
                a.start_s
                    + jobs
                        .iter()
                        .find(|j| j.id == a.job)
                        .map_or(0.0, |j| j.processing_s)
            })
            .sum()
    };
    struct Search<'a> {
        jobs: &'a [Job],
        free: Vec<f64>,
        placed: Vec<bool>,
        path: Vec<Assignment>,
        best: Vec<Assignment>,
        best_cost: f64,
    }
    impl Search<'_> {
        fn go(&mut self, cost: f64, last_start: f64) {
            if self.path.len() == self.jobs.len() {
                if cost < self.best_cost - 1e-9 {
                    self.best_cost = cost;
                    self.best = self.path.clone();
                }
                return;
            }
            let earliest = self.free.iter().copied().fold(f64::INFINITY, f64::min);
            let bound: f64 = cost
                + self
                    .jobs
                    .iter()
                    .zip(&self.placed)
                    .filter(|(_, p)| !**p)
                    .map(|(j, _)| j.release_s.max(earliest).max(last_start) + j.processing_s)
                    .sum::<f64>();
            if bound >= self.best_cost - 1e-9 {
                return;
            }
            for i in 0..self.jobs.len() {
                if self.placed[i] {
                    continue;
                }
                let job = self.jobs[i];
                let mut seen: Vec<f64> = Vec::new();
                for k in 0..self.free.len() {
                    // Machines free at the same instant are interchangeable.
                    if seen.iter().any(|f| (f - self.free[k]).abs() < 1e-9) {
                        continue;
                    }
                    seen.push(self.free[k]);
                    let start = self.free[k].max(job.release_s);
                    if start < last_start - 1e-9 {
                        continue;
                    }
                    let before = self.free[k];
                    self.free[k] = start + job.processing_s;
                    self.placed[i] = true;
                    self.path.push(Assignment {
                        job: job.id,
                        machine: k,
                        start_s: start,
                    });
                    self.go(cost + start + job.processing_s, start);
                    self.path.pop();
                    self.placed[i] = false;
                    self.free[k] = before;
                }
            }
        }
    }
    let best_cost = cost(&upper);
    let mut search = Search {
        jobs,
        free: available_s.to_vec(),
        placed: vec![false; jobs.len()],
        path: Vec::with_capacity(jobs.len()),
        best: upper.assignments.clone(),
        best_cost: best_cost + 1e-6,
    };
    search.go(0.0, f64::NEG_INFINITY);
    let mut assignments = search.best;
    assignments.sort_by(|a, b| a.start_s.total_cmp(&b.start_s));
    Schedule { assignments }
}
