//! The best possible: a lower bound on a day's execution time that keeps workers in their
//! teams and holds on mixed-fruit days (issue 28), and the allocation it points to.
//!
//! **Why a new bound.** A team's ept is Eq. 1 summed over its fields, Σ_f Y_f / S_f, with
//! S_f the team's summed speed at fruit f (§3.2, §4.1.1). For a team of one fruit that is
//! linear in who joins it; for a team of several it is not, and the two older bounds are loose
//! there: the paper's LP ([`super::lower_bound`]) lets each worker pick only their best fruits,
//! anywhere; the relaxation `optimise::relaxed` keeps workers in teams but replaces Eq. 1 by
//! Cauchy–Schwarz's (Σ_f √Y_f)² / Σ_f S_f, exact only when a team's speeds at its fruits are in
//! proportion to √Y_f. On the mixed day both lay 2.5–3.8 % under a plan that an exact
//! solver could not beat.
//!
//! **The bound.** Give every team t and fruit f it picks a weight λ_tf > 0. Any team whose ept
//! is at most T has Σ_f λ_tf S_tf ≥ (Σ_f √(λ_tf Y_tf))² / T: the least of the left side over
//! the speeds with Σ_f Y_f / S_f ≤ T is reached at S_f ∝ √(Y_f / λ_f) and is the right side.
//! Summed over the teams, the left side is Σ_w c_{w,t(w)}, each worker's value
//! c_wt = Σ_f λ_tf s_wf in their own team. So every plan with execution time T has
//!
//! T ≥ N / D,  N = Σ_t (Σ_f √(λ_tf Y_tf))²,  D = Σ_w max_t (c_wt + β_t − α u_wt) + α L − Σ_t β_t,
//!
//! for any β_t ≥ 0 and α ≥ 0, where u_wt is 1 when worker w has no data for one of team t's
//! fruits: the terms price the two rules `opt` keeps (§3.2.1.2). β prices "no team is empty"
//! (every worker adds β of their team to the left side, and each team has one at least; a plan
//! with an empty team that has fruit never finishes, so the rule costs no plan its bound). α
//! prices "at most L workers on fruits they have no data for" (L is RR3's count): with α > 0
//! the bound holds for the plans that keep that rule, with α = 0 for every allocation
//! ([`Relaxation::bound_for`] gives each plan the one that holds for it). The bound holds for
//! *every* choice of λ, β and α, so it never depends on how well they were chosen: choosing
//! them well only raises it. The best choice is the dual of the day's allocation with each
//! worker's time split freely between teams under the exact Eq. 1 (convex), which it equals;
//! with teams of 20 or more workers that relaxation lies within a fraction of a per cent of
//! the best plan (RESULTS.md). With some workers placed, the same N over D with their values
//! in their teams in place of their best bounds every allocation that keeps them there: the
//! node bound of `opt`'s branch and bound ([`Dual`]).
//!
//! **Choosing λ, β and α.** The ascent maximises log N − log D with D's max smoothed (a
//! log-sum-exp at a temperature lowered step by step towards the exact max), by multiplicative
//! steps that move each λ_tf towards where its share of N equals its share of D (the
//! optimality condition), β_t up while its team holds less than one worker and α up while the
//! split plan has more than L workers new to their fruits, with a step that grows while it
//! helps and halves when it does not. Every iterate's exact N / D is a valid bound; the best
//! is kept. Workers with the same speeds at the day's fruits and the same rules (the model
//! gives each worker their level's centre, so there are few distinct speed vectors) are one
//! group, weighted by its size. Deterministic: no random choice, a fixed number of steps for
//! the day's size.
//!
//! **The allocation it points to** ([`Day::pointed`]) is `opt`'s first start: at the best
//! weights a worker in an optimal split plan is only in the teams they value most, so teams
//! that draft their most devoted workers, the slowest team first, follow it. On the bench day
//! it starts 3 % above the bound where RR3 starts 16 % above.

use std::collections::BTreeMap;

use super::roster::Roster;
use super::{PlanError, SpeedModel, TeamWork};

/// The ascent's work, in group × term products (each step costs one pass over them): 300
/// steps on the 600-worker, 20-team bench day (about 13 ms, BENCHMARKS.md), more on smaller
/// days, between [`FEWEST_STEPS`] and [`MOST_STEPS`].
const WORK: usize = 4_000_000;
/// The fewest steps of the ascent.
const FEWEST_STEPS: usize = 300;
/// The most steps of the ascent: on small days it settles within them.
const MOST_STEPS: usize = 3_000;
/// The first smoothing temperature, as a fraction of a worker's mean value.
const FIRST_TEMPERATURE: f64 = 0.05;
/// The last, the same way.
const LAST_TEMPERATURE: f64 = 1e-5;
/// The largest multiplicative step (in log λ) a weight takes at once.
const MOST_STEP: f64 = 1.0;
/// The first step.
const FIRST_STEP: f64 = 0.5;

/// One term of Eq. 1: a team's yield of one fruit.
#[derive(Clone, Copy, Debug)]
struct Term {
    team: usize,
    fruit: usize,
    yield_g: f64,
}

/// Workers with the same speeds at the day's fruits.
#[derive(Clone, Debug)]
struct Group {
    speeds: [f64; 4],
    /// Per team of the day, whether these workers have no data for one of its fruits (only
    /// when the relaxation has a limit).
    unskilled: Vec<bool>,
    /// Whether the roster has teams with nothing to pick, and if so whether these workers
    /// are new to the fruits of every one of them: such a team is a place of value 0 (−α).
    idle: Option<bool>,
    count: f64,
    /// Its workers' roster indices, in id order.
    workers: Vec<usize>,
}

/// What makes workers one group: their speeds' bits, their [`Group::unskilled`] and
/// [`Group::idle`].
type GroupKey = ([u64; 4], Vec<bool>, Option<bool>);

/// The day, as the bound sees it.
struct Day {
    /// Per team with fruit to pick, its terms' indices in `terms`.
    teams: Vec<Vec<usize>>,
    /// Per team of `teams`, its index in the roster.
    roster_team: Vec<usize>,
    terms: Vec<Term>,
    groups: Vec<Group>,
    /// `speeds[g * terms + i]`: group g's speed at term i's fruit.
    speeds: Vec<f64>,
    workers: f64,
    /// The most workers on teams whose fruits they have no data for.
    limit: Option<f64>,
}

/// One evaluation of N and D at (λ, β) and temperature `temperature`.
struct Evaluation {
    n: f64,
    /// D with the max smoothed.
    d_smooth: f64,
    /// D exactly.
    d_exact: f64,
    /// Per term, the smoothed assignment's summed speed at its fruit.
    speed: Vec<f64>,
    /// Per team, the smoothed assignment's workers.
    staffed: Vec<f64>,
    /// The smoothed assignment's workers on teams whose fruits they have no data for.
    unskilled: f64,
}

impl Evaluation {
    fn objective(&self) -> f64 {
        self.n.ln() - self.d_smooth.ln()
    }

    /// The bound this evaluation proves, in seconds (none when D is not positive).
    fn bound_s(&self) -> Option<f64> {
        (self.d_exact > 0.0 && self.n.is_finite()).then(|| self.n / self.d_exact)
    }
}

/// The best possible execution time's lower bound of a day ([`bound_s`]), for a measurement
/// outside a plan (the benchmarks); every plan carries it as [`super::Metrics::bound_s`].
pub fn best_possible_s<M: SpeedModel + ?Sized>(
    teams: &[TeamWork],
    workers: &[String],
    model: &M,
) -> Result<f64, PlanError> {
    let roster = Roster::new(teams, workers.iter().map(String::as_str), model)?;
    Ok(bound_s(&roster))
}

/// The bound on the day's execution time, in seconds: no allocation of the roster's workers
/// in which no team with fruit is empty finishes sooner. Zero when there is nothing to pick;
/// infinite when some fruit with yield has no worker with a speed at it.
pub(super) fn bound_s(roster: &Roster) -> f64 {
    relax(roster, None).bound_s
}

/// The day relaxed: the bound, and an allocation read from it.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Relaxation {
    /// The bound, in seconds, on every allocation that keeps the rules it was relaxed with
    /// (no team with fruit empty; at most the limit of workers on teams whose fruits they
    /// have no data for, when given).
    pub bound_s: f64,
    /// That limit.
    pub limit: Option<usize>,
    /// Each worker's team in the allocation the bound's weights point to ([`Day::pointed`]);
    /// `None` when there is nothing to pick.
    pub team_of: Option<Vec<usize>>,
    /// The bound's weights and prices, for bounds on part of an allocation.
    pub dual: Option<Dual>,
}

/// The bound's N, and each worker's value c_wt + β_t − α·u_wt in each roster team at its
/// weights and prices.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Dual {
    pub n: f64,
    /// α L − Σ_t β_t, which D adds to the workers' values.
    pub constant: f64,
    /// α: the price of a worker on a team whose fruits they have no data for.
    pub alpha: f64,
    /// `values[worker][team]`.
    pub values: Vec<Vec<f64>>,
    /// Per roster team, λ per fruit (0 where it has none to pick).
    pub weights: Vec<[f64; 4]>,
    /// Per roster team, β (0 for a team with nothing to pick).
    pub beta: Vec<f64>,
    /// The relaxed day's workers, by id.
    pub workers: Vec<String>,
}

impl Dual {
    /// N / D for a D (the workers' values plus [`Dual::constant`]): with some workers'
    /// values in the teams they were placed in and the others' best, a bound on every
    /// allocation that keeps them there and keeps the rules.
    pub fn bound_s(&self, d: f64) -> f64 {
        if d > 0.0 { self.n / d } else { f64::INFINITY }
    }

    /// The worker's best value: their part of D when free.
    pub fn best(&self, worker: usize) -> f64 {
        self.values[worker]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Each worker's values as fractions of their best: how much they belong in each team.
    pub fn shares(&self) -> Vec<Vec<f64>> {
        self.values
            .iter()
            .enumerate()
            .map(|(w, row)| {
                let most = self.best(w);
                row.iter()
                    .map(|&v| if most > 0.0 { v / most } else { 0.0 })
                    .collect()
            })
            .collect()
    }
}

impl Relaxation {
    /// No relaxation: a bound of zero and no start.
    pub fn none() -> Relaxation {
        Relaxation {
            bound_s: 0.0,
            limit: None,
            team_of: None,
            dual: None,
        }
    }

    /// The bound on `members`, an allocation of `roster`'s workers to the same teams (the
    /// relaxed day's, or another list of workers: the farm's own teams): the weights' N / D
    /// over those workers. With the limit's price when the allocation keeps the limit
    /// ([`Relaxation::bound_s`] itself for the relaxed workers), else without it, a bound on
    /// every allocation.
    pub fn bound_for(&self, roster: &Roster, members: &[Vec<usize>]) -> f64 {
        let Some(dual) = &self.dual else {
            return self.bound_s;
        };
        let count: usize = members
            .iter()
            .enumerate()
            .map(|(t, m)| m.iter().filter(|&&w| !roster.skilled(w, t)).count())
            .sum();
        let keeps = self.limit.is_none_or(|limit| count <= limit);
        if keeps && roster.workers.iter().eq(dual.workers.iter()) {
            return self.bound_s;
        }
        let alpha = if keeps { dual.alpha } else { 0.0 };
        let d: f64 = (0..roster.workers.len())
            .map(|w| {
                (0..roster.teams.len())
                    .map(|t| {
                        let picked: f64 = dual.weights[t]
                            .iter()
                            .zip(roster.speeds(w))
                            .map(|(l, s)| l * s)
                            .sum();
                        let new = self.limit.is_some() && !roster.skilled(w, t);
                        picked + dual.beta[t] - if new { alpha } else { 0.0 }
                    })
                    .fold(f64::NEG_INFINITY, f64::max)
            })
            .sum::<f64>()
            + alpha * self.limit.unwrap_or(0) as f64
            - dual.beta.iter().sum::<f64>();
        dual.bound_s(d)
    }
}

/// Relaxes the day ([`Relaxation`]), with at most `limit` workers on teams whose fruits they
/// have no data for when given.
pub(super) fn relax(roster: &Roster, limit: Option<usize>) -> Relaxation {
    let nothing = |bound_s| Relaxation {
        bound_s,
        limit,
        ..Relaxation::none()
    };
    let Some(day) = Day::new(roster, limit) else {
        return nothing(0.0);
    };
    for term in &day.terms {
        if day.groups.iter().all(|g| g.speeds[term.fruit] <= 0.0) {
            return nothing(f64::INFINITY);
        }
    }
    let ascent = day.ascend();
    let dual = day.dual(&ascent, roster);
    Relaxation {
        bound_s: ascent.bound_s,
        limit,
        team_of: Some(Day::pointed(&dual, roster)),
        dual: Some(dual),
    }
}

impl Day {
    fn new(roster: &Roster, limit: Option<usize>) -> Option<Day> {
        let mut teams = Vec::new();
        let mut terms = Vec::new();
        let mut roster_team = Vec::new();
        for team in 0..roster.teams.len() {
            let own: Vec<usize> = roster
                .team_fruits(team)
                .iter()
                .filter(|&&f| roster.yield_g(team, f) > 0.0)
                .map(|&f| {
                    terms.push(Term {
                        team: teams.len(),
                        fruit: f.index(),
                        yield_g: roster.yield_g(team, f),
                    });
                    terms.len() - 1
                })
                .collect();
            if !own.is_empty() {
                teams.push(own);
                roster_team.push(team);
            }
        }
        if terms.is_empty() {
            return None;
        }
        let mut day_fruit = [false; 4];
        for term in &terms {
            day_fruit[term.fruit] = true;
        }
        let mut groups: BTreeMap<GroupKey, Group> = BTreeMap::new();
        for worker in 0..roster.workers.len() {
            let mut speeds = *roster.speeds(worker);
            for (speed, &used) in speeds.iter_mut().zip(&day_fruit) {
                if !used {
                    *speed = 0.0;
                }
            }
            let unskilled: Vec<bool> = roster_team
                .iter()
                .map(|&t| limit.is_some() && !roster.skilled(worker, t))
                .collect();
            let idle = (roster.teams.len() > roster_team.len()).then(|| {
                (0..roster.teams.len())
                    .filter(|t| !roster_team.contains(t))
                    .all(|t| limit.is_some() && !roster.skilled(worker, t))
            });
            let group = groups
                .entry((speeds.map(f64::to_bits), unskilled.clone(), idle))
                .or_insert(Group {
                    speeds,
                    unskilled,
                    idle,
                    count: 0.0,
                    workers: Vec::new(),
                });
            group.count += 1.0;
            group.workers.push(worker);
        }
        let groups: Vec<Group> = groups.into_values().collect();
        let speeds = groups
            .iter()
            .flat_map(|g| terms.iter().map(|t| g.speeds[t.fruit]))
            .collect();
        Some(Day {
            teams,
            roster_team,
            terms,
            groups,
            speeds,
            workers: roster.workers.len() as f64,
            limit: limit.map(|l| l as f64),
        })
    }

    /// The best bound the ascent finds, with its weights and prices.
    fn ascend(&self) -> Ascent {
        // The start: each team's weights 1 / (Σ_f √Y_f)², Cauchy–Schwarz's prices, at which
        // the bound is at least the relaxation `optimise::relaxed` solves with them fixed.
        let mut log_weight: Vec<f64> = self
            .terms
            .iter()
            .map(|term| {
                let roots: f64 = self.teams[term.team]
                    .iter()
                    .map(|&i| self.terms[i].yield_g.sqrt())
                    .sum();
                -2.0 * roots.ln()
            })
            .collect();
        // β per team, then α.
        let mut price = vec![0.0; self.teams.len() + 1];
        let first = self.evaluate(&log_weight, &price, 0.0);
        let scale = first.d_exact / self.workers.max(1.0);
        let mut best = Ascent {
            bound_s: first.bound_s().unwrap_or(0.0),
            log_weight: log_weight.clone(),
            price: price.clone(),
        };
        let mut temperature = FIRST_TEMPERATURE * scale;
        let steps =
            (WORK / (self.groups.len() * self.terms.len()).max(1)).clamp(FEWEST_STEPS, MOST_STEPS);
        let cooling = (LAST_TEMPERATURE / FIRST_TEMPERATURE).powf(1.0 / steps as f64);
        let mut step = FIRST_STEP;
        let mut here = self.evaluate(&log_weight, &price, temperature);
        for _ in 0..steps {
            if here.d_smooth <= 0.0 {
                break;
            }
            let (next_weight, next_price) = self.stepped(&here, &log_weight, &price, step, scale);
            let there = self.evaluate(&next_weight, &next_price, temperature);
            if let Some(bound) = there.bound_s().filter(|&b| b > best.bound_s) {
                best = Ascent {
                    bound_s: bound,
                    log_weight: next_weight.clone(),
                    price: next_price.clone(),
                };
            }
            // The next step compares with this one at a temperature a little higher, which
            // favours the step slightly; evaluating both at one temperature costs twice.
            temperature *= cooling;
            if there.objective() >= here.objective() {
                log_weight = next_weight;
                price = next_price;
                here = there;
                step = (step * 1.25).min(MOST_STEP);
            } else {
                step *= 0.5;
            }
        }
        best
    }

    /// The dual of `ascent`'s weights and prices for every worker of the roster.
    fn dual(&self, ascent: &Ascent, roster: &Roster) -> Dual {
        let weight: Vec<f64> = ascent.log_weight.iter().map(|w| w.exp()).collect();
        let (teams, workers) = (roster.teams.len(), roster.workers.len());
        let mut values = vec![vec![0.0; teams]; workers];
        let (beta, alpha) = ascent.price.split_at(self.teams.len());
        let alpha = alpha[0];
        let mut day_team = vec![None; teams];
        for (t, &team) in self.roster_team.iter().enumerate() {
            day_team[team] = Some(t);
        }
        for group in &self.groups {
            let mut day_row: Vec<f64> = beta
                .iter()
                .zip(&group.unskilled)
                .map(|(&price, &u)| price - if u { alpha } else { 0.0 })
                .collect();
            for (i, term) in self.terms.iter().enumerate() {
                day_row[term.team] += weight[i] * group.speeds[term.fruit];
            }
            for &w in &group.workers {
                // A team with nothing to pick: value 0, less α for a worker new to its fruits.
                values[w] = day_team
                    .iter()
                    .enumerate()
                    .map(|(team, t)| match t {
                        Some(t) => day_row[*t],
                        None if self.limit.is_some() && !roster.skilled(w, team) => -alpha,
                        None => 0.0,
                    })
                    .collect();
            }
        }
        let mut weights = vec![[0.0; 4]; teams];
        for (i, term) in self.terms.iter().enumerate() {
            weights[self.roster_team[term.team]][term.fruit] = weight[i];
        }
        let mut team_beta = vec![0.0; teams];
        for (t, &b) in beta.iter().enumerate() {
            team_beta[self.roster_team[t]] = b;
        }
        Dual {
            n: self.n(&weight),
            constant: alpha * self.limit.unwrap_or(0.0) - beta.iter().sum::<f64>(),
            alpha,
            values,
            weights,
            beta: team_beta,
            workers: roster.workers.iter().map(|w| (*w).to_owned()).collect(),
        }
    }

    /// The allocation the `dual` points to: a draft in which the team with the longest ept
    /// so far (an empty one first) takes, of the workers left, the one who values it most as
    /// a fraction of their best team (then the one of most value there, then the lower
    /// index). At the bound's weights a worker in an optimal split plan is only in the teams
    /// they value most, so a team picking its most devoted workers follows it.
    fn pointed(dual: &Dual, roster: &Roster) -> Vec<usize> {
        let (teams, workers) = (roster.teams.len(), roster.workers.len());
        let shares = dual.shares();
        let value = &dual.values;
        let staffed: Vec<usize> = (0..teams)
            .filter(|&t| {
                roster
                    .team_fruits(t)
                    .iter()
                    .any(|&f| roster.yield_g(t, f) > 0.0)
            })
            .collect();
        let mut members: Vec<Vec<usize>> = vec![Vec::new(); teams];
        let mut epts = vec![f64::INFINITY; teams];
        let mut left: Vec<usize> = (0..workers).collect();
        let mut team_of = vec![0; workers];
        while !left.is_empty() {
            let team = staffed
                .iter()
                .copied()
                .fold(None, |best: Option<usize>, t| match best {
                    Some(b) if epts[b] >= epts[t] => Some(b),
                    _ => Some(t),
                })
                .unwrap_or(0);
            let (at, worker) = left
                .iter()
                .copied()
                .enumerate()
                .max_by(|&(_, a), &(_, b)| {
                    shares[a][team]
                        .total_cmp(&shares[b][team])
                        .then(value[a][team].total_cmp(&value[b][team]))
                        .then(b.cmp(&a))
                })
                .expect("a worker left");
            left.swap_remove(at);
            members[team].push(worker);
            team_of[worker] = team;
            epts[team] = roster.ept_s(team, &roster.speed_sums(&members[team]));
        }
        team_of
    }

    /// The weights and prices one step from (`log_weight`, `price`) evaluated in `here`: each
    /// weight moves by `step` times the logarithm of its share of N over its share of D
    /// (equal where the weights are best), each price up where its team has less than one
    /// worker and down where it has more.
    fn stepped(
        &self,
        here: &Evaluation,
        log_weight: &[f64],
        price: &[f64],
        step: f64,
        scale: f64,
    ) -> (Vec<f64>, Vec<f64>) {
        let weight: Vec<f64> = log_weight.iter().map(|w| w.exp()).collect();
        let roots = self.roots(&weight);
        let mut weights: Vec<f64> = self
            .terms
            .iter()
            .enumerate()
            .map(|(i, term)| {
                let share_n = roots[term.team] * (weight[i] * term.yield_g).sqrt() / here.n;
                let share_d = weight[i] * here.speed[i] / here.d_smooth;
                let change = if share_d > 0.0 {
                    (share_n / share_d).ln()
                } else {
                    MOST_STEP
                };
                log_weight[i] + step * change.clamp(-MOST_STEP, MOST_STEP)
            })
            .collect();
        // λ and β together are scale-free: keep the weights' mean logarithm where it was.
        let shift =
            (log_weight.iter().sum::<f64>() - weights.iter().sum::<f64>()) / weights.len() as f64;
        for w in &mut weights {
            *w += shift;
        }
        let mut prices: Vec<f64> = price
            .iter()
            .zip(&here.staffed)
            .map(|(&p, &staffed)| (p * shift.exp() + step * scale * (1.0 - staffed)).max(0.0))
            .collect();
        // α up while the split plan has more workers new to their team's fruits than the
        // limit, down while fewer.
        let alpha = price[self.teams.len()] * shift.exp();
        prices.push(match self.limit {
            Some(limit) => {
                (alpha + step * scale * (here.unskilled - limit) / (1.0 + limit)).max(0.0)
            }
            None => 0.0,
        });
        (weights, prices)
    }

    /// Per team, Σ_f √(λ_tf Y_tf): N's term is its square.
    fn roots(&self, weight: &[f64]) -> Vec<f64> {
        self.teams
            .iter()
            .map(|own| {
                own.iter()
                    .map(|&i| (weight[i] * self.terms[i].yield_g).sqrt())
                    .sum()
            })
            .collect()
    }

    /// N = Σ_t (Σ_f √(λ_tf Y_tf))².
    fn n(&self, weight: &[f64]) -> f64 {
        self.roots(weight).iter().map(|r| r * r).sum()
    }

    fn evaluate(&self, log_weight: &[f64], price: &[f64], temperature: f64) -> Evaluation {
        let weight: Vec<f64> = log_weight.iter().map(|w| w.exp()).collect();
        let n = self.n(&weight);
        let terms = self.terms.len();
        let mut speed = vec![0.0; terms];
        let mut staffed = vec![0.0; self.teams.len()];
        let mut values = vec![0.0; self.teams.len()];
        let mut d_smooth = 0.0;
        let mut d_exact = 0.0;
        let mut unskilled = 0.0;
        let (beta, alpha) = price.split_at(self.teams.len());
        let alpha = alpha[0];
        for (group, speeds) in self.groups.iter().zip(self.speeds.chunks_exact(terms)) {
            values.copy_from_slice(beta);
            for (v, &u) in values.iter_mut().zip(&group.unskilled) {
                if u {
                    *v -= alpha;
                }
            }
            for ((term, w), s) in self.terms.iter().zip(&weight).zip(speeds) {
                values[term.team] += w * s;
            }
            let idle = group.idle.map(|u| if u { -alpha } else { 0.0 });
            let most = values
                .iter()
                .copied()
                .chain(idle)
                .fold(f64::NEG_INFINITY, f64::max);
            d_exact += group.count * most;
            if temperature > 0.0 {
                // Teams this far under the best weigh less than e^-40 of it: left out.
                let weigh = |v: f64| {
                    let x = (v - most) / temperature;
                    if x > -40.0 { x.exp() } else { 0.0 }
                };
                let mut total = 0.0;
                for v in &mut values {
                    *v = weigh(*v);
                    total += *v;
                }
                let idle = idle.map_or(0.0, weigh);
                total += idle;
                if group.idle == Some(true) {
                    unskilled += group.count * idle / total;
                }
                d_smooth += group.count * (most + temperature * total.ln());
                for (t, &v) in values.iter().enumerate() {
                    staffed[t] += group.count * v / total;
                    if group.unskilled[t] {
                        unskilled += group.count * v / total;
                    }
                }
                for ((term, sum), s) in self.terms.iter().zip(&mut speed).zip(speeds) {
                    let v = values[term.team];
                    if v > 0.0 {
                        *sum += group.count * v / total * s;
                    }
                }
            }
        }
        let constant = alpha * self.limit.unwrap_or(0.0) - beta.iter().sum::<f64>();
        Evaluation {
            n,
            d_smooth: d_smooth + constant,
            d_exact: d_exact + constant,
            speed,
            staffed,
            unskilled,
        }
    }
}

/// The best bound the ascent found, and its weights and prices.
struct Ascent {
    bound_s: f64,
    log_weight: Vec<f64>,
    price: Vec<f64>,
}

#[cfg(test)]
mod tests;
