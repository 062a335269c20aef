//! The "Robots for the season" page (managers only): `harvest robots --season` in the
//! browser ([`crate::team::fleet`]). A sizing simulates every team-day at each fleet size, tens
//! of seconds on a big season, so it runs as a background job ([`crate::jobs::Jobs`]) with
//! both cores busy on a blocking thread, and its result (table and chart) is kept in the
//! database (`db::reviews`, [`Kept::FleetSizing`]) under what it was computed from — the data,
//! the plans, the pay rules, the transport costs, the range and the fleet sizes — so that every
//! server shows it and none computes it again. A look (GET) never starts work: the range's
//! sizing, its job's progress, else the last one computed; "Size the fleet" (POST) starts it.
//! While the job runs the page reloads itself every two seconds (no JavaScript), as the
//! Season review does.

use askama::Template;
use axum::Router;
use axum::extract::{Form, Query, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::get;
use chrono::NaiveDate;
use serde::{Deserialize, Serialize};

use super::auth::Manager;
use super::error::WebError;
use super::job_page::Shown;
use super::{AppState, render};
use crate::db::reviews::{self, Kept};
use crate::db::users::User;
use crate::db::{days, fleet, overview::data_version, settings};
use crate::error::Error;
use crate::format::hours;
use crate::i18n::Lang;
use crate::team::fleet::{FleetOptions, FleetReport, MOST_FLEETS, MOST_ROBOTS};

/// Fleet sizes the form starts with.
const FLEETS: &str = "0,2,4,6,8,10,12,14";

/// A finished sizing as kept.
#[derive(Debug, Serialize, Deserialize)]
struct Sizing {
    report: FleetReport,
    chart: Option<String>,
    days_without_teams: usize,
    team_days_left_out: usize,
    team_days_cut: usize,
}

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/robots", get(page).post(run))
}

/// The form as sent: a range (both optional) and the fleet sizes.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct SizingQuery {
    from: String,
    to: String,
    fleets: String,
}

/// One fleet size as shown.
struct RowView {
    robots: usize,
    team_hours: String,
    robot_hours: String,
    labour: String,
    robot_cost: String,
    per_kg: String,
    late_days: usize,
    late_list: String,
    mean_finish: String,
    recommended: bool,
}

#[derive(Template)]
#[template(path = "fleet.html")]
struct FleetPage {
    signed_in: Option<User>,
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
    from_text: String,
    to_text: String,
    fleets_text: String,
    from_error: Option<String>,
    to_error: Option<String>,
    fleets_error: Option<String>,
    shown: Shown<Sizing>,
}

impl FleetPage {
    fn rows(&self, sizing: &Sizing) -> Vec<RowView> {
        let pounds = |pence: f64| format!("£{:.2}", pence / 100.0);
        sizing
            .report
            .rows
            .iter()
            .enumerate()
            .map(|(i, row)| RowView {
                robots: row.robots,
                team_hours: format!("{:.0}", row.team_hours),
                robot_hours: format!("{:.0}", row.robot_hours),
                labour: pounds(row.labour_pence),
                robot_cost: pounds(row.robot_pence),
                per_kg: format!("£{:.3}", row.per_kg_pence / 100.0),
                late_days: row.late_days.len(),
                late_list: row
                    .late_days
                    .iter()
                    .map(|d| d.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
                mean_finish: hours(row.mean_finish_s),
                recommended: i == sizing.report.recommended,
            })
            .collect()
    }

    fn recommended(&self, sizing: &Sizing) -> usize {
        sizing.report.rows[sizing.report.recommended].robots
    }

    /// The days the recommended fleet would not finish in time, the first twenty and how
    /// many more.
    fn late_days(&self, sizing: &Sizing) -> String {
        const SHOWN: usize = 20;
        let late = &sizing.report.rows[sizing.report.recommended].late_days;
        let mut text = late
            .iter()
            .take(SHOWN)
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join(", ");
        if late.len() > SHOWN {
            text.push_str(&format!(" and {} more", late.len() - SHOWN));
        }
        text
    }
}

fn parse_date(text: &str, which: &str) -> Result<Option<NaiveDate>, String> {
    let text = text.trim();
    if text.is_empty() {
        return Ok(None);
    }
    crate::format::parse_date(text)
        .map(Some)
        .ok_or_else(|| format!("the {which} date must look like 2026-05-04, not '{text}'"))
}

/// The fleet sizes as typed: whole numbers, comma-separated, sorted and without repeats.
fn parse_fleets(text: &str) -> Result<Vec<usize>, String> {
    let text = if text.trim().is_empty() { FLEETS } else { text };
    let mut fleets = text
        .split(',')
        .map(|part| {
            let part = part.trim();
            part.parse::<usize>()
                .ok()
                .filter(|&n| n <= MOST_ROBOTS)
                .ok_or_else(|| format!("'{part}' is not a fleet of 0 to {MOST_ROBOTS} robots"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    fleets.sort_unstable();
    fleets.dedup();
    if fleets.len() > MOST_FLEETS {
        return Err(format!(
            "at most {MOST_FLEETS} fleet sizes, not {}",
            fleets.len()
        ));
    }
    Ok(fleets)
}

/// What a valid form runs, and the key its sizing is kept under.
struct Request {
    key: String,
    from: NaiveDate,
    to: NaiveDate,
    fleets: Vec<usize>,
}

/// The page for the form: refused (422) when an input is wrong; else with its request.
async fn form_page(
    state: &AppState,
    user: User,
    query: &SizingQuery,
) -> Result<(FleetPage, Option<Request>), WebError> {
    let from = parse_date(&query.from, "first");
    let mut to = parse_date(&query.to, "last");
    if let (Ok(Some(first)), Ok(Some(last))) = (&from, &to)
        && last < first
    {
        to = Err(format!(
            "the last date must not be before the first ({first})"
        ));
    }
    let fleets = parse_fleets(&query.fleets);
    let page = FleetPage {
        signed_in: Some(user),
        lang: Lang::english(),
        from_text: query.from.trim().to_owned(),
        to_text: query.to.trim().to_owned(),
        fleets_text: if query.fleets.trim().is_empty() {
            FLEETS.to_owned()
        } else {
            query.fleets.trim().to_owned()
        },
        from_error: from.as_ref().err().cloned(),
        to_error: to.as_ref().err().cloned(),
        fleets_error: fleets.as_ref().err().cloned(),
        shown: Shown::Nothing,
    };
    let (Ok(from), Ok(to), Ok(fleets)) = (from, to, fleets) else {
        return Ok((page, None));
    };
    let (from, to) = (from.unwrap_or(days::EARLIEST), to.unwrap_or(days::LATEST));
    let key = format!(
        "fleet/{}/{:?}/{}/{from}/{to}/{fleets:?}",
        data_version(&state.db).await?,
        settings::pay_rules(&state.db).await?,
        fleet::inputs_version(&state.db).await?,
    );
    Ok((
        page,
        Some(Request {
            key,
            from,
            to,
            fleets,
        }),
    ))
}

async fn stored(db: &crate::db::Db, key: Option<&str>) -> Result<Option<Sizing>, Error> {
    let json = match key {
        Some(key) => reviews::get(db, Kept::FleetSizing, key).await?,
        None => reviews::last(db, Kept::FleetSizing).await?,
    };
    // One stored by an older layout is as good as none: the page offers to run it again.
    Ok(json.and_then(|json| serde_json::from_str(&json).ok()))
}

/// `GET /robots`: only reads.
async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<SizingQuery>,
) -> Result<Response, WebError> {
    let (mut page, request) = form_page(&state, user, &query).await?;
    let Some(request) = request else {
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    };
    page.shown = Shown::of(
        &state,
        &request.key,
        "Simulating the season's fleets",
        stored(&state.db, Some(&request.key)).await?,
        stored(&state.db, None),
    )
    .await?;
    Ok(render(&page)?.into_response())
}

/// `POST /robots`: starts the sizing unless it is kept or running, then shows its page (303).
async fn run(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<SizingQuery>,
) -> Result<Response, WebError> {
    let (page, request) = form_page(&state, user, &form).await?;
    let Some(request) = request else {
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    };
    if reviews::get(&state.db, Kept::FleetSizing, &request.key)
        .await?
        .is_none()
    {
        start(&state, request).await?;
    }
    Ok(Redirect::to(&format!(
        "/robots?from={}&to={}&fleets={}",
        super::query_text(&page.from_text),
        super::query_text(&page.to_text),
        super::query_text(&page.fleets_text)
    ))
    .into_response())
}

/// Starts the sizing as a background job, unless it is queued or running already.
async fn start(state: &AppState, request: Request) -> Result<(), WebError> {
    let db = state.db.clone();
    let Request {
        key,
        from,
        to,
        fleets,
    } = request;
    state
        .jobs
        .start(key.clone(), move |progress| async move {
            let run = async {
                let season = fleet::season(&db, from, to, None).await?;
                let options = FleetOptions {
                    fleets,
                    runs: 1,
                    seed: 1,
                };
                progress.set_total(crate::team::fleet::simulations(&season.days, &options) as u64);
                let report = tokio::task::spawn_blocking(move || {
                    crate::team::fleet::size(&season.days, &options, &|| progress.step())
                        .map(|report| (report, season))
                })
                .await
                .map_err(|e| Error::Invalid(format!("the sizing stopped: {e}")))?
                .map_err(|e| Error::Invalid(e.to_string()))?;
                let (report, season) = report;
                let sizing = Sizing {
                    chart: super::embed_chart(crate::charts::fleet_svg(&report)),
                    report,
                    days_without_teams: season.days_without_teams,
                    team_days_left_out: season.team_days_left_out,
                    team_days_cut: season.team_days_cut,
                };
                let json = serde_json::to_string(&sizing)
                    .map_err(|e| Error::Invalid(format!("the sizing as JSON: {e}")))?;
                reviews::store(
                    &db,
                    Kept::FleetSizing,
                    &key,
                    &json,
                    crate::db::now().unix_s(),
                )
                .await?;
                Ok::<_, Error>(())
            };
            run.await.map_err(|e| match e {
                Error::Invalid(message) => message,
                other => {
                    tracing::error!(error = %other, "fleet sizing failed");
                    "the sizing failed; it has been logged".to_owned()
                }
            })
        })
        .await?;
    Ok(())
}
