//! Ch. 3's scenario scheduling with rejection (Peng Ch. 3 §2): one sampled scenario's requests,
//! the SRLPT heuristic (§2.2), its exact reference (§2.1's problem, by enumeration), and the
//! consensus of the scenarios' plans (§2.3).

use super::{
    Assignment, Job, Schedule, TIME_EPS_S, branch_and_bound, first_free, lower_bound, sort_by_start,
};

/// One request of one sampled scenario (Ch. 3 §2, Table 7): the robot job plus what the picker
/// does without a robot. Times are s from the decision instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScenarioJob {
    /// The robot job: release Δt_r = max(Δt_f − Δt_u, 0) and processing Δt_p (Eq. 7, 10).
    pub job: Job,
    /// Δt_f: when the tray is full.
    pub full_s: f64,
    /// Δt_u + Δt_L: from the robot leaving the station until the picker, tray exchanged,
    /// resumes picking (Eq. 25: t_CR = t_d + Δt_u + Δt_L).
    pub resume_delay_s: f64,
    /// Δt_T = 2 Δt_uP + Δt_UL: the picker carrying the full tray to the station and walking
    /// back (Eq. 23).
    pub self_transport_s: f64,
    /// The full tray is less than 5 m from the row end: always rejected (§2.2).
    pub near_row_end: bool,
}

impl ScenarioJob {
    /// t_CP = Δt_f + Δt_T (Eq. 24): when the picker resumes picking after carrying the tray.
    pub fn self_transport_done_s(&self) -> f64 {
        self.full_s + self.self_transport_s
    }

    /// t_CR (Eq. 25): when the picker resumes picking if a robot leaves at `start_s`.
    pub fn robot_done_s(&self, start_s: f64) -> f64 {
        start_s + self.resume_delay_s
    }

    /// The rejection rule (§2 intro, §2.2): rejected near the row end, or when a robot leaving
    /// at `start_s` would let the picker resume strictly later than carrying the tray would.
    pub fn rejected_at(&self, start_s: f64) -> bool {
        self.near_row_end || self.robot_done_s(start_s) > self.self_transport_done_s() + TIME_EPS_S
    }
}

/// One scenario's plan: the served requests' schedule and the rejected ones.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScenarioPlan {
    /// The requests robots serve, in start (serving) order.
    pub schedule: Schedule,
    /// The ids of the requests the pickers carry themselves.
    pub rejected: Vec<usize>,
}

impl ScenarioPlan {
    /// The served requests' ids in serving order (the scenario's serving order of §2.3).
    pub fn served(&self) -> impl Iterator<Item = usize> + '_ {
        self.schedule.assignments.iter().map(|a| a.job)
    }
}

/// Σ Δt_N (Eq. 26) of a plan: for a served request its picker's wait plus the exchange,
/// t_CR − Δt_f; for a rejected one the self-transport Δt_T. NaN if the plan names a job not in
/// `jobs`.
pub fn scenario_cost_s(jobs: &[ScenarioJob], plan: &ScenarioPlan) -> f64 {
    let find = |id: usize| jobs.iter().find(|j| j.job.id == id);
    let served: f64 = plan
        .schedule
        .assignments
        .iter()
        .map(|a| find(a.job).map_or(f64::NAN, |j| j.robot_done_s(a.start_s) - j.full_s))
        .sum();
    let rejected: f64 = plan
        .rejected
        .iter()
        .map(|&id| find(id).map_or(f64::NAN, |j| j.self_transport_s))
        .sum();
    served + rejected
}

/// SRLPT with rejection (Ch. 3 §2.2), one scenario's OPTIMAL-SCHEDULE heuristic.
///
/// Requests near the row end are rejected first. Then, repeatedly, the robot free first
/// (lowest index on ties; robot k first free at `available_s[k]`) takes, among the pending
/// requests released by then (the pool; if it is empty, the robot waits for the next release),
/// the one with the longest processing time (ties: earlier release, then input order). If that
/// robot would serve it later than the picker could carry it ([`ScenarioJob::rejected_at`]), the
/// request is rejected and the robot, still free, chooses again. Without robots every request
/// is rejected.
pub fn srlpt(jobs: &[ScenarioJob], available_s: &[f64]) -> ScenarioPlan {
    let mut rejected = Vec::new();
    let mut pending: Vec<usize> = Vec::new();
    for (i, j) in jobs.iter().enumerate() {
        if j.near_row_end {
            rejected.push(j.job.id);
        } else {
            pending.push(i);
        }
    }
    let mut free_s = available_s.to_vec();
    let mut assignments = Vec::with_capacity(pending.len());
    while !pending.is_empty() {
        let Some(machine) = first_free(&free_s) else {
            rejected.extend(pending.iter().map(|&i| jobs[i].job.id));
            break;
        };
        let next_release = pending
            .iter()
            .map(|&i| jobs[i].job.release_s)
            .fold(f64::INFINITY, f64::min);
        let now_s = free_s[machine].max(next_release);
        let chosen = (0..pending.len())
            .filter(|&p| jobs[pending[p]].job.release_s <= now_s)
            .max_by(|&a, &b| {
                let (ja, jb) = (&jobs[pending[a]].job, &jobs[pending[b]].job);
                ja.processing_s
                    .total_cmp(&jb.processing_s)
                    .then(jb.release_s.total_cmp(&ja.release_s))
                    .then(b.cmp(&a))
            });
        // The pool holds at least the request released at `next_release`.
        let Some(p) = chosen else { break };
        let request = &jobs[pending.remove(p)];
        if request.rejected_at(now_s) {
            rejected.push(request.job.id);
            continue;
        }
        free_s[machine] = now_s + request.job.processing_s;
        assignments.push(Assignment {
            job: request.job.id,
            machine,
            start_s: now_s,
        });
    }
    sort_by_start(&mut assignments);
    ScenarioPlan {
        schedule: Schedule { assignments },
        rejected,
    }
}

/// The most requests (not near the row end) [`scenario_optimum`] accepts: 2^16 served sets.
pub const MAX_EXACT_REQUESTS: usize = 16;

/// The exact optimum of one scenario with rejection: the problem of Ch. 3 §2.1 (which the
/// paper solves as an integer program), with requests near the row end rejected as in SRLPT.
///
/// Enumerates every subset of the other requests as the served set; for a fixed served set
/// the cost is Σ C_i of its robot schedule plus constants (a served request costs
/// t_d + Δt_u + Δt_L − Δt_f = C_i + (Δt_u + Δt_L − Δt_f − Δt_p)), so [`branch_and_bound`]
/// gives the best schedule; a subset is skipped when [`lower_bound`] shows it cannot win.
/// An optimal plan never serves a request later than its self-transport: rejecting it instead
/// would lower its cost and delay nobody. Exponential twice over: meant for up to ~8
/// requests; `None` beyond [`MAX_EXACT_REQUESTS`] requests that are not near the row end.
pub fn scenario_optimum(jobs: &[ScenarioJob], available_s: &[f64]) -> Option<ScenarioPlan> {
    let (near, eligible): (Vec<&ScenarioJob>, Vec<&ScenarioJob>) =
        jobs.iter().partition(|j| j.near_row_end);
    if eligible.len() > MAX_EXACT_REQUESTS {
        return None;
    }
    let near_cost: f64 = near.iter().map(|j| j.self_transport_s).sum();
    let mut best: Option<(f64, ScenarioPlan)> = None;
    for mask in 0u64..(1u64 << eligible.len()) {
        let serves = |i: usize| mask >> i & 1 == 1;
        let mut robot_jobs = Vec::new();
        let mut rejected: Vec<usize> = near.iter().map(|j| j.job.id).collect();
        let mut offset = near_cost;
        for (i, j) in eligible.iter().enumerate() {
            if serves(i) {
                robot_jobs.push(j.job);
                offset += j.resume_delay_s - j.full_s - j.job.processing_s;
            } else {
                rejected.push(j.job.id);
                offset += j.self_transport_s;
            }
        }
        let best_cost = best.as_ref().map_or(f64::INFINITY, |b| b.0);
        if offset + lower_bound(&robot_jobs, available_s) >= best_cost - TIME_EPS_S {
            continue;
        }
        let schedule = branch_and_bound(&robot_jobs, available_s);
        let cost = offset + schedule.sum_completion_s(&robot_jobs);
        if cost < best_cost - TIME_EPS_S {
            best = Some((cost, ScenarioPlan { schedule, rejected }));
        }
    }
    best.map(|b| b.1)
}

/// The consensus of the scenarios' plans (Ch. 3 §2.3).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Consensus {
    /// The requests to serve, highest score first: robots go to them in this order.
    pub order: Vec<usize>,
    /// The requests whose total score is negative: the pickers carry these (our reading, see
    /// [`consensus`]).
    pub rejected: Vec<usize>,
    /// Every request's (id, total score), highest first.
    pub scores: Vec<(usize, i64)>,
}

/// Combines scenario plans into one serving order (Ch. 3 §2.3, after Bent and Van Hentenryck
/// 2004). `requests` lists the N request ids (every scenario holds the same N requests).
///
/// In each plan a request scores −1 if rejected and N − O if served O-th (O = 1 for the first
/// served, so a served request scores 0 … N − 1 and always more than a rejected one); a request
/// a plan neither serves nor rejects scores 0 there. Scores are summed over the plans and the
/// requests sorted by descending total (ties keep the order of `requests`).
///
/// Our reading of the rejections: the text dispatches robots down the consensus order and
/// rejects at run time a picker no robot reached by the fill instant; it names no rejected set.
/// We flag a request whose total is negative — the scenarios that reject it outweigh the
/// priority the others give it (a request every plan rejects scores −M) — and leave it out of
/// `order`, so no robot is sent where the plans on balance send none. The run-time rule (carry
/// the tray if no robot was sent by the fill instant) stays the model's.
pub fn consensus(plans: &[ScenarioPlan], requests: &[usize]) -> Consensus {
    let n = requests.len() as i64;
    let mut scores: Vec<(usize, i64)> = requests.iter().map(|&id| (id, 0)).collect();
    let mut add = |id: usize, score: i64| {
        if let Some(entry) = scores.iter_mut().find(|(r, _)| *r == id) {
            entry.1 += score;
        }
    };
    for plan in plans {
        for (position, id) in plan.served().enumerate() {
            add(id, n - (position as i64 + 1));
        }
        for &id in &plan.rejected {
            add(id, -1);
        }
    }
    // A stable sort keeps `requests`' order on ties.
    scores.sort_by_key(|&(_, score)| std::cmp::Reverse(score));
    let (order, rejected) = scores
        .iter()
        .partition::<Vec<_>, _>(|(_, score)| *score >= 0);
    Consensus {
        order: order.iter().map(|(id, _)| *id).collect(),
        rejected: rejected.iter().map(|(id, _)| *id).collect(),
        scores,
    }
}

/// One MSA decision's scheduling (Ch. 3 §2): SRLPT on each of the M sampled scenarios, then
/// their [`consensus`]. The request ids are the first scenario's, in its order; every scenario
/// must hold the same requests. Sampling the scenarios is the caller's.
pub fn msa(scenarios: &[Vec<ScenarioJob>], available_s: &[f64]) -> Consensus {
    let Some(first) = scenarios.first() else {
        return Consensus::default();
    };
    let requests: Vec<usize> = first.iter().map(|j| j.job.id).collect();
    let plans: Vec<ScenarioPlan> = scenarios.iter().map(|s| srlpt(s, available_s)).collect();
    consensus(&plans, &requests)
}
