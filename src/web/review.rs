//! The Season review page: the replay of `harvest evaluate`, historic and live, as box plots
//! per metric per method (like the paper's Figs. 3–7) with the Kruskal–Wallis result under
//! each.
//!
//! A replay takes seconds, so it runs as a background job ([`crate::jobs::Jobs`]), the CPU
//! work on a blocking thread. The finished review (its charts already drawn) is stored in
//! the database (`db::reviews`) under the data it was computed from — the newest import,
//! the overrides and the date range — so the page answers at once until the data changes,
//! on every server sharing the database. A look at the page
//! (GET) never starts work: it shows the review of its range, else the last one computed
//! with its range, and a "Run the review" button whose POST starts the replay. While the job
//! runs the page shows its progress, followed in place (`job_page`).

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
use crate::charts::{BoxGroup, box_plot_svg};
use crate::db::overview::data_version;
use crate::db::reviews::{self, Kept};
use crate::db::settings;
use crate::db::users::User;
use crate::error::Error;
use crate::i18n::Lang;
use crate::planner::{gap_text, quality};
use crate::planning::{DataMode, Method, Metric, quartiles};
use crate::season::{self, ReplayRequest, SeasonReplay};

/// The metrics of the paper's Figs. 3–7, then each plan's gap to the best possible (issue 28),
/// how to show them: (metric, title, unit, scale).
const SHOWN: [(Metric, &str, &str, f64); 6] = [
    (Metric::ExecutionTimeS, "Execution time", "min", 1.0 / 60.0),
    (Metric::StaffTimeS, "Staff time", "h", 1.0 / 3600.0),
    (
        Metric::UnskilledPct,
        "Pickers unskilled at their fruit",
        "%",
        1.0,
    ),
    (
        Metric::MaxMinEptS,
        "Max − min ept between teams",
        "min",
        1.0 / 60.0,
    ),
    (
        Metric::MeanSpeedEntropy,
        "Mean picking-speed entropy",
        "entropy",
        1.0,
    ),
    (
        Metric::GapToBoundPct,
        "Above the best possible (at most)",
        "%",
        1.0,
    ),
];

/// The review stored under `key`. One that no longer reads (stored by an older layout) is
/// as good as none: the page offers to run it again.
async fn stored(db: &crate::db::Db, key: &str) -> Result<Option<Review>, Error> {
    Ok(reviews::get(db, Kept::Review, key)
        .await?
        .and_then(|json| serde_json::from_str(&json).ok()))
}

/// The review finished last, whatever its range or data.
async fn last_stored(db: &crate::db::Db) -> Result<Option<Review>, Error> {
    Ok(reviews::last(db, Kept::Review)
        .await?
        .and_then(|json| serde_json::from_str(&json).ok()))
}

/// A finished review: one part per data mode, stored as JSON (`db::reviews`).
#[derive(Debug, Serialize, Deserialize)]
struct Review {
    modes: Vec<ModeReview>,
}

/// One mode's replay, ready to show.
#[derive(Debug, Serialize, Deserialize)]
struct ModeReview {
    name: String,
    explanation: String,
    from: NaiveDate,
    to: NaiveDate,
    days: usize,
    skipped: usize,
    metrics: Vec<MetricReview>,
    /// What is known of each method's plans' quality (absent in reviews stored before).
    #[serde(default)]
    quality: Vec<QualityRow>,
    /// `opt`'s quality day by day.
    #[serde(default)]
    opt_days: Vec<(NaiveDate, String)>,
}

/// One method's plans against the best possible over the season.
#[derive(Debug, Serialize, Deserialize)]
struct QualityRow {
    method: String,
    median: String,
    worst: String,
    /// Days proven optimal, of the days planned.
    proven: String,
}

/// One metric: its box plot and its test.
#[derive(Debug, Serialize, Deserialize)]
struct MetricReview {
    title: String,
    chart: Option<String>,
    test: Option<String>,
    sentence: String,
}

fn mode_review(result: &SeasonReplay) -> ModeReview {
    let (name, explanation) = match result.mode {
        DataMode::Historic => (
            "Historic",
            "The model from the whole season; each day the workers who came",
        ),
        DataMode::Live => (
            "Live",
            "Each day the model from the days before it; the workers on that week's list",
        ),
    };
    let methods: Vec<Method> = result.replay.summary.iter().map(|s| s.method).collect();
    let metrics = SHOWN
        .iter()
        .map(|&(metric, title, unit, scale)| {
            let groups: Vec<BoxGroup> = methods
                .iter()
                .map(|&method| BoxGroup {
                    label: method.as_str().to_owned(),
                    values: result
                        .replay
                        .rows
                        .iter()
                        .filter(|r| r.method == method)
                        .map(|r| metric.of(&r.metrics) * scale)
                        .filter(|v| !v.is_nan())
                        .collect(),
                })
                .collect();
            let test = result.replay.tests.iter().find(|t| t.metric == metric);
            MetricReview {
                title: title.to_owned(),
                chart: super::embed_chart(box_plot_svg(&format!("{title} ({name})"), unit, &groups)),
                test: test.map(|t| {
                    format!("Kruskal–Wallis H = {:.1}, df = {}, p = {}", t.h, t.df, p_text(t.p))
                }),
                sentence: match test {
                    Some(t) if t.p < 0.05 => {
                        "The methods differ: a spread this large would arise by chance less than 5 % of the time."
                    }
                    Some(_) => "No significant difference between the methods (p ≥ 0.05).",
                    None => "Too few methods with days to compare.",
                }
                .to_owned(),
            }
        })
        .collect();
    let rows_of = |method: Method| {
        result
            .replay
            .rows
            .iter()
            .filter(move |r| r.method == method)
    };
    let quality_rows = methods
        .iter()
        .map(|&method| {
            let gaps: Vec<f64> = rows_of(method)
                .filter_map(|r| r.metrics.gap_to_bound())
                .collect();
            let proven = rows_of(method)
                .filter(|r| r.search.is_some_and(|s| s.proved_optimal))
                .count();
            let shown = |gap: Option<f64>| gap.map_or_else(|| "—".to_owned(), gap_text);
            QualityRow {
                method: method.as_str().to_uppercase(),
                median: shown(quartiles(&gaps).map(|q| q.median)),
                worst: shown(gaps.iter().copied().reduce(f64::max)),
                proven: if method == Method::Opt {
                    format!("{proven} of {}", rows_of(method).count())
                } else {
                    "—".to_owned()
                },
            }
        })
        .collect();
    let opt_days = rows_of(Method::Opt)
        .map(|r| {
            (
                r.date,
                quality(&r.metrics, r.search.as_ref()).unwrap_or_else(|| "No bound.".to_owned()),
            )
        })
        .collect();
    ModeReview {
        name: name.to_owned(),
        explanation: explanation.to_owned(),
        from: result.from,
        to: result.to,
        days: result.days,
        skipped: result.replay.skipped.len(),
        metrics,
        quality: quality_rows,
        opt_days,
    }
}

fn p_text(p: f64) -> String {
    if p < 0.001 {
        format!("{p:.1e}")
    } else {
        format!("{p:.3}")
    }
}

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/review", get(page).post(run))
}

/// `from` and `to` (ISO dates, both optional), as the query of a GET or the form of a POST.
#[derive(Debug, Default, Deserialize)]
struct RangeQuery {
    #[serde(default)]
    from: String,
    #[serde(default)]
    to: String,
}

#[derive(Template)]
#[template(path = "review.html")]
struct ReviewPage {
    signed_in: Option<User>,
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
    from_text: String,
    to_text: String,
    from_error: Option<String>,
    to_error: Option<String>,
    shown: Shown<Review>,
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

/// The page for `query`'s range: refused (422) when a date is wrong; else with the key the
/// range's review is kept (and its job runs) under.
async fn range_page(
    state: &AppState,
    user: User,
    query: &RangeQuery,
) -> Result<(ReviewPage, Option<Range>), WebError> {
    let from = parse_date(&query.from, "first");
    let mut to = parse_date(&query.to, "last");
    if let (Ok(Some(first)), Ok(Some(last))) = (&from, &to)
        && last < first
    {
        to = Err(format!(
            "the last date must not be before the first ({first})"
        ));
    }
    let page = ReviewPage {
        signed_in: Some(user),
        lang: Lang::english(),
        from_text: query.from.trim().to_owned(),
        to_text: query.to.trim().to_owned(),
        from_error: from.as_ref().err().cloned(),
        to_error: to.as_ref().err().cloned(),
        shown: Shown::Nothing,
    };
    let (Ok(from), Ok(to)) = (from, to) else {
        return Ok((page, None));
    };
    let version = data_version(&state.db).await?;
    // The replay scores the top-up at the stored pay rules: new rules, a new review.
    let pay = settings::pay_rules(&state.db).await?;
    let key = format!(
        "review/{version}/{pay:?}/{}/{}",
        from.map(|d| d.to_string()).unwrap_or_default(),
        to.map(|d| d.to_string()).unwrap_or_default()
    );
    Ok((page, Some(Range { key, from, to })))
}

/// A valid range and the key of its review.
struct Range {
    key: String,
    from: Option<NaiveDate>,
    to: Option<NaiveDate>,
}

/// `GET /review`: only reads — the range's review, its job's progress or failure, else the
/// last review computed and the button that runs this one.
async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<RangeQuery>,
) -> Result<Response, WebError> {
    let (mut page, range) = range_page(&state, user, &query).await?;
    let Some(range) = range else {
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    };
    page.shown = Shown::of(
        &state,
        &range.key,
        "Replaying the season",
        stored(&state.db, &range.key).await?,
        last_stored(&state.db),
    )
    .await?;
    Ok(render(&page)?.into_response())
}

/// `POST /review`: starts the range's replay unless it is computed or running, then shows
/// the page of the range (303), which follows the job.
async fn run(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<RangeQuery>,
) -> Result<Response, WebError> {
    let (page, range) = range_page(&state, user, &form).await?;
    let Some(range) = range else {
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    };
    if reviews::get(&state.db, Kept::Review, &range.key)
        .await?
        .is_none()
    {
        start(&state, range.key, range.from, range.to).await?;
    }
    Ok(Redirect::to(&format!(
        "/review?from={}&to={}",
        super::query_text(&page.from_text),
        super::query_text(&page.to_text)
    ))
    .into_response())
}

/// Starts the replay of both modes over the range as a background job, unless it is
/// queued or running already.
async fn start(
    state: &AppState,
    key: String,
    from: Option<NaiveDate>,
    to: Option<NaiveDate>,
) -> Result<(), WebError> {
    let db = state.db.clone();
    // A safety cap only: the evaluations end each day's search, so the review is the same
    // whatever the load.
    let opt_budget = std::time::Duration::from_millis(crate::planning::REPLAY_BUDGET_MS);
    let job_key = key.clone();
    state
        .jobs
        .start(job_key, move |progress| async move {
            let run = async {
                let request = |mode| ReplayRequest {
                    mode,
                    methods: Method::ALL.to_vec(),
                    from,
                    to,
                    seed: 0,
                    opt_budget: Some(opt_budget),
                };
                let historic = season::load(&db, &request(DataMode::Historic)).await?;
                let live = season::load(&db, &request(DataMode::Live)).await?;
                progress.set_total(historic.steps() + live.steps());
                let review = tokio::task::spawn_blocking(move || {
                    let step = || progress.step();
                    let replays = [historic.run(&step)?, live.run(&step)?];
                    Ok::<_, Error>(Review {
                        modes: replays.iter().map(mode_review).collect(),
                    })
                })
                .await
                .map_err(|e| Error::Invalid(format!("the replay stopped: {e}")))??;
                let json = serde_json::to_string(&review)
                    .map_err(|e| Error::Invalid(format!("the review as JSON: {e}")))?;
                reviews::store(&db, Kept::Review, &key, &json, crate::db::now().unix_s()).await?;
                Ok::<_, Error>(())
            };
            run.await.map_err(|e| match e {
                Error::Invalid(message) => message,
                other => {
                    tracing::error!(error = %other, "season review failed");
                    "the replay failed; it has been logged".to_owned()
                }
            })
        })
        .await?;
    Ok(())
}
