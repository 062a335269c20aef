//! A day's teams and workers as indices, with the model's numbers looked up once.

use std::collections::BTreeSet;

use importers::Fruit;

use super::{PlanError, SpeedModel, TeamWork};

/// Per-fruit values of one team or worker, indexed by [`Fruit::index`].
pub(super) type PerFruit<T> = [T; 4];

/// The day's teams and workers; workers are indexed in id order, so a lower index is the
/// tie-break everywhere ("ties broken by worker id").
pub(super) struct Roster<'a> {
    pub teams: &'a [TeamWork],
    pub workers: Vec<&'a str>,
    /// The distinct fruits of the day, in [`Fruit::ALL`] order.
    pub fruits: Vec<Fruit>,
    team_fruits: Vec<Vec<Fruit>>,
    team_yield_g: Vec<PerFruit<f64>>,
    speed: Vec<PerFruit<f64>>,
    level: Vec<PerFruit<i8>>,
    picked: Vec<PerFruit<bool>>,
    skilled: Vec<PerFruit<bool>>,
}

impl<'a> Roster<'a> {
    /// Indexes the day; refuses empty or duplicated teams, shared fields and duplicated workers.
    pub fn new<M: SpeedModel + ?Sized>(
        teams: &'a [TeamWork],
        workers: impl IntoIterator<Item = &'a str>,
        model: &M,
    ) -> Result<Self, PlanError> {
        if teams.is_empty() {
            return Err(PlanError::NoTeams);
        }
        let mut leaders = BTreeSet::new();
        let mut fields = BTreeSet::new();
        for team in teams {
            if team.fields.is_empty() {
                return Err(PlanError::TeamWithoutFields(team.team_leader.clone()));
            }
            if !leaders.insert(team.team_leader.as_str()) {
                return Err(PlanError::DuplicateTeam(team.team_leader.clone()));
            }
            for field in &team.fields {
                if !fields.insert(field.field_id.as_str()) {
                    return Err(PlanError::SharedField(field.field_id.clone()));
                }
            }
        }
        let mut ids: Vec<&str> = workers.into_iter().collect();
        ids.sort_unstable();
        if let Some(pair) = ids.windows(2).find(|pair| pair[0] == pair[1]) {
            return Err(PlanError::DuplicateWorker(pair[0].to_owned()));
        }
        let team_fruits: Vec<Vec<Fruit>> = teams
            .iter()
            .map(|team| {
                let set: BTreeSet<Fruit> = team.fields.iter().map(|f| f.fruit).collect();
                set.into_iter().collect()
            })
            .collect();
        let team_yield_g = teams
            .iter()
            .map(|team| {
                let mut yields = [0.0; 4];
                for field in &team.fields {
                    yields[field.fruit.index()] += field.estimated_yield_g as f64;
                }
                yields
            })
            .collect();
        let fruits: BTreeSet<Fruit> = team_fruits.iter().flatten().copied().collect();
        Ok(Roster {
            teams,
            fruits: fruits.into_iter().collect(),
            team_fruits,
            team_yield_g,
            speed: ids
                .iter()
                .map(|w| Fruit::ALL.map(|fruit| sane_speed(model.speed_g_per_s(w, fruit))))
                .collect(),
            level: ids
                .iter()
                .map(|w| Fruit::ALL.map(|fruit| model.level(w, fruit)))
                .collect(),
            picked: ids
                .iter()
                .map(|w| Fruit::ALL.map(|fruit| model.picked_before(w, fruit)))
                .collect(),
            skilled: ids
                .iter()
                .map(|w| Fruit::ALL.map(|fruit| model.skilled(w, fruit)))
                .collect(),
            workers: ids,
        })
    }

    /// The index of a worker id, if present.
    pub fn worker_index(&self, worker_id: &str) -> Option<usize> {
        self.workers.binary_search(&worker_id).ok()
    }

    /// The fruits a team picks, in [`Fruit::ALL`] order.
    pub fn team_fruits(&self, team: usize) -> &[Fruit] {
        &self.team_fruits[team]
    }

    /// The worker's speed at a fruit in g/s.
    pub fn speed(&self, worker: usize, fruit: Fruit) -> f64 {
        self.speed[worker][fruit.index()]
    }

    /// The worker's speeds at every fruit, indexed by [`Fruit::index`], in g/s.
    pub fn speeds(&self, worker: usize) -> &PerFruit<f64> {
        &self.speed[worker]
    }

    /// The worker's speed at a team's work: the mean over the team's fruits (§3.2.2.2 and
    /// §3.2.2.3 compare one speed per worker and team; for the usual single-fruit team it is
    /// simply the speed at that fruit).
    pub fn team_speed(&self, worker: usize, team: usize) -> f64 {
        let fruits = self.team_fruits(team);
        fruits.iter().map(|&f| self.speed(worker, f)).sum::<f64>() / fruits.len() as f64
    }

    /// The worker's level at a team's work: the lowest over the team's fruits, so a worker
    /// unknown at any fruit the team picks counts as unskilled there (§4.2).
    pub fn team_level(&self, worker: usize, team: usize) -> i8 {
        self.team_fruits(team)
            .iter()
            .map(|f| self.level[worker][f.index()])
            .min()
            .unwrap_or(crate::workforce::UNKNOWN_LEVEL)
    }

    /// Whether the worker has a known speed at every fruit the team picks (§3.2.1.2).
    pub fn skilled(&self, worker: usize, team: usize) -> bool {
        self.team_fruits(team)
            .iter()
            .all(|f| self.skilled[worker][f.index()])
    }

    /// Whether the worker has picked every fruit the team picks (§4.3).
    pub fn picked(&self, worker: usize, team: usize) -> bool {
        self.team_fruits(team)
            .iter()
            .all(|f| self.picked[worker][f.index()])
    }

    /// The worker's mean speed over the day's fruits, which orders workers for round robin.
    pub fn mean_day_speed(&self, worker: usize) -> f64 {
        self.fruits
            .iter()
            .map(|&f| self.speed(worker, f))
            .sum::<f64>()
            / self.fruits.len() as f64
    }

    /// The team's estimated yield of a fruit, in grams.
    pub fn yield_g(&self, team: usize, fruit: Fruit) -> f64 {
        self.team_yield_g[team][fruit.index()]
    }

    /// The summed speeds of `members` per fruit.
    pub fn speed_sums(&self, members: &[usize]) -> PerFruit<f64> {
        let mut sums = [0.0; 4];
        for &worker in members {
            for (sum, speed) in sums.iter_mut().zip(self.speed[worker]) {
                *sum += speed;
            }
        }
        sums
    }

    /// Eq. 1 summed over the team's fields: Σ over its fruits of yield ÷ the team's summed
    /// speed at that fruit. The team picks its fields one after another, all together, so every
    /// member's speed counts at every field, at that field's fruit (§3.2, §4.1.1: "their
    /// metrics (e.g., ept) are summed"). A fruit with yield but no speed makes it infinite.
    pub fn ept_s(&self, team: usize, sums: &PerFruit<f64>) -> f64 {
        self.team_fruits(team)
            .iter()
            .map(|&f| field_time_s(self.yield_g(team, f), sums[f.index()]))
            .sum()
    }
}

/// The time to pick `yield_g` at a summed speed: zero for nothing to pick, infinite for no one.
pub(super) fn field_time_s(yield_g: f64, speed_sum_g_per_s: f64) -> f64 {
    if yield_g <= 0.0 {
        0.0
    } else if speed_sum_g_per_s > 0.0 {
        yield_g / speed_sum_g_per_s
    } else {
        f64::INFINITY
    }
}

/// A speed the arithmetic can trust: negative or non-finite speeds count as zero.
fn sane_speed(speed_g_per_s: f64) -> f64 {
    if speed_g_per_s.is_finite() {
        speed_g_per_s.max(0.0)
    } else {
        0.0
    }
}
