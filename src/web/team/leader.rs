//! The team leader's page: `/team` (today's, else the next, else the latest published
//! team; a manager's chooser of published teams) and `/team/{date}`.

use super::*;

/// Published teams listed in a manager's chooser on `/team`.
const CHOOSER_LENGTH: i64 = 50;

#[derive(Template)]
#[template(path = "team_home.html")]
struct TeamHomePage {
    signed_in: Option<User>,
    heading: String,
    message: String,
    /// For a manager: (date, link, team leader) of published teams.
    chooser: Vec<(String, String, String)>,
}

pub(super) async fn my_team(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
) -> Result<Response, WebError> {
    leader_page(&state, user, None).await
}

pub(super) async fn my_team_on(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    Path(date): Path<String>,
) -> Result<Response, WebError> {
    let date = NaiveDate::parse_from_str(&date, "%Y-%m-%d").map_err(|_| WebError::NotFound)?;
    leader_page(&state, user, Some(date)).await
}

async fn leader_page(
    state: &AppState,
    user: User,
    date: Option<NaiveDate>,
) -> Result<Response, WebError> {
    let name = match (user.role, user.team_leader.clone()) {
        (Role::Manager, _) => {
            let chooser = teams::published_teams(&state.db, CHOOSER_LENGTH)
                .await?
                .into_iter()
                .map(|team| {
                    (
                        team.date.to_string(),
                        format!("/plans/{}/teams/{}", team.plan_id, team.position),
                        team.team_leader,
                    )
                })
                .collect::<Vec<_>>();
            let message = if chooser.is_empty() {
                "No plan has been published yet.".into()
            } else {
                "Team leaders see their own team's published plan here. Open a team:".into()
            };
            return home(user, message, chooser);
        }
        (Role::TeamLeader, None) => {
            let message = "Your login is not linked to a team leader yet; ask the manager.";
            return home(user, message.into(), Vec::new());
        }
        (Role::TeamLeader, Some(name)) => name,
    };
    let today = chrono::Local::now().date_naive();
    let Some(shown) = teams::leader_plan(&state.db, &name, date, today).await? else {
        let message = match date {
            Some(date) => format!("No plan for your team has been published for {date}."),
            None => "No plan has been published for your team yet. Check again later.".into(),
        };
        return home(user, message, Vec::new());
    };
    team_response(state, user, shown.plan_id, shown.position, shown.kept).await
}

fn home(
    user: User,
    message: String,
    chooser: Vec<(String, String, String)>,
) -> Result<Response, WebError> {
    let heading = match (&user.role, &user.team_leader) {
        (Role::Manager, _) => "Team pages".to_owned(),
        (Role::TeamLeader, Some(name)) => format!("Team of {name}"),
        (Role::TeamLeader, None) => "My team".to_owned(),
    };
    Ok(render(&TeamHomePage {
        heading,
        signed_in: Some(user),
        message,
        chooser,
    })?
    .into_response())
}
