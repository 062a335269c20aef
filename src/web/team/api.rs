//! `GET /api/v1/plans/{id}/teams/{position}`: a team with its job, split and transport as JSON.

use super::*;
use crate::db::transport::StoredComparison;
use crate::pay::Pence;

/// `GET /api/v1/plans/{id}/teams/{position}`.
#[derive(Serialize)]
pub(super) struct TeamJson {
    #[serde(flatten)]
    team: PlanTeam,
    job: Option<Status>,
    split: Option<SplitJson>,
    /// The transport in use; `null` when none was compared (the split is the plan).
    transport: Option<TransportJson>,
    /// The stored comparison's options, priced when the farm set transport costs; `null`
    /// when none was compared.
    comparison: Option<ComparisonJson>,
}

/// The stored comparison, as the API gives it.
#[derive(Serialize)]
struct ComparisonJson {
    field_id: String,
    runs: usize,
    computed_at: String,
    /// Whether the rows carry costs (the farm set transport costs in force on the date).
    priced: bool,
    /// The picked-by time in force, `H:MM`; `null` without one.
    picked_by: Option<String>,
    rows: Vec<ComparisonRowJson>,
    /// The recommended row's counts and why: the cheapest that finishes in time, ties to
    /// fewer carriers; the fastest when unpriced.
    recommended: Option<RecommendedJson>,
}

#[derive(Serialize)]
struct ComparisonRowJson {
    kind: &'static str,
    label: String,
    pickers: usize,
    runners: usize,
    robots: usize,
    trays_per_hour: f64,
    block_time_s: f64,
    block_time_ci95_s: [f64; 2],
    labour_cost: Option<Pence>,
    robot_cost: Option<Pence>,
    cost_per_kg: Option<Pence>,
    finishes_by_deadline: Option<bool>,
}

#[derive(Serialize)]
struct RecommendedJson {
    robots: usize,
    runners: usize,
    reason: String,
}

fn comparison_json(stored: &StoredComparison) -> ComparisonJson {
    let comparison = &stored.comparison;
    let pricing = stored.pricing.as_ref();
    let pence = |p: f64| Pence(p.round() as i64);
    let rows: Vec<ComparisonRowJson> = comparison
        .rows
        .iter()
        .map(|row| {
            let candidate = row.candidate();
            let cost = pricing.map(|p| p.cost(&candidate));
            ComparisonRowJson {
                kind: row.transport.kind(),
                label: row.transport.label(),
                pickers: row.pickers,
                runners: candidate.runners,
                robots: candidate.robots,
                trays_per_hour: row.trays_per_hour,
                block_time_s: row.block_time_s,
                block_time_ci95_s: row.block_time_ci95_s,
                labour_cost: cost.map(|c| pence(c.labour_pence)),
                robot_cost: cost.map(|c| pence(c.robot_pence)),
                cost_per_kg: cost.map(|c| pence(c.per_kg_pence)),
                finishes_by_deadline: cost.and_then(|c| c.finishes_by_deadline),
            }
        })
        .collect();
    let recommended = comparison
        .recommended(pricing)
        .map(|(i, reason)| RecommendedJson {
            robots: rows[i].robots,
            runners: rows[i].runners,
            reason,
        });
    ComparisonJson {
        field_id: comparison.field_id.clone(),
        runs: comparison.runs,
        computed_at: stored.computed_at.clone(),
        priced: pricing.is_some(),
        picked_by: pricing
            .and_then(|p| p.costs.picked_by_s)
            .map(|s| crate::format::hours(f64::from(s))),
        rows,
        recommended,
    }
}

/// The transport in use, as the API gives it.
#[derive(Serialize)]
struct TransportJson {
    /// `self_transport`, `runners` or `robots`.
    kind: &'static str,
    /// Runners or robots; 0 for self-transport.
    carriers: usize,
    /// `8 robots`.
    label: String,
    /// A manager chose it; otherwise it is the comparison's recommended option.
    chosen_by_manager: bool,
    /// Whether every member picks (robots or self-transport): the members' roles are then
    /// all `picker`, though the stored split still has its runners.
    every_member_picks: bool,
    /// The team changed since the comparison was computed.
    stale: bool,
}

#[derive(Serialize)]
struct SplitJson {
    stale: bool,
    strategy: String,
    first_seed: i64,
    seed_count: i32,
    runners: i32,
    runner_share: f64,
    computed_at: String,
    report: serde_json::Value,
    field_plan: FieldPlan,
}

pub(super) async fn api_team(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Path((plan_id, position)): Path<(i64, i32)>,
) -> Result<Json<TeamJson>, ApiError> {
    let mut team = load_team(&state, plan_id, position).await?;
    // The job's state before its split: a job stores its split before it finishes, so a
    // finished job's split is always found (read the other way round, a split stored between
    // the two reads would be missing beside "finished").
    let job = state
        .jobs
        .status(&TeamJob::RunnerSplit.key(plan_id, position))
        .await?;
    let stored = runner_splits::find(&state.db, plan_id, position, Detail::Full).await?;
    let split = match stored {
        Some(s) => Some(SplitJson {
            stale: s.members != team.member_ids(),
            report: serde_json::from_str(&s.report)
                .map_err(|e| Error::Corrupt(format!("a stored sweep report: {e}")))?,
            strategy: s.strategy.to_string(),
            first_seed: s.first_seed,
            seed_count: s.seed_count,
            runners: s.runners,
            runner_share: s.runner_share,
            computed_at: s.computed_at,
            field_plan: s.field_plan,
        }),
        None => None,
    };
    let stored = transport::find(&state.db, plan_id, position).await?;
    let comparison = stored.as_ref().map(comparison_json);
    let chosen = stored.as_ref().and_then(StoredComparison::chosen);
    let transport = chosen.map(|c| TransportJson {
        kind: c.transport.kind(),
        carriers: c.transport.carrier_count(),
        label: c.transport.label(),
        chosen_by_manager: c.by_manager,
        every_member_picks: c.transport.every_member_picks(),
        stale: c.members != team.member_ids(),
    });
    if transport.as_ref().is_some_and(|t| t.every_member_picks) {
        for member in &mut team.members {
            member.role = MemberRole::Picker;
        }
    }
    Ok(Json(TeamJson {
        job,
        team,
        split,
        transport,
        comparison,
    }))
}
