//! What a day's planning starts from: the teams' work and a model of the workers.

use std::collections::BTreeMap;

use importers::Fruit;
use serde::Serialize;

use crate::workforce::{UNKNOWN_LEVEL, WorkerModel};

/// One field to pick on the day, with the manager's estimate of its ripe yield.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct FieldWork {
    /// The field's id.
    pub field_id: String,
    /// The fruit the field grows.
    pub fruit: Fruit,
    /// The estimated ripe yield for the day, in grams.
    pub estimated_yield_g: u64,
}

/// One team's work for the day: every field of one team leader (§3.2, §4.1.1).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct TeamWork {
    /// The team leader, who names the team.
    pub team_leader: String,
    /// The fields the team picks, one after another.
    pub fields: Vec<FieldWork>,
}

impl TeamWork {
    /// One team per team leader of `fields_by_leader`, in team-leader order, each team's
    /// fields sorted by field id.
    pub fn by_team_leader(fields_by_leader: BTreeMap<String, Vec<FieldWork>>) -> Vec<TeamWork> {
        fields_by_leader
            .into_iter()
            .map(|(team_leader, mut fields)| {
                fields.sort_by(|a, b| a.field_id.cmp(&b.field_id));
                TeamWork {
                    team_leader,
                    fields,
                }
            })
            .collect()
    }

    /// The team's total estimated yield in grams.
    pub fn estimated_yield_g(&self) -> u64 {
        self.fields.iter().map(|f| f.estimated_yield_g).sum()
    }
}

/// How complete the data behind the model is (§4.3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DataMode {
    /// The whole season is known: a fruit a worker never picked has no speed, so RR0 deals
    /// them to the next team whose fruits they have picked (§4.3).
    Historic,
    /// Only data before the plan date is known: an unknown pair may just be unseen, so it gets
    /// the default speed and plain RR0 ignores it (§3.1).
    #[default]
    Live,
}

/// The speeds and levels the planner needs; [`WorkerModel`] is the real one, tests use tables.
pub trait SpeedModel {
    /// The worker's modelled picking speed at the fruit, in g/s (not negative).
    fn speed_g_per_s(&self, worker_id: &str, fruit: Fruit) -> f64;
    /// The worker's expertise level at the fruit; −1 means unknown (unskilled).
    fn level(&self, worker_id: &str, fruit: Fruit) -> i8;
    /// Whether the worker has ever picked the fruit (even too little for a speed).
    fn picked_before(&self, worker_id: &str, fruit: Fruit) -> bool;
    /// Whether the worker has a known speed at the fruit.
    fn skilled(&self, worker_id: &str, fruit: Fruit) -> bool {
        self.level(worker_id, fruit) > UNKNOWN_LEVEL
    }
}

impl SpeedModel for WorkerModel {
    fn speed_g_per_s(&self, worker_id: &str, fruit: Fruit) -> f64 {
        WorkerModel::speed_g_per_s(self, worker_id, fruit)
    }

    fn level(&self, worker_id: &str, fruit: Fruit) -> i8 {
        WorkerModel::level(self, worker_id, fruit)
    }

    fn picked_before(&self, worker_id: &str, fruit: Fruit) -> bool {
        WorkerModel::picked_before(self, worker_id, fruit)
    }
}
