//! The Workers pages: a table of every worker's speed and level per fruit (sortable and
//! filterable by links and a GET form, no JavaScript), a worker's page with their speed per
//! picking day as a chart, and the manager's level override per fruit. `GET /api/v1/workers`
//! answers the table as JSON.
//!
//! The pages read the stored model (`worker_skills`), never refit it; an override is stored
//! and the model rebuilt at once, so the next page shows it (and later rebuilds keep it).

use std::cmp::Ordering;

use askama::Template;
use axum::extract::{Form, Path, Query, State};
use axum::http::StatusCode;
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use importers::Fruit;
use serde::{Deserialize, Serialize};

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use super::{AppState, embed_chart, render};
use crate::charts::{SpeedSeries, speed_days_svg};
use crate::db::picking_days::worker_picking_days;
use crate::db::users::User;
use crate::db::worker_model::{self, StoredWorker, highest_level};
use crate::error::Error;
use crate::i18n::Lang;
use crate::workforce::{UNKNOWN_LEVEL, WorkerFruitDetail};

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/workers", get(list_page))
        .route("/workers/{id}", get(worker_page))
        .route("/workers/{id}/levels", post(set_level))
        .route("/api/v1/workers", get(list_json))
}

/// One worker at one fruit, as the table shows it.
#[derive(Clone, Debug, Serialize)]
struct FruitCell {
    fruit: Fruit,
    /// −1 when there is no data.
    level: i8,
    /// The modelled speed, only when the level is known.
    speed_g_per_s: Option<f64>,
    measured_speed_g_per_s: Option<f64>,
    overridden: bool,
}

impl FruitCell {
    fn new(fruit: Fruit, detail: Option<&WorkerFruitDetail>) -> FruitCell {
        let level = detail.map_or(UNKNOWN_LEVEL, |d| d.level);
        FruitCell {
            fruit,
            level,
            speed_g_per_s: detail
                .filter(|_| level > UNKNOWN_LEVEL)
                .map(|d| d.speed_g_per_s),
            measured_speed_g_per_s: detail.and_then(|d| d.measured_speed_g_per_s),
            overridden: detail.is_some_and(|d| d.overridden),
        }
    }

    fn level_text(&self) -> String {
        known_level(self.level).map_or_else(|| "—".to_owned(), |l| l.to_string())
    }

    fn speed_text(&self) -> String {
        self.speed_g_per_s
            .map_or_else(|| "—".to_owned(), |s| format!("{s:.2}"))
    }
}

fn known_level(level: i8) -> Option<i8> {
    (level > UNKNOWN_LEVEL).then_some(level)
}

/// One row of the table.
#[derive(Clone, Debug, Serialize)]
struct WorkerRow {
    id: String,
    name: Option<String>,
    active: bool,
    /// One cell per fruit, in [`Fruit::ALL`] order.
    fruits: Vec<FruitCell>,
}

/// Joins the stored workers with the stored model (both sorted by worker).
fn rows(workers: Vec<StoredWorker>, details: &[WorkerFruitDetail]) -> Vec<WorkerRow> {
    workers
        .into_iter()
        .map(|worker| {
            let start = details.partition_point(|d| d.worker_id < worker.id);
            let mine: Vec<&WorkerFruitDetail> = details[start..]
                .iter()
                .take_while(|d| d.worker_id == worker.id)
                .collect();
            WorkerRow {
                fruits: Fruit::ALL
                    .iter()
                    .map(|&fruit| {
                        FruitCell::new(fruit, mine.iter().copied().find(|d| d.fruit == fruit))
                    })
                    .collect(),
                id: worker.id,
                name: worker.name,
                active: worker.active,
            }
        })
        .collect()
}

/// A column to sort by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SortKey {
    Id,
    Name,
    Speed(Fruit),
    Level(Fruit),
}

impl SortKey {
    fn parse(text: &str) -> Option<SortKey> {
        match text {
            "" | "id" => Some(SortKey::Id),
            "name" => Some(SortKey::Name),
            _ => {
                let (fruit, what) = text.rsplit_once('_')?;
                let fruit = Fruit::ALL.into_iter().find(|f| f.as_str() == fruit)?;
                match what {
                    "speed" => Some(SortKey::Speed(fruit)),
                    "level" => Some(SortKey::Level(fruit)),
                    _ => None,
                }
            }
        }
    }

    fn as_string(self) -> String {
        match self {
            SortKey::Id => "id".into(),
            SortKey::Name => "name".into(),
            SortKey::Speed(fruit) => format!("{fruit}_speed"),
            SortKey::Level(fruit) => format!("{fruit}_level"),
        }
    }

    /// Compares two rows by this column; a missing value sorts after every known one,
    /// whichever the direction.
    fn compare(self, a: &WorkerRow, b: &WorkerRow, descending: bool) -> Ordering {
        fn known<T>(
            a: Option<T>,
            b: Option<T>,
            cmp: impl Fn(T, T) -> Ordering,
            descending: bool,
        ) -> Ordering {
            match (a, b) {
                (Some(a), Some(b)) if descending => cmp(b, a),
                (Some(a), Some(b)) => cmp(a, b),
                (Some(_), None) => Ordering::Less,
                (None, Some(_)) => Ordering::Greater,
                (None, None) => Ordering::Equal,
            }
        }
        let by_key = match self {
            SortKey::Id => known(Some(&a.id), Some(&b.id), Ord::cmp, descending),
            SortKey::Name => known(a.name.as_ref(), b.name.as_ref(), Ord::cmp, descending),
            SortKey::Speed(fruit) => known(
                a.fruits[fruit.index()].speed_g_per_s,
                b.fruits[fruit.index()].speed_g_per_s,
                |a: f64, b: f64| a.total_cmp(&b),
                descending,
            ),
            SortKey::Level(fruit) => known(
                known_level(a.fruits[fruit.index()].level),
                known_level(b.fruits[fruit.index()].level),
                |a: i8, b: i8| a.cmp(&b),
                descending,
            ),
        };
        by_key.then_with(|| a.id.cmp(&b.id))
    }
}

/// The table's query: `?q=&fruit=&min_level=&sort=&dir=`.
#[derive(Clone, Debug, Default, Deserialize)]
struct TableQuery {
    #[serde(default)]
    q: String,
    #[serde(default)]
    fruit: String,
    #[serde(default)]
    min_level: String,
    #[serde(default)]
    sort: String,
    #[serde(default)]
    dir: String,
}

/// The query, parsed; each bad value has a message for its field.
#[derive(Debug, Default)]
struct Filter {
    q: String,
    fruit: Option<Fruit>,
    min_level: Option<i8>,
    sort: Option<SortKey>,
    descending: bool,
    fruit_error: Option<String>,
    min_level_error: Option<String>,
    sort_error: Option<String>,
}

impl Filter {
    fn parse(query: &TableQuery) -> Filter {
        let mut filter = Filter {
            q: query.q.trim().to_owned(),
            descending: query.dir == "desc",
            ..Filter::default()
        };
        let fruit = query.fruit.trim();
        if !fruit.is_empty() {
            filter.fruit = Fruit::parse(fruit);
            if filter.fruit.is_none() {
                filter.fruit_error = Some(format!(
                    "'{fruit}' is not a fruit: strawberry, raspberry, blackberry or cherry"
                ));
            }
        }
        let min_level = query.min_level.trim();
        if !min_level.is_empty() {
            filter.min_level = min_level
                .parse::<i8>()
                .ok()
                .filter(|l| (0..=highest_level()).contains(l));
            if filter.min_level.is_none() {
                filter.min_level_error = Some(format!(
                    "the minimum level must be a whole number from 0 to {}",
                    highest_level()
                ));
            }
        }
        filter.sort = SortKey::parse(query.sort.trim());
        if filter.sort.is_none() {
            filter.sort_error = Some(format!("'{}' is not a column to sort by", query.sort));
        }
        filter
    }

    fn has_errors(&self) -> bool {
        self.fruit_error.is_some() || self.min_level_error.is_some() || self.sort_error.is_some()
    }

    fn first_error(&self) -> Option<&String> {
        self.fruit_error
            .as_ref()
            .or(self.min_level_error.as_ref())
            .or(self.sort_error.as_ref())
    }

    fn keeps(&self, row: &WorkerRow) -> bool {
        let q = self.q.to_lowercase();
        let matches_text = q.is_empty()
            || row.id.to_lowercase().contains(&q)
            || row
                .name
                .as_ref()
                .is_some_and(|n| n.to_lowercase().contains(&q));
        let at_least = self.min_level.unwrap_or(0);
        let matches_level = match (self.fruit, self.min_level) {
            (Some(fruit), _) => row.fruits[fruit.index()].level >= at_least,
            (None, Some(_)) => row.fruits.iter().any(|c| c.level >= at_least),
            (None, None) => true,
        };
        matches_text && matches_level
    }

    /// The rows it keeps, in its order.
    fn apply(&self, rows: Vec<WorkerRow>) -> Vec<WorkerRow> {
        let mut kept: Vec<WorkerRow> = rows.into_iter().filter(|r| self.keeps(r)).collect();
        let key = self.sort.unwrap_or(SortKey::Id);
        kept.sort_by(|a, b| key.compare(a, b, self.descending));
        kept
    }
}

/// A column header's sort link.
struct Column {
    label: String,
    key: String,
    /// The direction its link asks for.
    dir: &'static str,
    /// `ascending`/`descending` for the column sorted by, else `none` (aria-sort).
    aria_sort: &'static str,
}

#[derive(Template)]
#[template(path = "workers.html")]
struct WorkersPage {
    signed_in: Option<User>,
    /// English: the manager's pages stay English (their messages: `locales/en/workers.ftl`).
    lang: Lang,
    filter: Filter,
    fruit_text: String,
    min_level_text: String,
    columns: Vec<Column>,
    rows: Vec<WorkerRow>,
    total: usize,
    fruits: [Fruit; 4],
}

impl WorkersPage {
    fn new(user: User, filter: Filter, query: &TableQuery, rows: Vec<WorkerRow>) -> WorkersPage {
        let sorted = filter.sort.unwrap_or(SortKey::Id);
        let mut keys = vec![
            (SortKey::Id, "ID".to_owned()),
            (SortKey::Name, "Name".to_owned()),
        ];
        for fruit in Fruit::ALL {
            let name = capitalised(fruit);
            keys.push((SortKey::Speed(fruit), format!("{name} g/s")));
            keys.push((SortKey::Level(fruit), format!("{name} level")));
        }
        let columns = keys
            .into_iter()
            .map(|(key, label)| {
                let current = key == sorted;
                Column {
                    label,
                    key: key.as_string(),
                    dir: if current && !filter.descending {
                        "desc"
                    } else {
                        "asc"
                    },
                    aria_sort: match (current, filter.descending) {
                        (false, _) => "none",
                        (true, false) => "ascending",
                        (true, true) => "descending",
                    },
                }
            })
            .collect();
        let total = rows.len();
        let rows = filter.apply(rows);
        WorkersPage {
            signed_in: Some(user),
            lang: Lang::english(),
            fruit_text: query.fruit.clone(),
            min_level_text: query.min_level.clone(),
            filter,
            columns,
            rows,
            total,
            fruits: Fruit::ALL,
        }
    }

    fn levels(&self) -> Vec<String> {
        (0..=highest_level()).map(|l| l.to_string()).collect()
    }
}

fn capitalised(fruit: Fruit) -> String {
    let name = fruit.as_str();
    name[..1].to_uppercase() + &name[1..]
}

async fn all_rows(state: &AppState) -> Result<Vec<WorkerRow>, Error> {
    let workers = worker_model::stored_workers(&state.db, None).await?;
    let details = worker_model::stored_details(&state.db, None).await?;
    Ok(rows(workers, &details))
}

async fn list_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<TableQuery>,
) -> Result<Response, WebError> {
    let filter = Filter::parse(&query);
    let status = if filter.has_errors() {
        StatusCode::UNPROCESSABLE_ENTITY
    } else {
        StatusCode::OK
    };
    let page = WorkersPage::new(user, filter, &query, all_rows(&state).await?);
    Ok((status, render(&page)?).into_response())
}

async fn list_json(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Query(query): Query<TableQuery>,
) -> Result<Json<Vec<WorkerRow>>, ApiError> {
    let filter = Filter::parse(&query);
    if let Some(error) = filter.first_error() {
        return Err(WebError::App(Error::Invalid(error.clone())).into());
    }
    Ok(Json(filter.apply(all_rows(&state).await?)))
}

/// The override form's error, beside the level of its fruit.
struct LevelError {
    fruit: Fruit,
    message: String,
    /// What was sent, to show it back.
    sent: String,
}

#[derive(Template)]
#[template(path = "worker.html")]
struct WorkerPage {
    signed_in: Option<User>,
    /// English: the manager's pages stay English (their messages: `locales/en/workers.ftl`).
    lang: Lang,
    worker: StoredWorker,
    cells: Vec<FruitCell>,
    chart: Option<String>,
    level_error: Option<LevelError>,
    levels: Vec<String>,
    /// Their pay per period this season (or why it cannot be worked out).
    pay: Result<crate::payroll::Payroll, String>,
}

impl WorkerPage {
    fn error_for(&self, fruit: &Fruit) -> Option<&str> {
        self.level_error
            .as_ref()
            .filter(|e| e.fruit == *fruit)
            .map(|e| e.message.as_str())
    }

    /// Whether the option `value` (a level, or `model`) is the one to show selected: what was
    /// sent when it was refused, else the override in force.
    fn selected(&self, cell: &FruitCell, value: &str) -> bool {
        if let Some(error) = self.level_error.as_ref().filter(|e| e.fruit == cell.fruit) {
            return error.sent == value;
        }
        if cell.overridden {
            cell.level.to_string() == value
        } else {
            value == "model"
        }
    }

    fn fruit_name(&self, fruit: &Fruit) -> String {
        capitalised(*fruit)
    }
}

async fn worker_page_for(
    state: &AppState,
    user: User,
    worker_id: &str,
    level_error: Option<LevelError>,
) -> Result<WorkerPage, WebError> {
    let worker = worker_model::stored_workers(&state.db, Some(worker_id))
        .await?
        .pop()
        .ok_or(WebError::NotFound)?;
    let details = worker_model::stored_details(&state.db, Some(worker_id)).await?;
    let cells: Vec<FruitCell> = Fruit::ALL
        .iter()
        .map(|&fruit| FruitCell::new(fruit, details.iter().find(|d| d.fruit == fruit)))
        .collect();
    let days = worker_picking_days(&state.db, worker_id).await?;
    let series: Vec<SpeedSeries> = Fruit::ALL
        .iter()
        .filter_map(|&fruit| {
            let points: Vec<_> = days
                .iter()
                .filter(|d| d.fruit == fruit)
                .filter_map(|d| Some((d.date, d.speed_g_per_s()?)))
                .collect();
            let detail = details.iter().find(|d| d.fruit == fruit)?;
            (!points.is_empty()).then(|| SpeedSeries {
                name: fruit.as_str().to_owned(),
                days: points,
                modelled_g_per_s: detail.speed_g_per_s,
            })
        })
        .collect();
    let chart = (!series.is_empty())
        .then(|| embed_chart(speed_days_svg(&series)))
        .flatten();
    let pay = match pay_history(state, worker_id).await {
        Ok(payroll) => Ok(payroll),
        Err(crate::error::Error::Invalid(message)) => Err(message),
        Err(other) => return Err(other.into()),
    };
    Ok(WorkerPage {
        signed_in: Some(user),
        lang: Lang::english(),
        worker,
        cells,
        chart,
        pay,
        level_error,
        levels: (0..=highest_level()).map(|l| l.to_string()).collect(),
    })
}

/// `worker_id`'s pay per period of the farm's rules, this season (the latest year with scans)
/// up to its last day.
async fn pay_history(
    state: &AppState,
    worker_id: &str,
) -> crate::error::Result<crate::payroll::Payroll> {
    use chrono::Datelike;
    let db = &state.db;
    let last = crate::db::pay::last_picking_date(db)
        .await?
        .unwrap_or_else(|| chrono::Local::now().date_naive());
    let first = chrono::NaiveDate::from_ymd_opt(last.year(), 1, 1).unwrap_or(last);
    let rules = crate::db::settings::pay_rules(db).await?;
    crate::payroll::load(db, first, last, &rules, Some(worker_id)).await
}

async fn worker_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(worker_id): Path<String>,
) -> Result<Html<String>, WebError> {
    let page = worker_page_for(&state, user, &worker_id, None).await?;
    Ok(render(&page)?)
}

/// The override form: a fruit and a level (`model` or empty to clear the override).
#[derive(Debug, Deserialize)]
struct LevelForm {
    #[serde(default)]
    fruit: String,
    #[serde(default)]
    level: String,
}

async fn set_level(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(worker_id): Path<String>,
    Form(form): Form<LevelForm>,
) -> Result<Response, WebError> {
    let fruit = Fruit::parse(&form.fruit)
        .ok_or_else(|| WebError::App(Error::Invalid(format!("'{}' is not a fruit", form.fruit))))?;
    let sent = form.level.trim();
    let level = match sent {
        "" | "model" => Ok(None),
        text => text
            .parse::<i8>()
            .ok()
            .filter(|l| (0..=highest_level()).contains(l))
            .map(Some)
            .ok_or_else(|| {
                format!(
                    "Choose a level from 0 to {}, or “model decides”; '{text}' is not one.",
                    highest_level()
                )
            }),
    };
    match level {
        Ok(level) => {
            if worker_model::stored_workers(&state.db, Some(&worker_id))
                .await?
                .is_empty()
            {
                return Err(WebError::NotFound);
            }
            worker_model::change_override(&state.db, &worker_id, fruit, level, &user.login).await?;
            let target = format!("/workers/{}#levels", percent_path(&worker_id));
            Ok(Redirect::to(&target).into_response())
        }
        Err(message) => {
            let error = LevelError {
                fruit,
                message,
                sent: sent.to_owned(),
            };
            let page = worker_page_for(&state, user, &worker_id, Some(error)).await?;
            Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response())
        }
    }
}

/// Percent-encodes a worker id for a path segment.
fn percent_path(segment: &str) -> String {
    segment
        .bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'_' | b'.' | b'~' => {
                char::from(b).to_string()
            }
            _ => format!("%{b:02X}"),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(id: &str, strawberry: i8, speed: Option<f64>) -> WorkerRow {
        WorkerRow {
            id: id.into(),
            name: None,
            active: true,
            fruits: Fruit::ALL
                .iter()
                .map(|&fruit| FruitCell {
                    fruit,
                    level: if fruit == Fruit::Strawberry {
                        strawberry
                    } else {
                        -1
                    },
                    speed_g_per_s: if fruit == Fruit::Strawberry {
                        speed
                    } else {
                        None
                    },
                    measured_speed_g_per_s: None,
                    overridden: false,
                })
                .collect(),
        }
    }

    #[test]
    fn workers_without_data_sort_last_in_both_directions() {
        let rows = vec![
            row("a", -1, None),
            row("b", 2, Some(3.0)),
            row("c", 4, Some(5.0)),
        ];
        for (dir, expected) in [("asc", ["b", "c", "a"]), ("desc", ["c", "b", "a"])] {
            let filter = Filter::parse(&TableQuery {
                sort: "strawberry_speed".into(),
                dir: dir.into(),
                ..TableQuery::default()
            });
            let ids: Vec<String> = filter
                .apply(rows.clone())
                .into_iter()
                .map(|r| r.id)
                .collect();
            assert_eq!(ids, expected, "{dir}");
        }
    }

    #[test]
    fn a_bad_filter_value_is_reported_for_its_field() {
        let filter = Filter::parse(&TableQuery {
            fruit: "kiwi".into(),
            min_level: "9".into(),
            sort: "height".into(),
            ..TableQuery::default()
        });
        assert!(
            filter
                .fruit_error
                .as_deref()
                .is_some_and(|e| e.contains("kiwi"))
        );
        assert!(filter.min_level_error.is_some() && filter.sort_error.is_some());
        assert_eq!(percent_path("a b/c"), "a%20b%2Fc");
    }
}
