//! Exact branch and bound for Pm | r_i | Σ C_i with machine availability (Peng Ch. 2 §4.1).

use super::{Assignment, Job, Schedule, TIME_EPS_S, lower_bound, sort_by_start, srpt_convert};

/// What a (possibly limited) branch and bound found.
#[derive(Clone, Debug, PartialEq)]
pub struct Search {
    /// The best schedule found (at worst SRPT-CONVERT's, the first incumbent).
    pub schedule: Schedule,
    /// Search nodes visited.
    pub nodes: u64,
    /// True if the search finished, so `schedule` is optimal; false if it stopped at the node
    /// limit (or there are jobs but no machines).
    pub proven_optimal: bool,
}

/// The exact optimum of Pm | r_i | Σ C_i with availabilities `available_s` (Ch. 2 §4.1), by
/// [`branch_and_bound_limited`] without a node limit. Exponential: meant for up to ~10 jobs.
pub fn branch_and_bound(jobs: &[Job], available_s: &[f64]) -> Schedule {
    branch_and_bound_limited(jobs, available_s, u64::MAX).schedule
}

/// Branch and bound over schedules built by appending one job at a time to one machine
/// (Ch. 2 §4.1), visiting at most `node_limit` nodes; [`Search::proven_optimal`] says
/// whether it finished.
///
/// The incumbent starts as SRPT-CONVERT's schedule; a node is pruned when its fixed Σ C plus
/// [`lower_bound`] of the rest (machines free when their last fixed job ends, releases
/// raised to the node's last start) cannot beat it. Dominance rules, each keeping at least one
/// optimal schedule (Σ C_i is regular: no job gains from starting later):
///
/// 1. *Semi-active.* Each job starts as early as its machine's sequence allows,
///    max(release, machine free). Any schedule can be shifted left to this without raising a
///    completion, so optimising over per-machine sequences suffices.
/// 2. *Start order.* Jobs are appended in non-decreasing start time. Every semi-active
///    schedule is produced this way (sort its jobs by start), so nothing is lost; it stops the
///    same schedule being built in every interleaving of its machines.
/// 3. *Identical machines.* Among machines free at the same instant only the lowest index is
///    tried: the rest of the schedule depends on a machine only through when it is free, so
///    swapping what two such machines do next changes nothing.
/// 4. *Active.* Job j is not appended to machine k at start s if another unscheduled job i
///    could run on k before it: max(r_i, free_k) + p_i ≤ s and max(r_i, free_k) < s. Moving i
///    there keeps j's start, makes i start strictly earlier than it would (by rule 2 i starts
///    at ≥ s), and shifting left what followed i cannot delay anything. So such a schedule is
///    matched by one with no larger Σ C and a strictly smaller sum of start times; an optimal
///    schedule with the least sum of starts is never cut by this rule.
pub fn branch_and_bound_limited(jobs: &[Job], available_s: &[f64], node_limit: u64) -> Search {
    let incumbent = srpt_convert(jobs, available_s);
    if available_s.is_empty() {
        return Search {
            schedule: incumbent,
            nodes: 0,
            proven_optimal: jobs.is_empty(),
        };
    }
    let mut search = Tree {
        jobs,
        best_sum: incumbent.sum_completion_s(jobs),
        best: incumbent.assignments,
        nodes: 0,
        node_limit,
        stopped: false,
        free_s: available_s.to_vec(),
        scheduled: vec![false; jobs.len()],
        path: Vec::with_capacity(jobs.len()),
    };
    search.visit(f64::NEG_INFINITY, 0.0);
    let mut assignments = search.best;
    sort_by_start(&mut assignments);
    Search {
        schedule: Schedule { assignments },
        nodes: search.nodes,
        proven_optimal: !search.stopped,
    }
}

/// The search state: the partial schedule on the path from the root, and the incumbent.
struct Tree<'a> {
    jobs: &'a [Job],
    best_sum: f64,
    best: Vec<Assignment>,
    nodes: u64,
    node_limit: u64,
    stopped: bool,
    free_s: Vec<f64>,
    scheduled: Vec<bool>,
    path: Vec<Assignment>,
}

impl Tree<'_> {
    fn visit(&mut self, last_start_s: f64, fixed_sum_s: f64) {
        if self.stopped {
            return;
        }
        if self.nodes >= self.node_limit {
            self.stopped = true;
            return;
        }
        self.nodes += 1;
        if self.path.len() == self.jobs.len() {
            if fixed_sum_s < self.best_sum - TIME_EPS_S {
                self.best_sum = fixed_sum_s;
                self.best = self.path.clone();
            }
            return;
        }
        let rest: Vec<Job> = self
            .jobs
            .iter()
            .zip(&self.scheduled)
            .filter(|(_, done)| !**done)
            .map(|(job, _)| Job {
                release_s: job.release_s.max(last_start_s),
                ..*job
            })
            .collect();
        if fixed_sum_s + lower_bound(&rest, &self.free_s) >= self.best_sum - TIME_EPS_S {
            return;
        }
        for (j, machine, start_s) in self.children(last_start_s) {
            let job = self.jobs[j];
            let completion_s = start_s + job.processing_s;
            let before = std::mem::replace(&mut self.free_s[machine], completion_s);
            self.scheduled[j] = true;
            self.path.push(Assignment {
                job: job.id,
                machine,
                start_s,
            });
            self.visit(start_s, fixed_sum_s + completion_s);
            self.path.pop();
            self.scheduled[j] = false;
            self.free_s[machine] = before;
        }
    }

    /// (job index, machine, start) of every child allowed by the dominance rules, the earliest
    /// completion first so that good incumbents are found early.
    fn children(&self, last_start_s: f64) -> Vec<(usize, usize, f64)> {
        let mut children = Vec::new();
        for machine in 0..self.free_s.len() {
            let free = self.free_s[machine];
            if self.free_s[..machine].contains(&free) {
                continue; // rule 3
            }
            for (j, job) in self.jobs.iter().enumerate() {
                if self.scheduled[j] {
                    continue;
                }
                let start_s = job.release_s.max(free);
                if start_s < last_start_s {
                    continue; // rule 2
                }
                let fits_before = self.jobs.iter().enumerate().any(|(i, other)| {
                    let other_start = other.release_s.max(free);
                    i != j
                        && !self.scheduled[i]
                        && other_start < start_s
                        && other_start + other.processing_s <= start_s
                });
                if fits_before {
                    continue; // rule 4
                }
                children.push((j, machine, start_s));
            }
        }
        children.sort_by(|a, b| {
            let ca = a.2 + self.jobs[a.0].processing_s;
            let cb = b.2 + self.jobs[b.0].processing_s;
            ca.total_cmp(&cb)
        });
        children
    }
}
