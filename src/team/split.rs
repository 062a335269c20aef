//! The runner split of a planned team: the team on its largest field as a [`sim::Scenario`],
//! a finished sweep over runner shares summarised with the field plan at its recommendation,
//! and the sentence the pages show of a stored split.

use sim::{Scenario, Simulator, SweepReport};

use super::field_plan::{FieldPlan, recommended_field_plan};
use super::{PlannedTeamField, TeamError};
use crate::format::hours;

/// What the plan page needs of a team's stored split on every view.
#[derive(Clone, Debug, PartialEq)]
pub struct SplitSummary {
    /// The team's position in the plan.
    pub position: i32,
    /// The members it was computed for, sorted.
    pub members: Vec<String>,
    /// Recommended runners.
    pub runners: i32,
    /// Their share of the team.
    pub runner_share: f64,
    /// When, RFC 3339.
    pub computed_at: String,
}

/// Mean weight of one fruit, in grams, by fruit (strawberry, raspberry, blackberry, cherry):
/// the simulator counts fruit. Typical UK picking weights; `--fruit-weight-g` overrides them.
pub const FRUIT_WEIGHT_G: [f64; 4] = [15.0, 4.0, 6.0, 8.0];

/// The scenario of a planned team on its largest field of the day. `fruit_weight_g`
/// overrides the fruit's default weight.
pub fn scenario(
    planned: &PlannedTeamField,
    fruit_weight_g: Option<f64>,
) -> Result<Scenario, TeamError> {
    let geometry = planned.geometry()?;
    let fruit_weight_g = match (fruit_weight_g, planned.fruit) {
        (Some(weight), _) => weight,
        (None, Some(fruit)) => FRUIT_WEIGHT_G[fruit.index()],
        (None, None) => {
            return Err(TeamError::NoFruit {
                field_id: planned.field_id.clone(),
            });
        }
    };
    Scenario::custom(
        geometry,
        planned.estimated_yield_g as f64,
        fruit_weight_g,
        &planned.speeds_g_per_s,
    )
    .map_err(planned.refused())
}

/// A finished sweep of a team with the field plan at its recommendation: what is stored per
/// team, beside the sweep's chart (drawn by the job, [`super::jobs`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SplitResult {
    /// The members it was computed for, sorted worker ids.
    pub members: Vec<String>,
    /// First seed and number of seeds per split.
    pub seeds: (u64, u64),
    /// Recommended runners.
    pub runners: usize,
    /// Their share of the team.
    pub runner_share: f64,
    /// The sweep's points and recommendation, as JSON.
    pub report_json: String,
    /// The field plan at the recommendation, for the first seed.
    pub plan: FieldPlan,
}

/// Plans what a finished sweep of `planned` recommends.
pub fn summarise(
    sim: &Simulator,
    planned: &PlannedTeamField,
    report: &SweepReport,
    seeds: &[u64],
) -> Result<SplitResult, TeamError> {
    let first_seed = *seeds.first().ok_or(TeamError::NoSeeds)?;
    let plan = recommended_field_plan(
        sim,
        &planned.field_id,
        &planned.worker_ids,
        report,
        first_seed,
    )?;
    let report_json = serde_json::json!({
        "points": report.points,
        "recommendation": report.recommendation,
    })
    .to_string();
    Ok(SplitResult {
        members: planned.worker_ids.clone(),
        seeds: (first_seed, seeds.len() as u64),
        runners: report.recommendation.runners,
        runner_share: report.recommendation.runner_share,
        report_json,
        plan,
    })
}

/// A stored split as people read it (the plan page, `harvest plan --show`), for a team whose
/// sorted worker ids are `members`, with its field plan's finish: whether the split is still
/// the team's, and the sentence — "Recommended 3 runners : 24 pickers (11 %), expected finish
/// 7:50." or, after a move, "Runner split out of date since a move (it was …)."
pub fn describe(split: &SplitSummary, finish_s: Option<f64>, members: &[&str]) -> (bool, String) {
    let size = split.members.len();
    let pickers = size.saturating_sub(usize::try_from(split.runners).unwrap_or(0));
    let noun = if split.runners == 1 {
        "runner"
    } else {
        "runners"
    };
    let ratio = format!(
        "{} {noun} : {pickers} pickers ({:.0} %)",
        split.runners,
        split.runner_share * 100.0
    );
    if split.members == members {
        let finish = finish_s.map_or_else(|| "?".to_owned(), hours);
        let advice = edge_advice(split.runners, size)
            .map(|a| format!(" {a}"))
            .unwrap_or_default();
        (
            true,
            format!("Recommended {ratio}, expected finish {finish}.{advice}"),
        )
    } else {
        (
            false,
            format!("Runner split out of date since a move (it was {ratio})."),
        )
    }
}

/// What a manager should know of a stored split of `runners` in a team of `team_size` at an
/// edge of its sweep (the web's and `--store`'s sweeps go past every other edge, so only 1
/// runner and 1 picker remain): "… compare with self-transport."
pub fn edge_advice(runners: i32, team_size: usize) -> Option<&'static str> {
    let runners = usize::try_from(runners).unwrap_or(0);
    sim::Edge::past_edges(runners, team_size).advice(runners, team_size.saturating_sub(runners))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_split_at_one_runner_says_fewer_could_be_better_and_to_compare_with_self_transport() {
        let split = |runners: i32| SplitSummary {
            position: 0,
            members: ["W1", "W2", "W3", "W4"].map(String::from).to_vec(),
            runners,
            runner_share: f64::from(runners) / 4.0,
            computed_at: String::new(),
        };
        let members = ["W1", "W2", "W3", "W4"];

        let (fresh, one) = describe(&split(1), Some(3_600.0), &members);
        let (_, two) = describe(&split(2), Some(3_600.0), &members);

        assert!(fresh);
        assert!(
            one.starts_with("Recommended 1 runner : 3 pickers (25 %), expected finish 1:00. ")
                && one.ends_with("compare with self-transport."),
            "{one}"
        );
        assert_eq!(
            two,
            "Recommended 2 runners : 2 pickers (50 %), expected finish 1:00."
        );
    }
}
