//! The team leader's page: `/team` (today's, else the next, else the latest published
//! team; a manager's chooser of published teams) and `/team/{date}`; and `/team/yesterday`,
//! what their team did on the latest day with scans: kg, trays and hours per person, not pay.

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

/// One person of the team's yesterday.
struct YesterdayRow {
    name: String,
    trays: u64,
    kg: f64,
    hours: f64,
    estimated: bool,
}

#[derive(Template)]
#[template(path = "team_yesterday.html")]
struct YesterdayPage {
    signed_in: Option<User>,
    team_leader: String,
    date: Option<NaiveDate>,
    /// After the date: `: 812 kg picked of 900 kg planned, last tray at 12:41`.
    summary: String,
    people: Vec<YesterdayRow>,
}

fn summary_of(team: Option<&crate::day_after::TeamDay>) -> String {
    let Some(t) = team else {
        return String::new();
    };
    let mut text = format!(": {:.0} kg picked", t.picked_kg);
    if t.planned_kg > 0.0 {
        text += &format!(" of {:.0} kg planned", t.planned_kg);
    }
    if let Some(s) = t.actual_finish_s {
        text += &format!(", last tray at {}", hours(f64::from(s)));
    }
    text
}

pub(super) async fn yesterday(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
) -> Result<Response, WebError> {
    let Some(name) = user.team_leader.clone() else {
        let message = match user.role {
            Role::Manager => "The day after of every team is on the manager's “Yesterday” page.",
            Role::TeamLeader => "Your login is not linked to a team leader yet; ask the manager.",
        };
        return home(user, message.into(), Vec::new());
    };
    let date = crate::db::pay::last_picking_date(&state.db).await?;
    let (summary, people) = match date {
        None => (String::new(), Vec::new()),
        Some(date) => {
            let day = crate::day_after::load(&state.db, date).await?;
            let people = day
                .workers
                .iter()
                .filter(|w| {
                    w.picked_for.as_deref().or(w.planned_team.as_deref()) == Some(name.as_str())
                })
                .map(|w| YesterdayRow {
                    name: w.pay.name.clone(),
                    trays: w.trays(),
                    kg: w.kg(),
                    hours: w.pay.hours,
                    estimated: w.pay.hours_estimated,
                })
                .collect();
            let team = day.teams.iter().find(|t| t.team_leader == name);
            (summary_of(team), people)
        }
    };
    Ok(render(&YesterdayPage {
        signed_in: Some(user),
        team_leader: name,
        date,
        summary,
        people,
    })?
    .into_response())
}
