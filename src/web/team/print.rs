//! The printable plan: one A4 page per team, with each picker's rows and, where they fit,
//! each runner's pickups in order.

use axum::extract::Query;

use super::*;
use crate::db::users;

/// What one printed A4 page of a team holds at 8 pt, in table lines of about
/// [`PRINT_LINE_CHARS`] characters, leaving room for the headings (measured in Chromium with
/// the sample day's teams, and kept on the safe side).
const PRINT_PAGE_LINES: usize = 76;
/// Characters per printed table line (a line of a picker's rows holds ~110, less the
/// picker's name before it).
const PRINT_LINE_CHARS: usize = 85;
/// Lines of a printed team's headings, hints and table heads.
const PRINT_FIXED_LINES: usize = 9;

/// Printed lines of a wrapped list of `labels` joined by ` · `.
fn printed_lines(labels: impl Iterator<Item = String>) -> usize {
    let chars: usize = labels.map(|label| label.chars().count() + 3).sum();
    chars.div_ceil(PRINT_LINE_CHARS).max(1)
}

/// Does the printed page have room for each runner's pickups in order (condensed into
/// stints)? A team of ~30 has runners taking ~120 trays each from every picker in turn,
/// which hardly condense: their page gives each runner's summary and says where the order is.
pub(super) fn room_for_pickup_sequences(plan: &FieldPlan) -> bool {
    let pickers: usize = plan
        .pickers
        .iter()
        .map(|p| printed_lines(p.stints().iter().map(Stint::label)))
        .sum();
    let runners: usize = plan
        .runners
        .iter()
        .map(|r| 1 + printed_lines(r.stints().iter().map(PickupStint::label)))
        .sum();
    PRINT_FIXED_LINES + pickers + runners <= PRINT_PAGE_LINES
}

#[derive(Template)]
#[template(path = "plan_print.html")]
struct PrintPage {
    signed_in: Option<User>,
    /// The page around the sheets: English, as the manager's pages are.
    lang: Lang,
    plan_id: i64,
    date: String,
    /// The language asked for every sheet; empty for each team leader's own.
    asked: String,
    teams: Vec<TeamView>,
}

#[derive(Debug, Default, serde::Deserialize)]
#[serde(default)]
pub(super) struct PrintQuery {
    /// A language code for every sheet; empty or missing for each team leader's.
    lang: String,
}

/// Every team's sheet, each in its team leader's language (their setting; English when they
/// have none, or no login), or all in the language `?lang=` names.
pub(super) async fn print_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(plan_id): Path<i64>,
    Query(query): Query<PrintQuery>,
) -> Result<Response, WebError> {
    let positions = teams::team_positions(&state.db, plan_id).await?;
    if positions.is_empty() {
        return Err(WebError::NotFound);
    }
    let asked = match query.lang.trim() {
        "" => None,
        code => Some(Lang::find(code).ok_or(WebError::NotFound)?),
    };
    let languages = users::team_leader_languages(&state.db).await?;
    let picking_start_s = settings::picking_start_s(&state.db).await?;
    let mut teams = Vec::with_capacity(positions.len());
    for position in positions {
        let team = load_team(&state, plan_id, position).await?;
        let stored = runner_splits::find(&state.db, plan_id, position, Detail::FieldPlan).await?;
        let chosen = transport::chosen(&state.db, plan_id, position).await?;
        let lang = asked.unwrap_or_else(|| {
            Lang::negotiate(languages.get(&team.team_leader).map(String::as_str), None)
        });
        teams.push(team_view(
            &team,
            stored,
            chosen.as_ref(),
            format!("-{position}"),
            picking_start_s,
            lang,
        ));
    }
    Ok(render(&PrintPage {
        signed_in: Some(user),
        lang: Lang::english(),
        plan_id,
        date: teams.first().map(|t| t.date.clone()).unwrap_or_default(),
        asked: asked.map(|l| l.code().to_owned()).unwrap_or_default(),
        teams,
    })?
    .into_response())
}
