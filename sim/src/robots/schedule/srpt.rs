//! SRPT-CONVERT (Peng Ch. 2 §4.2; Phillips, Stein and Wein 1998): preemptive SRPT on one
//! machine m times as fast, then list scheduling in the order jobs complete there.

use super::{Job, Schedule, list_schedule};

/// SRPT-CONVERT, the default scheduler (Ch. 2 §4.2).
///
/// 1. Relax: the m robots become one machine that may run a job on all of them at once
///    (Peng's "simultaneously processed on all the available machines"), with preemption;
///    schedule it by preemptive SRPT (a released job with the shortest remaining work runs; a
///    newly released job with strictly less work interrupts it).
/// 2. CONVERT: take the jobs in the order they complete in that relaxed schedule and place each
///    on the robot that is free first, at the later of its release and that robot's free time.
///
/// **How availability Δt_A (Eq. 9, 16) enters.** In step 1 the fast machine's speed at time t
/// is the number of robots available by t (`available_s[k] ≤ t`): m once every robot is back,
/// none before the first one is. In step 2 robot k is first free at `available_s[k]`.
/// (The same relaxation is the [`super::lower_bound`]; see there why it is valid.)
///
/// Ties go to the lower job index (step 1) and the lower robot index (step 2). With no robots
/// nothing can be scheduled and the schedule is empty.
pub fn srpt_convert(jobs: &[Job], available_s: &[f64]) -> Schedule {
    if available_s.is_empty() {
        return Schedule::default();
    }
    let completion_s = fast_machine_srpt(jobs, available_s);
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by(|&a, &b| completion_s[a].total_cmp(&completion_s[b]).then(a.cmp(&b)));
    list_schedule(jobs, available_s, &order)
}

/// Completion time of each job (by index) under preemptive SRPT on one machine whose speed at
/// time t is the number of machines available by t. Infinite without machines.
pub(super) fn fast_machine_srpt(jobs: &[Job], available_s: &[f64]) -> Vec<f64> {
    let mut completion_s = vec![f64::INFINITY; jobs.len()];
    if available_s.is_empty() || jobs.is_empty() {
        return completion_s;
    }
    let mut avail = available_s.to_vec();
    avail.sort_by(f64::total_cmp);
    let mut remaining: Vec<f64> = jobs.iter().map(|j| j.processing_s.max(0.0)).collect();
    let mut open = jobs.len();
    let mut t = jobs
        .iter()
        .map(|j| j.release_s)
        .fold(f64::INFINITY, f64::min);
    while open > 0 {
        let speed = avail.partition_point(|&a| a <= t);
        let next_speed_change = avail.get(speed).copied().unwrap_or(f64::INFINITY);
        let mut next_release = f64::INFINITY;
        let mut running: Option<usize> = None;
        for (i, job) in jobs.iter().enumerate() {
            if completion_s[i].is_finite() {
                continue;
            }
            if job.release_s <= t {
                if running.is_none_or(|r| remaining[i] < remaining[r]) {
                    running = Some(i);
                }
            } else {
                next_release = next_release.min(job.release_s);
            }
        }
        let Some(i) = running else {
            t = next_release;
            continue;
        };
        if remaining[i] == 0.0 {
            completion_s[i] = t;
            open -= 1;
            continue;
        }
        if speed == 0 {
            t = next_speed_change;
            continue;
        }
        let finish = t + remaining[i] / speed as f64;
        let horizon = next_release.min(next_speed_change);
        if finish <= horizon {
            remaining[i] = 0.0;
            completion_s[i] = finish;
            open -= 1;
            t = finish;
        } else {
            remaining[i] -= (horizon - t) * speed as f64;
            t = horizon;
        }
    }
    completion_s
}
