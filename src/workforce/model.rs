//! The fitted worker model: a level and a modelled speed for every worker and fruit (§3.1).

use std::collections::BTreeMap;

use importers::Fruit;
use serde::Serialize;

use super::clustering::cluster_speeds;
use super::{
    MeasuredSpeed, ModelError, PickingDay, UNKNOWN_LEVEL, WorkerModelValidParams, measure_speeds,
};

/// A farm manager's decision that a worker has a given expertise level at a fruit.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct LevelOverride {
    /// The worker.
    pub worker_id: String,
    /// The fruit.
    pub fruit: Fruit,
    /// The level, −1 (unknown) up to the configured number of levels − 1.
    pub level: i8,
}

/// One fruit's expertise levels.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FruitClusters {
    /// The fruit.
    pub fruit: Fruit,
    /// The cluster centres in g/s, slowest first; the index is the expertise level.
    pub centres_g_per_s: Vec<f64>,
    /// How many workers' measured speeds fell in each cluster.
    pub sizes: Vec<usize>,
    /// The speed given to workers at level −1 for this fruit.
    pub default_speed_g_per_s: f64,
}

/// What the model knows about one worker at one fruit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkerFruitDetail {
    /// The worker.
    pub worker_id: String,
    /// The fruit.
    pub fruit: Fruit,
    /// The measured speed before clustering, when the data gave one.
    pub measured_speed_g_per_s: Option<f64>,
    /// The expertise level: −1 unknown, 0 slowest cluster upwards.
    pub level: i8,
    /// The modelled speed: the level's cluster centre, or the fruit's default at level −1.
    pub speed_g_per_s: f64,
    /// Days that gave a speed.
    pub days_used: u32,
    /// Trays checked in on the days used.
    pub trays_used: u32,
    /// Days with any tray of this fruit.
    pub days_picked: u32,
    /// Whether the level is a manager's override.
    pub overridden: bool,
}

/// Picking speeds and expertise levels of a workforce, per fruit (§3.1).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkerModel {
    /// One entry per fruit, in [`Fruit::ALL`] order.
    fruits: Vec<FruitClusters>,
    /// One entry per worker–fruit pair with data or an override, sorted by worker then fruit.
    workers: Vec<WorkerFruitDetail>,
}

impl WorkerModelValidParams {
    /// Builds the model from per-day aggregates and a manager's level overrides.
    ///
    /// Per fruit, the measured speeds ([`measure_speeds`]) are clustered by k-means into at
    /// most [`levels`](Self::levels) levels, slowest first, and each worker's modelled speed is
    /// their cluster's centre. A pair without a measured speed gets level −1 and the fruit's
    /// default speed, [`default_factor`](Self::default_factor) × the level-0 centre (or the
    /// fallback speed when nobody has a speed for the fruit). An override wins over the data;
    /// the overridden worker's speed becomes that level's centre. When the fruit has fewer
    /// clusters than the overridden level, the highest existing level is used (and −1 when it
    /// has none), since a level only has a speed through its cluster. Of several overrides of
    /// the same pair the last wins. Overrides do not move the clusters.
    pub fn fit(
        &self,
        days: &[PickingDay],
        overrides: &[LevelOverride],
    ) -> Result<WorkerModel, ModelError> {
        self.fit_measured(&measure_speeds(days), overrides)
    }

    /// [`fit`](Self::fit) from the measured speeds of the days ([`measure_speeds`] or
    /// [`SpeedTallies::measured`](super::SpeedTallies::measured)), sorted by worker then
    /// fruit: the clustering and the overrides.
    pub fn fit_measured(
        &self,
        measured: &[MeasuredSpeed],
        overrides: &[LevelOverride],
    ) -> Result<WorkerModel, ModelError> {
        let max_level = i8::try_from(self.levels() - 1).unwrap_or(i8::MAX);
        if let Some(bad) = overrides
            .iter()
            .find(|o| !(UNKNOWN_LEVEL..=max_level).contains(&o.level))
        {
            return Err(ModelError::OverrideLevel {
                worker_id: bad.worker_id.clone(),
                fruit: bad.fruit,
                level: bad.level,
                max_level,
            });
        }
        let mut workers: Vec<WorkerFruitDetail> = measured.iter().map(unclustered).collect();
        let mut fruits = Vec::with_capacity(Fruit::ALL.len());
        for fruit in Fruit::ALL {
            let (members, speeds): (Vec<usize>, Vec<f64>) = measured
                .iter()
                .enumerate()
                .filter(|(_, m)| m.fruit == fruit)
                .filter_map(|(i, m)| Some((i, m.speed_g_per_s?)))
                .unzip();
            let seed = self.seed().wrapping_add(fruit.index() as u64);
            let levels = cluster_speeds(&speeds, self.levels(), seed, self.max_iterations())
                .map_err(|reason| ModelError::Clustering { fruit, reason })?;
            for (&i, &level) in members.iter().zip(&levels.levels) {
                workers[i].level = i8::try_from(level).unwrap_or(i8::MAX);
                workers[i].speed_g_per_s = levels.centres[level];
            }
            let default_speed_g_per_s = levels
                .centres
                .first()
                .map_or(self.fallback_speed_g_per_s(), |slowest| {
                    self.default_factor() * slowest
                });
            fruits.push(FruitClusters {
                fruit,
                centres_g_per_s: levels.centres,
                sizes: levels.sizes,
                default_speed_g_per_s,
            });
        }
        for detail in workers.iter_mut().filter(|d| d.level == UNKNOWN_LEVEL) {
            detail.speed_g_per_s = fruits[detail.fruit.index()].default_speed_g_per_s;
        }
        let mut model = WorkerModel { fruits, workers };
        model.apply_overrides(overrides);
        Ok(model)
    }
}

/// A detail for a measured pair, before clustering gives it a level and speed.
fn unclustered(measured: &MeasuredSpeed) -> WorkerFruitDetail {
    WorkerFruitDetail {
        worker_id: measured.worker_id.clone(),
        fruit: measured.fruit,
        measured_speed_g_per_s: measured.speed_g_per_s,
        level: UNKNOWN_LEVEL,
        speed_g_per_s: 0.0,
        days_used: measured.days_used,
        trays_used: measured.trays_used,
        days_picked: measured.days_picked,
        overridden: false,
    }
}

impl WorkerModel {
    /// Reassembles a model from its parts as they were stored: one [`FruitClusters`] per
    /// fruit in [`Fruit::ALL`] order, and the details (sorted here). `None` when the fruits
    /// are not exactly that.
    pub fn from_parts(
        fruits: Vec<FruitClusters>,
        mut workers: Vec<WorkerFruitDetail>,
    ) -> Option<WorkerModel> {
        if !fruits.iter().map(|f| f.fruit).eq(Fruit::ALL) {
            return None;
        }
        workers
            .sort_by(|a, b| (a.worker_id.as_str(), a.fruit).cmp(&(b.worker_id.as_str(), b.fruit)));
        Some(WorkerModel { fruits, workers })
    }

    fn apply_overrides(&mut self, overrides: &[LevelOverride]) {
        let last: BTreeMap<(&str, Fruit), i8> = overrides
            .iter()
            .map(|o| ((o.worker_id.as_str(), o.fruit), o.level))
            .collect();
        for ((worker_id, fruit), asked) in last {
            let clusters = &self.fruits[fruit.index()];
            let highest = i8::try_from(clusters.centres_g_per_s.len()).unwrap_or(i8::MAX) - 1;
            let level = asked.min(highest);
            let speed_g_per_s = usize::try_from(level)
                .map_or(clusters.default_speed_g_per_s, |l| {
                    clusters.centres_g_per_s[l]
                });
            let at = match self.position(worker_id, fruit) {
                Ok(at) => at,
                Err(at) => {
                    self.workers.insert(
                        at,
                        WorkerFruitDetail {
                            worker_id: worker_id.to_owned(),
                            fruit,
                            measured_speed_g_per_s: None,
                            level,
                            speed_g_per_s,
                            days_used: 0,
                            trays_used: 0,
                            days_picked: 0,
                            overridden: true,
                        },
                    );
                    at
                }
            };
            let detail = &mut self.workers[at];
            detail.level = level;
            detail.speed_g_per_s = speed_g_per_s;
            detail.overridden = true;
        }
    }

    fn position(&self, worker_id: &str, fruit: Fruit) -> Result<usize, usize> {
        self.workers
            .binary_search_by(|d| (d.worker_id.as_str(), d.fruit).cmp(&(worker_id, fruit)))
    }

    /// What the model knows about a worker at a fruit, when it has data or an override.
    pub fn detail(&self, worker_id: &str, fruit: Fruit) -> Option<&WorkerFruitDetail> {
        self.position(worker_id, fruit)
            .ok()
            .map(|at| &self.workers[at])
    }

    /// The worker's expertise level at the fruit: −1 when unknown (including unknown workers).
    pub fn level(&self, worker_id: &str, fruit: Fruit) -> i8 {
        self.detail(worker_id, fruit)
            .map_or(UNKNOWN_LEVEL, |d| d.level)
    }

    /// The worker's modelled picking speed at the fruit in g/s (the default when unknown).
    pub fn speed_g_per_s(&self, worker_id: &str, fruit: Fruit) -> f64 {
        self.detail(worker_id, fruit)
            .map_or(self.fruit(fruit).default_speed_g_per_s, |d| d.speed_g_per_s)
    }

    /// Whether the worker has checked in any tray of the fruit, or a manager gave them a level.
    pub fn picked_before(&self, worker_id: &str, fruit: Fruit) -> bool {
        self.detail(worker_id, fruit)
            .is_some_and(|d| d.days_picked > 0 || d.level > UNKNOWN_LEVEL)
    }

    /// The fruit's levels: centres, sizes and default speed.
    pub fn fruit(&self, fruit: Fruit) -> &FruitClusters {
        &self.fruits[fruit.index()]
    }

    /// Every fruit's levels, in [`Fruit::ALL`] order.
    pub fn fruits(&self) -> &[FruitClusters] {
        &self.fruits
    }

    /// Every worker–fruit pair with data or an override, sorted by worker then fruit.
    pub fn details(&self) -> &[WorkerFruitDetail] {
        &self.workers
    }
}

#[cfg(test)]
mod tests;
