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
    lang: Lang,
    heading: String,
    message: String,
    /// For a manager: (date, link, team leader) of published teams.
    chooser: Vec<(String, String, String)>,
}

pub(super) async fn my_team(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    asked: Asked,
) -> Result<Response, WebError> {
    let lang = asked.team_page_lang(&user);
    leader_page(&state, user, lang, None).await
}

pub(super) async fn my_team_on(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    asked: Asked,
    Path(date): Path<String>,
) -> Result<Response, WebError> {
    let date = NaiveDate::parse_from_str(&date, "%Y-%m-%d").map_err(|_| WebError::NotFound)?;
    let lang = asked.team_page_lang(&user);
    leader_page(&state, user, lang, Some(date)).await
}

async fn leader_page(
    state: &AppState,
    user: User,
    lang: Lang,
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
                lang.t("team-none-published")
            } else {
                lang.t("team-chooser")
            };
            return home(user, lang, message, chooser);
        }
        (Role::TeamLeader, None) => {
            return home(user, lang, lang.t("team-not-linked"), Vec::new());
        }
        (Role::TeamLeader, Some(name)) => name,
    };
    let today = chrono::Local::now().date_naive();
    let Some(shown) = teams::leader_plan(&state.db, &name, date, today).await? else {
        let message = match date {
            Some(date) => lang.t1("team-none-for-date", "date", lang.date(date)),
            None => lang.t("team-none-yet"),
        };
        return home(user, lang, message, Vec::new());
    };
    team_response(state, user, lang, shown.plan_id, shown.position, shown.kept).await
}

fn home(
    user: User,
    lang: Lang,
    message: String,
    chooser: Vec<(String, String, String)>,
) -> Result<Response, WebError> {
    let heading = match (&user.role, &user.team_leader) {
        (Role::Manager, _) => lang.t("team-pages"),
        (Role::TeamLeader, Some(name)) => lang.t1("team-of", "leader", name.as_str()),
        (Role::TeamLeader, None) => lang.t("nav-my-team"),
    };
    Ok(render(&TeamHomePage {
        heading,
        lang,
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
    lang: Lang,
    team_leader: String,
    date: Option<NaiveDate>,
    /// `Saturday 6 June 2026: 812 kg picked of 900 kg planned. Last tray at 12:41.`
    summary: String,
    people: Vec<YesterdayRow>,
}

fn summary_of(lang: Lang, date: NaiveDate, team: Option<&crate::day_after::TeamDay>) -> String {
    let date = lang.date(date);
    let Some(t) = team else {
        return date;
    };
    let picked = lang.number(t.picked_kg, 0);
    let mut text = if t.planned_kg > 0.0 {
        let planned = lang.number(t.planned_kg, 0);
        let message = lang.msg("yesterday-picked-of").arg("planned", planned);
        message.arg("date", date).arg("picked", picked).to_string()
    } else {
        let message = lang.msg("yesterday-picked").arg("date", date);
        message.arg("picked", picked).to_string()
    };
    if let Some(s) = t.actual_finish_s {
        text.push(' ');
        text += &lang.t1("yesterday-last-tray", "time", hours(f64::from(s)));
    }
    text
}

pub(super) async fn yesterday(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    asked: Asked,
) -> Result<Response, WebError> {
    let lang = asked.team_page_lang(&user);
    let Some(name) = user.team_leader.clone() else {
        let message = match user.role {
            Role::Manager => lang.t("yesterday-manager"),
            Role::TeamLeader => lang.t("team-not-linked"),
        };
        return home(user, lang, message, Vec::new());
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
            (summary_of(lang, date, team), people)
        }
    };
    Ok(render(&YesterdayPage {
        signed_in: Some(user),
        lang,
        team_leader: name,
        date,
        summary,
        people,
    })?
    .into_response())
}
