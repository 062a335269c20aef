//! `GET /api/v1/plans/{id}/teams/{position}`: a team with its job, split and transport as JSON.

use super::*;

/// `GET /api/v1/plans/{id}/teams/{position}`.
#[derive(Serialize)]
pub(super) struct TeamJson {
    #[serde(flatten)]
    team: PlanTeam,
    job: Option<Status>,
    split: Option<SplitJson>,
    /// The transport in use; `null` when none was compared (the split is the plan).
    transport: Option<TransportJson>,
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
    /// A manager chose it; otherwise it is the comparison's fastest option.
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
    let chosen = transport::chosen(&state.db, plan_id, position).await?;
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
    }))
}
