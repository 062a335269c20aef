//! The lower bound of the branch and bound (Peng Ch. 2 §4.1): two relaxations, the larger wins.

use super::Job;
use super::srpt::fast_machine_srpt;

/// A lower bound on Σ C_i of every feasible schedule of `jobs` on machines available at
/// `available_s` (Ch. 2 §4.1, after Nessah et al. 2007): the larger of two relaxations.
///
/// - **Fast machine, preemptive SRPT.** Let s(t) be the number of machines available by t.
///   Any feasible schedule runs at time t only jobs on available machines, each on one, so
///   it is also a schedule of one machine of speed s(t) that may split its speed among jobs
///   and preempt them, with the same completion times. On that machine preemptive SRPT is
///   optimal for Σ C_i: it minimises the number of unfinished jobs at every instant
///   (Schrage 1968), and a time-varying speed only reparametrises time monotonically
///   (work done W(t) = ∫ s), which keeps that property; Σ C_i is the integral of the number
///   unfinished. (P | r_j, pmtn | Σ C_j on m machines, where each job runs on at most one
///   machine, is NP-hard; that is *not* this bound.)
/// - **SPT without release dates.** Every job starts at or after a₀ = max(min_k Δt_A_k,
///   min_j r_j). Moving every machine's availability and every release to a₀ only enlarges the
///   feasible set; what is left is P || Σ C_j shifted by a₀, which SPT list scheduling solves
///   exactly (Conway, Maxwell and Miller 1967; Baker and Trietsch 2013).
///
/// Infinite if there are jobs but no machines; zero without jobs.
pub fn lower_bound(jobs: &[Job], available_s: &[f64]) -> f64 {
    if jobs.is_empty() {
        return 0.0;
    }
    if available_s.is_empty() {
        return f64::INFINITY;
    }
    let fast: f64 = fast_machine_srpt(jobs, available_s).iter().sum();
    fast.max(spt_bound(jobs, available_s))
}

/// Σ C_j of SPT on m identical machines all free at a₀, releases dropped (see [`lower_bound`]).
fn spt_bound(jobs: &[Job], available_s: &[f64]) -> f64 {
    let min_available = available_s.iter().copied().fold(f64::INFINITY, f64::min);
    let min_release = jobs
        .iter()
        .map(|j| j.release_s)
        .fold(f64::INFINITY, f64::min);
    let start = min_available.max(min_release);
    let mut processing: Vec<f64> = jobs.iter().map(|j| j.processing_s).collect();
    processing.sort_by(f64::total_cmp);
    // In SPT order the j-th job (0-based) goes to machine j mod m, after the jobs j−m, j−2m, …
    let m = available_s.len();
    let mut machine_free = vec![start; m];
    let mut sum = 0.0;
    for (j, p) in processing.iter().enumerate() {
        let free = &mut machine_free[j % m];
        *free += p;
        sum += *free;
    }
    sum
}
