//! The day's allocation relaxed — workers split freely between teams — as a linear programme:
//! its rounded optimum is a second starting plan for the search, and its value a lower bound
//! on the execution time that, unlike the paper's ([`super::super::lower_bound`]), keeps
//! workers in teams.
//!
//! RR3's teams are a good start near which the moves and swaps of the search find a local
//! optimum; but the best plans can need many workers in other teams at once (a chain through
//! the fruits' pools that no single change lowers), which the descent does not reach. The
//! relaxation sees the whole day. With x_wt the share of worker w's time in team t:
//!
//! maximise z (= 1 / T) subject to Σ_t x_wt = 1 for every worker, x ≥ 0, and for every team
//! Σ_w x_wt · c_wt ≥ K_t · z, where c_wt is the sum of w's speeds at the team's fruits and
//! K_t = (Σ_f √Y_tf)² over its fruits' yields. This is Eq. 1 relaxed: by Cauchy–Schwarz,
//! (Σ_f √Y_f)² ≤ (Σ_f Y_f / S_f) · (Σ_f S_f), so a team whose ept (Σ_f Y_f / S_f) is at most T
//! has summed speeds Σ_f S_f ≥ K / T; for a team of one fruit the two are the same. Every plan
//! with execution time T is therefore a solution with z = 1 / T, and 1 / z* is a lower bound.
//!
//! For the search's start two of its rules are added: at most `unskilled_limit` workers'
//! worth of time in teams whose fruits they have no data for, and at least one worker's worth
//! in every team. A basic optimal solution has at most as many fractional workers as there
//! are constraints beyond the workers' own (2 · teams + 1), so rounding each worker to their
//! largest share moves few of them from the relaxed optimum; a short repair then keeps the
//! rules ([`rounded`]). Units inside the programme are kilograms, hours and kg/h, to keep its
//! coefficients near 1.

use good_lp::{
    Expression, ProblemVariables, Solution, SolverModel, Variable, constraint, microlp, variable,
};

use super::super::roster::Roster;

/// Days with more worker × team pairs than this are not relaxed for the search: the solver's
/// time grows faster than the search's budget (tens of milliseconds at 140 workers in 8
/// teams, 0.7–1.1 s at 600 in 20; release build, BENCHMARKS.md).
pub(super) const MOST_PAIRS: usize = 4_000;

/// Each worker's team in the rounded relaxation, or `None` when the day is too large, the
/// programme fails, or the rounded plan breaks a rule (an empty team, too many workers new to
/// their team's fruits) — then the search starts from RR3 alone.
pub(super) fn relaxed_start(roster: &Roster, unskilled_limit: usize) -> Option<Vec<usize>> {
    let (workers, teams) = (roster.workers.len(), roster.teams.len());
    if workers < teams || workers * teams > MOST_PAIRS {
        return None;
    }
    let (_, shares) = solve(roster, Some(unskilled_limit))?;
    rounded(roster, &shares, unskilled_limit)
}

/// The relaxation's lower bound on the execution time in seconds, for any plan (`None`) or for
/// the plans of at most `unskilled_limit` workers new to their team's fruits and no empty team
/// (`opt`'s). `None` if the programme fails (no worker, or no plan under the rules).
pub(super) fn relaxed_bound_s(roster: &Roster, unskilled_limit: Option<usize>) -> Option<f64> {
    let (pace, _) = solve(roster, unskilled_limit)?;
    Some(if pace > 0.0 {
        3_600.0 / pace
    } else {
        f64::INFINITY
    })
}

/// The programme's optimal z (per hour) and each worker's shares per team; with
/// `unskilled_limit`, the search's two rules are constraints too.
fn solve(roster: &Roster, unskilled_limit: Option<usize>) -> Option<(f64, Vec<Vec<f64>>)> {
    let (workers, teams) = (roster.workers.len(), roster.teams.len());
    if workers == 0 {
        return None;
    }
    // K_t in kg, and c_wt in kg/h.
    let need_kg: Vec<f64> = (0..teams)
        .map(|t| {
            let roots: f64 = roster
                .team_fruits(t)
                .iter()
                .map(|&f| (roster.yield_g(t, f) / 1_000.0).sqrt())
                .sum();
            roots * roots
        })
        .collect();
    let rate = |w: usize, t: usize| -> f64 {
        roster
            .team_fruits(t)
            .iter()
            .map(|&f| roster.speed(w, f) * 3.6)
            .sum()
    };

    let mut variables = ProblemVariables::new();
    let pace = variables.add(variable().min(0.0));
    let share: Vec<Vec<Variable>> = (0..workers)
        .map(|_| {
            (0..teams)
                .map(|_| variables.add(variable().min(0.0)))
                .collect()
        })
        .collect();
    let mut problem = variables.maximise(pace).using(microlp);
    for shares in &share {
        let time: Expression = shares.iter().copied().sum();
        problem.add_constraint(constraint!(time == 1.0));
    }
    let mut unskilled = Expression::from(0.0);
    for (t, &kg) in need_kg.iter().enumerate() {
        let picked: Expression = (0..workers).map(|w| rate(w, t) * share[w][t]).sum();
        problem.add_constraint(constraint!(picked - kg * pace >= 0.0));
        if unskilled_limit.is_some() {
            let staffed: Expression = (0..workers).map(|w| share[w][t]).sum();
            problem.add_constraint(constraint!(staffed >= 1.0));
            for (w, shares) in share.iter().enumerate() {
                if !roster.skilled(w, t) {
                    unskilled += shares[t];
                }
            }
        }
    }
    if let Some(limit) = unskilled_limit {
        problem.add_constraint(constraint!(unskilled <= limit as f64));
    }
    let solution = problem.solve().ok()?;
    let shares = share
        .iter()
        .map(|row| row.iter().map(|&x| solution.value(x)).collect())
        .collect();
    Some((solution.value(pace), shares))
}

/// Each worker in the team of their largest share (ties to the lower team), then repaired:
/// workers new to their team's fruits beyond the limit go, the one with the least share
/// first, to the team they know where their share is largest, and an empty team takes the
/// worker with the largest share in it from a team of more than one. `None` if a rule is
/// still broken.
fn rounded(roster: &Roster, shares: &[Vec<f64>], unskilled_limit: usize) -> Option<Vec<usize>> {
    let team_of: Vec<usize> = shares
        .iter()
        .map(|row| largest(row, &|_| true).unwrap_or(0))
        .collect();
    repaired(roster, team_of, shares, unskilled_limit)
}

/// The team of `row`'s largest share among the `allowed` ones (ties to the lower team).
fn largest(row: &[f64], allowed: &dyn Fn(usize) -> bool) -> Option<usize> {
    (0..row.len())
        .filter(|&t| allowed(t))
        .fold(None, |best: Option<usize>, t| match best {
            Some(b) if row[b] + 1e-9 >= row[t] => Some(b),
            _ => Some(t),
        })
}

/// `team_of` with the rules kept, moving workers by their `shares` as [`rounded`] does;
/// `None` if a rule is still broken.
pub(super) fn repaired(
    roster: &Roster,
    mut team_of: Vec<usize>,
    shares: &[Vec<f64>],
    unskilled_limit: usize,
) -> Option<Vec<usize>> {
    let teams = roster.teams.len();
    let new_to_fruit = |team_of: &[usize]| {
        (0..team_of.len())
            .filter(|&w| !roster.skilled(w, team_of[w]))
            .count()
    };

    let mut over: Vec<usize> = (0..team_of.len())
        .filter(|&w| !roster.skilled(w, team_of[w]))
        .collect();
    over.sort_by(|&a, &b| shares[a][team_of[a]].total_cmp(&shares[b][team_of[b]]));
    let mut excess = over.len().saturating_sub(unskilled_limit);
    for w in over {
        if excess == 0 {
            break;
        }
        if let Some(t) = largest(&shares[w], &|t| roster.skilled(w, t)) {
            team_of[w] = t;
            excess -= 1;
        }
    }

    let mut sizes = vec![0usize; teams];
    for &t in &team_of {
        sizes[t] += 1;
    }
    for empty in 0..teams {
        if sizes[empty] > 0 {
            continue;
        }
        let unskilled = new_to_fruit(&team_of);
        let mover = (0..team_of.len())
            .filter(|&w| sizes[team_of[w]] > 1)
            .filter(|&w| {
                roster.skilled(w, empty)
                    || !roster.skilled(w, team_of[w])
                    || unskilled < unskilled_limit
            })
            .fold(None, |best: Option<usize>, w| match best {
                Some(b) if shares[b][empty] + 1e-9 >= shares[w][empty] => Some(b),
                _ => Some(w),
            })?;
        sizes[team_of[mover]] -= 1;
        team_of[mover] = empty;
        sizes[empty] += 1;
    }
    (new_to_fruit(&team_of) <= unskilled_limit).then_some(team_of)
}
