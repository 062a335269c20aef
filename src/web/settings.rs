//! The Settings page (managers only): the farm's dated pay rules — the minimum wage and each
//! fruit's piece rate from the date each applies (added, replaced and removed, every change
//! audited) —, how pay periods run and what the top-up is assessed over, when picking starts,
//! and whether each piece rate is fair: what the average worker earns by it an hour, from the
//! worker model's speeds, against the farm's multiple of the minimum; a rate can be checked
//! (what it would have paid over the season so far) before it is added.
//!
//! `GET /settings` shows them; `POST /settings` stores the working day and pay period;
//! `POST /settings/minimum-wage` and `/settings/piece-rates` add a dated row (`action=check`
//! only checks a piece rate), and their `/remove` routes remove one. The transport costs
//! (issue 27: a runner's wage, a robot's cost an hour and a day, the farm's picked-by time)
//! are dated the same way (`/settings/transport-costs`, `…/remove`), and each field may have
//! its own picked-by time (`/settings/field-picked-by`).

use askama::Template;
use axum::Router;
use axum::extract::{Form, Query, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use chrono::{Datelike, NaiveDate, Weekday};
use importers::Fruit;
use serde::Deserialize;

use super::auth::Manager;
use super::error::WebError;
use super::{AppState, render};
use crate::db::settings::{self, PaySettings};
use crate::db::transport_costs;
use crate::db::users::User;
use crate::db::{pay as pay_db, worker_model};
use crate::error::Error;
use crate::format::hours;
use crate::i18n::Lang;
use crate::pay::{Assessment, PayPeriod, PayRules, Pence, PieceRate, PieceUnit, weekday_name};
use crate::team::costs::TransportCostRule;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/settings", get(show).post(save))
        .route("/settings/minimum-wage", post(add_wage))
        .route("/settings/minimum-wage/remove", post(remove_wage))
        .route("/settings/piece-rates", post(add_rate))
        .route("/settings/piece-rates/remove", post(remove_rate))
        .route("/settings/transport-costs", post(add_costs))
        .route("/settings/transport-costs/remove", post(remove_costs))
        .route("/settings/field-picked-by", post(set_field_picked_by))
}

/// One input of a form: its name, label, the text shown in it and its problem.
struct Input {
    name: &'static str,
    label: String,
    value: String,
    error: Option<String>,
}

impl Input {
    fn new(name: &'static str, label: &str, value: String) -> Input {
        Input {
            name,
            label: label.to_owned(),
            value,
            error: None,
        }
    }

    /// This input showing `value` with its problem, if `parsed` has one.
    fn sent<T>(mut self, value: &str, parsed: &Result<T, String>) -> Input {
        self.value = value.trim().to_owned();
        self.error = parsed.as_ref().err().cloned();
        self
    }
}

/// One choice of a menu.
struct Choice {
    value: String,
    label: String,
    selected: bool,
}

fn menu(choices: impl IntoIterator<Item = (String, String)>, selected: &str) -> Vec<Choice> {
    choices
        .into_iter()
        .map(|(value, label)| Choice {
            selected: value == selected,
            value,
            label,
        })
        .collect()
}

/// A dated row of the minimum-wage table.
struct WageRow {
    from: NaiveDate,
    pounds: Pence,
    in_force: bool,
}

/// A dated row of the transport costs, as shown.
struct CostRow {
    from: NaiveDate,
    runner: String,
    robot_per_h: Pence,
    robot_per_day: Pence,
    picked_by: String,
    in_force: bool,
}

/// A field and its own picked-by time (`H:MM`, empty: the farm's).
struct FieldRow {
    field_id: String,
    name: Option<String>,
    picked_by: String,
}

/// A dated piece rate.
struct RateRow {
    from: NaiveDate,
    fruit: Fruit,
    rate: PieceRate,
    in_force: bool,
}

/// Whether a fruit's rate is fair: the average worker's earnings by it an hour against the
/// farm's multiple of the minimum.
struct Fairness {
    fruit: Fruit,
    rate: String,
    /// The mean measured speed, g/s, and of how many workers.
    speed_g_per_s: f64,
    workers: usize,
    earns: Pence,
    target: Pence,
    fair: bool,
}

/// A checked piece rate: what it gives, against the rate in force.
struct Checked {
    fruit: Fruit,
    rate: PieceRate,
    from: NaiveDate,
    fairness: Option<Fairness>,
    /// The season so far: kilograms and trays, piece pay at the rate in force and at this one.
    kg: f64,
    trays: u64,
    paid: Pence,
    would_pay: Pence,
}

#[derive(Template)]
#[template(path = "settings.html")]
struct SettingsPage {
    signed_in: Option<User>,
    /// English: the manager's pages stay English (their messages: `locales/en/settings.ftl`).
    lang: Lang,
    saved: bool,
    start: Input,
    move_minutes: Input,
    periods: Vec<Choice>,
    week_starts: Vec<Choice>,
    assessments: Vec<Choice>,
    fair_pct: Input,
    /// The day the "in force" marks and the fairness are of.
    today: NaiveDate,
    wages: Vec<WageRow>,
    wage_from: Input,
    wage_pounds: Input,
    rates: Vec<RateRow>,
    rate_from: Input,
    rate_fruits: Vec<Choice>,
    rate_pounds: Input,
    rate_units: Vec<Choice>,
    rate_punnets: Input,
    fairness: Vec<Fairness>,
    checked: Option<Checked>,
    costs: Vec<CostRow>,
    cost_from: Input,
    cost_runner: Input,
    cost_robot_h: Input,
    cost_robot_day: Input,
    cost_picked_by: Input,
    fields: Vec<FieldRow>,
    /// The field whose picked-by time was sent and refused, with why.
    field_problem: Option<(String, String)>,
    /// The problem of a form that is not one input's.
    problem: Option<String>,
}

const PERIODS: [(&str, &str); 2] = [("week", "A week"), ("day", "A day")];
const ASSESSMENTS: [(&str, &str); 3] = [
    ("spell", "each clock record (spell)"),
    ("day", "each day"),
    ("period", "the whole pay period"),
];
const UNITS: [(&str, &str); 3] = [
    ("kg", "per kg"),
    ("tray", "per tray"),
    ("punnet", "per punnet"),
];

fn choices(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter()
        .map(|&(v, l)| (v.to_owned(), l.to_owned()))
        .collect()
}

fn weekdays() -> Vec<(String, String)> {
    (0..7u8)
        .map(|n| {
            let day = Weekday::try_from(n).expect("0–6 are weekdays");
            (n.to_string(), weekday_name(day).to_owned())
        })
        .collect()
}

fn fruits() -> Vec<(String, String)> {
    Fruit::ALL
        .iter()
        .map(|f| (f.as_str().to_owned(), f.as_str().to_owned()))
        .collect()
}

/// The page at the stored rules, every form empty or showing the stored values.
async fn page(state: &AppState, user: User, saved: bool) -> Result<SettingsPage, WebError> {
    let db = &state.db;
    let rules = settings::pay_rules(db).await?;
    let today = pay_db::last_picking_date(db)
        .await?
        .unwrap_or_else(|| chrono::Local::now().date_naive());
    let (period, first) = match rules.period {
        PayPeriod::Day => ("day", Weekday::Mon),
        PayPeriod::Week(first) => ("week", first),
    };
    let wage_in_force = rules
        .minimum_wage
        .iter()
        .rev()
        .find(|(f, _)| *f <= today)
        .map(|&(f, _)| f);
    let wages = rules
        .minimum_wage
        .iter()
        .map(|&(from, pence)| WageRow {
            from,
            pounds: Pence(pence),
            in_force: wage_in_force == Some(from),
        })
        .collect();
    let rate_in_force = |fruit: Fruit| {
        rules
            .piece_rates
            .iter()
            .rev()
            .find(|(f, r, _)| *r == fruit && *f <= today)
            .map(|&(f, _, _)| f)
    };
    let rates = rules
        .piece_rates
        .iter()
        .map(|&(from, fruit, rate)| RateRow {
            from,
            fruit,
            rate,
            in_force: rate_in_force(fruit) == Some(from),
        })
        .collect();
    let cost_rules = transport_costs::rules(db).await?;
    let costs_in_force = transport_costs::rule_on(&cost_rules, today).map(|r| r.from);
    let costs = cost_rules
        .iter()
        .map(|rule| CostRow {
            from: rule.from,
            runner: rule
                .runner_pence_per_h
                .map_or("the minimum wage".to_owned(), |p| format!("£{}", Pence(p))),
            robot_per_h: Pence(rule.robot_pence_per_h),
            robot_per_day: Pence(rule.robot_pence_per_day),
            picked_by: rule
                .picked_by_s
                .map_or("—".to_owned(), |s| hours(f64::from(s))),
            in_force: costs_in_force == Some(rule.from),
        })
        .collect();
    let speeds = measured_speeds(state).await?;
    let mut fairness = Vec::new();
    for fruit in Fruit::ALL {
        if let Some(rate) = rules.piece_rate_on(today, fruit) {
            fairness.extend(fairness_of(state, &rules, &speeds, today, fruit, rate).await?);
        }
    }
    Ok(SettingsPage {
        signed_in: Some(user),
        lang: Lang::english(),
        saved,
        start: Input::new(
            "picking_start",
            "Picking starts at (hours:minutes)",
            hours(f64::from(settings::picking_start_s(db).await?)),
        ),
        move_minutes: Input::new(
            "move_minutes",
            "A move between fields loses (minutes)",
            settings::move_minutes(db).await?.to_string(),
        ),
        periods: menu(choices(&PERIODS), period),
        week_starts: menu(weekdays(), &first.num_days_from_monday().to_string()),
        assessments: menu(choices(&ASSESSMENTS), rules.assessment.as_str()),
        fair_pct: Input::new(
            "fair_pct",
            "A fair piece rate gives the average worker (% of the minimum an hour)",
            rules.fair_pct.to_string(),
        ),
        today,
        wages,
        wage_from: Input::new("from", "From", String::new()),
        wage_pounds: Input::new("pounds", "£ per hour", String::new()),
        rates,
        rate_from: Input::new("from", "From", String::new()),
        rate_fruits: menu(fruits(), ""),
        rate_pounds: Input::new("pounds", "£ a unit", String::new()),
        rate_units: menu(choices(&UNITS), "kg"),
        rate_punnets: Input::new("punnets", "Punnets a tray (per punnet only)", String::new()),
        fairness,
        checked: None,
        costs,
        cost_from: Input::new("from", "From", String::new()),
        cost_runner: Input::new(
            "runner",
            "A runner £ an hour (empty: the minimum wage)",
            String::new(),
        ),
        cost_robot_h: Input::new("robot_per_h", "A robot £ an hour in use", String::new()),
        cost_robot_day: Input::new("robot_per_day", "A robot £ a day hired", String::new()),
        cost_picked_by: Input::new(
            "picked_by",
            "Picked by (hours:minutes; empty: no deadline)",
            String::new(),
        ),
        fields: transport_costs::fields(db)
            .await?
            .into_iter()
            .map(|f| FieldRow {
                picked_by: f.picked_by_s.map_or(String::new(), |s| hours(f64::from(s))),
                field_id: f.field_id,
                name: f.name,
            })
            .collect(),
        field_problem: None,
        problem: None,
    })
}

/// Every measured speed of the worker model, g/s, by fruit.
async fn measured_speeds(state: &AppState) -> Result<Vec<(Fruit, f64)>, WebError> {
    Ok(worker_model::stored_details(&state.db, None)
        .await?
        .into_iter()
        .filter_map(|d| Some((d.fruit, d.measured_speed_g_per_s?)))
        .collect())
}

/// What `rate` of `fruit` gives the average worker an hour on `date` (the mean of the
/// worker model's measured `speeds` at the fruit), against the rules' fair percentage of the
/// minimum then; `None` when nobody has a measured speed at the fruit.
async fn fairness_of(
    state: &AppState,
    rules: &PayRules,
    speeds: &[(Fruit, f64)],
    date: NaiveDate,
    fruit: Fruit,
    rate: PieceRate,
) -> Result<Option<Fairness>, WebError> {
    let speeds: Vec<f64> = speeds
        .iter()
        .filter(|(f, _)| *f == fruit)
        .map(|&(_, speed)| speed)
        .collect();
    let Some(minimum) = rules.minimum_on(date) else {
        return Ok(None);
    };
    if speeds.is_empty() {
        return Ok(None);
    }
    let speed = speeds.iter().sum::<f64>() / speeds.len() as f64;
    let tray_g = settings::mean_tray_g(&state.db, fruit).await?;
    let earns = Pence(rate.pence_per_h(speed, tray_g).round() as i64);
    let target = Pence((minimum * i64::from(rules.fair_pct) + 50) / 100);
    Ok(Some(Fairness {
        fruit,
        rate: rate.to_string(),
        speed_g_per_s: speed,
        workers: speeds.len(),
        earns,
        target,
        fair: earns >= target,
    }))
}

#[derive(Debug, Deserialize)]
struct Shown {
    #[serde(default)]
    saved: String,
}

async fn show(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(shown): Query<Shown>,
) -> Result<Response, WebError> {
    Ok(render(&page(&state, user, shown.saved == "1").await?)?.into_response())
}

/// Reads `H:MM` or `HH:MM` (hours below 24): seconds.
pub(super) fn hours_minutes(text: &str) -> Option<u32> {
    let (h, m) = text.trim().split_once(':')?;
    let digits = |part: &str, most: usize| {
        (1..=most).contains(&part.len()) && part.bytes().all(|b| b.is_ascii_digit())
    };
    if !digits(h, 2) || m.len() != 2 || !digits(m, 2) {
        return None;
    }
    let (h, m): (u32, u32) = (h.parse().ok()?, m.parse().ok()?);
    (h < 24 && m < 60).then_some(h * 3600 + m * 60)
}

/// Reads a time of day as `H:MM` or `HH:MM` (24-hour): seconds after midnight.
fn time_of_day(text: &str) -> Result<u32, String> {
    hours_minutes(text).ok_or_else(|| {
        format!(
            "'{}' is not a time of day: write it as hours:minutes, e.g. 6:00",
            text.trim()
        )
    })
}

/// Reads pounds as whole pence: a number with at most two decimals, more than zero when
/// `positive`, else zero or more.
fn pence(text: &str, positive: bool) -> Result<i64, String> {
    let text = text.trim().trim_start_matches('£');
    let bad = || format!("'{text}' is not an amount of pounds, e.g. 12.21");
    let (whole, cents) = text.split_once('.').unwrap_or((text, ""));
    let digits = |part: &str| part.bytes().all(|b| b.is_ascii_digit());
    if whole.is_empty() && cents.is_empty()
        || !digits(whole)
        || !digits(cents)
        || cents.len() > 2
        || whole.len() > 4
    {
        return Err(bad());
    }
    let whole: i64 = if whole.is_empty() {
        0
    } else {
        whole.parse().map_err(|_| bad())?
    };
    let cents: i64 = format!("{cents:0<2}").parse().map_err(|_| bad())?;
    let pence = whole * 100 + cents;
    match (positive, pence) {
        (true, 0) => Err("The minimum wage must be more than £0 per hour.".into()),
        _ => Ok(pence),
    }
}

fn date(text: &str) -> Result<NaiveDate, String> {
    let text = text.trim();
    NaiveDate::parse_from_str(text, "%Y-%m-%d")
        .ok()
        .filter(|d| (2000..=2100).contains(&d.year()))
        .ok_or_else(|| format!("'{text}' is not a date from 2000 to 2100 (YYYY-MM-DD)"))
}

/// The working day and pay period as sent.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct SettingsForm {
    picking_start: String,
    /// `None` from a form without the field: the stored value stays.
    move_minutes: Option<String>,
    period: String,
    week_starts: String,
    assess: String,
    fair_pct: String,
}

fn unprocessable(page: &SettingsPage) -> Result<Response, WebError> {
    Ok((StatusCode::UNPROCESSABLE_ENTITY, render(page)?).into_response())
}

async fn save(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<SettingsForm>,
) -> Result<Response, WebError> {
    let start = time_of_day(&form.picking_start);
    let move_minutes = match form.move_minutes.as_deref() {
        None => Ok(settings::move_minutes(&state.db).await?),
        Some(text) => text
            .trim()
            .parse::<u32>()
            .ok()
            .filter(|m| *m <= settings::MOST_MOVE_MINUTES)
            .ok_or_else(|| {
                format!(
                    "Whole minutes from 0 to {}, e.g. 15.",
                    settings::MOST_MOVE_MINUTES
                )
            }),
    };
    let first = form
        .week_starts
        .trim()
        .parse::<u8>()
        .ok()
        .and_then(|n| Weekday::try_from(n).ok())
        .unwrap_or(Weekday::Mon);
    let period = match form.period.trim() {
        "day" => Ok(PayPeriod::Day),
        "week" | "" => Ok(PayPeriod::Week(first)),
        other => Err(format!("'{other}' is not a pay period: a day or a week")),
    };
    let assessment = Assessment::parse(form.assess.trim())
        .ok_or_else(|| format!("'{}' is not an assessment", form.assess.trim()));
    let fair_pct = form
        .fair_pct
        .trim()
        .trim_end_matches('%')
        .trim()
        .parse::<u32>()
        .ok()
        .filter(|p| (100..=300).contains(p))
        .ok_or_else(|| "A whole percentage from 100 to 300, e.g. 120.".to_owned());
    match (&start, &move_minutes, &period, &assessment, &fair_pct) {
        (Ok(start), Ok(move_minutes), Ok(period), Ok(assessment), Ok(fair_pct)) => {
            let pay = PaySettings {
                period: *period,
                assessment: *assessment,
                fair_pct: *fair_pct,
            };
            settings::save(&state.db, *start, *move_minutes, &pay, &user.login).await?;
            Ok(Redirect::to("/settings?saved=1").into_response())
        }
        _ => {
            let mut page = page(&state, user, false).await?;
            page.start = page.start.sent(&form.picking_start, &start);
            if let Some(sent) = &form.move_minutes {
                page.move_minutes = page.move_minutes.sent(sent, &move_minutes);
            }
            page.fair_pct = page.fair_pct.sent(&form.fair_pct, &fair_pct);
            page.problem = period.err().or(assessment.err());
            unprocessable(&page)
        }
    }
}

/// A dated minimum wage as sent.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct WageForm {
    from: String,
    pounds: String,
}

async fn add_wage(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<WageForm>,
) -> Result<Response, WebError> {
    let (from, pounds) = (date(&form.from), pence(&form.pounds, true));
    if let (Ok(from), Ok(pounds)) = (&from, &pounds) {
        settings::set_minimum_wage(&state.db, *from, *pounds, &user.login).await?;
        return Ok(Redirect::to("/settings?saved=1#minimum-wage").into_response());
    }
    let mut page = page(&state, user, false).await?;
    page.wage_from = page.wage_from.sent(&form.from, &from);
    page.wage_pounds = page.wage_pounds.sent(&form.pounds, &pounds);
    unprocessable(&page)
}

async fn remove_wage(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<WageForm>,
) -> Result<Response, WebError> {
    let from = date(&form.from).map_err(|e| WebError::App(Error::Invalid(e)))?;
    settings::remove_minimum_wage(&state.db, from, &user.login).await?;
    Ok(Redirect::to("/settings?saved=1#minimum-wage").into_response())
}

/// A dated piece rate as sent; `action=check` only checks it.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct RateForm {
    from: String,
    fruit: String,
    pounds: String,
    per: String,
    punnets: String,
    action: String,
}

async fn add_rate(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<RateForm>,
) -> Result<Response, WebError> {
    let from = date(&form.from);
    let fruit =
        Fruit::parse(&form.fruit).ok_or_else(|| format!("'{}' is not a fruit", form.fruit.trim()));
    let pounds = pence(&form.pounds, false);
    let punnets = form
        .punnets
        .trim()
        .parse::<u32>()
        .ok()
        .filter(|n| (1..=1000).contains(n))
        .ok_or_else(|| "A punnet rate needs the punnets a tray holds, 1 to 1,000.".to_owned());
    let per = match form.per.trim() {
        "kg" | "" => Ok(PieceUnit::Kg),
        "tray" => Ok(PieceUnit::Tray),
        "punnet" => punnets.clone().map(PieceUnit::Punnet),
        other => Err(format!("'{other}' is not a unit: kg, tray or punnet")),
    };
    let (Ok(from_date), Ok(fruit_ok), Ok(pence_ok), Ok(per_ok)) = (&from, &fruit, &pounds, &per)
    else {
        let mut page = page(&state, user, false).await?;
        page.rate_from = page.rate_from.sent(&form.from, &from);
        page.rate_pounds = page.rate_pounds.sent(&form.pounds, &pounds);
        if form.per.trim() == "punnet" {
            page.rate_punnets = page.rate_punnets.sent(&form.punnets, &punnets);
        }
        page.problem = fruit
            .err()
            .or(per.err().filter(|_| form.per.trim() != "punnet"));
        return unprocessable(&page);
    };
    let rate = PieceRate {
        pence: *pence_ok,
        per: *per_ok,
    };
    if form.action != "check" {
        settings::set_piece_rate(&state.db, *from_date, *fruit_ok, rate, &user.login).await?;
        return Ok(Redirect::to("/settings?saved=1#piece-rates").into_response());
    }
    let checked = check(&state, *from_date, *fruit_ok, rate).await?;
    let mut page = page(&state, user, false).await?;
    page.rate_from.value = form.from.trim().to_owned();
    page.rate_pounds.value = form.pounds.trim().to_owned();
    page.rate_punnets.value = form.punnets.trim().to_owned();
    page.rate_fruits = menu(fruits(), fruit_ok.as_str());
    page.rate_units = menu(choices(&UNITS), form.per.trim());
    page.checked = Some(checked);
    Ok(render(&page)?.into_response())
}

/// What `rate` would have paid for `fruit` over the season so far (this year's picking up to
/// the latest day), against the rates in force each day, and what it gives the average
/// worker an hour.
async fn check(
    state: &AppState,
    from: NaiveDate,
    fruit: Fruit,
    rate: PieceRate,
) -> Result<Checked, WebError> {
    let db = &state.db;
    let rules = settings::pay_rules(db).await?;
    let last = pay_db::last_picking_date(db)
        .await?
        .unwrap_or_else(|| chrono::Local::now().date_naive());
    let season_start = NaiveDate::from_ymd_opt(last.year(), 1, 1).expect("1 January");
    let picked = pay_db::picked_by_day(db, fruit, season_start, last).await?;
    let (mut weight_g, mut trays, mut paid, mut would_pay) = (0, 0, 0, 0);
    for (day, day_g, day_trays) in picked {
        weight_g += day_g;
        trays += day_trays;
        if let Some(in_force) = rules.piece_rate_on(day, fruit) {
            paid += in_force.pay_for(day_g, day_trays).0;
        }
        would_pay += rate.pay_for(day_g, day_trays).0;
    }
    Ok(Checked {
        fruit,
        rate,
        from,
        fairness: fairness_of(
            state,
            &rules,
            &measured_speeds(state).await?,
            last,
            fruit,
            rate,
        )
        .await?,
        kg: weight_g as f64 / 1000.0,
        trays,
        paid: Pence(paid),
        would_pay: Pence(would_pay),
    })
}

/// A dated piece rate to remove.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct RemoveRate {
    from: String,
    fruit: String,
}

async fn remove_rate(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<RemoveRate>,
) -> Result<Response, WebError> {
    let invalid = |e: String| WebError::App(Error::Invalid(e));
    let from = date(&form.from).map_err(invalid)?;
    let fruit = Fruit::parse(&form.fruit)
        .ok_or_else(|| invalid(format!("'{}' is not a fruit", form.fruit.trim())))?;
    settings::remove_piece_rate(&state.db, from, fruit, &user.login).await?;
    Ok(Redirect::to("/settings?saved=1#piece-rates").into_response())
}

/// A dated row of transport costs as sent.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct CostsForm {
    from: String,
    runner: String,
    robot_per_h: String,
    robot_per_day: String,
    picked_by: String,
}

/// An optional input: `None` when empty, else what `read` makes of it.
fn optional<T>(text: &str, read: impl Fn(&str) -> Result<T, String>) -> Result<Option<T>, String> {
    if text.trim().is_empty() {
        Ok(None)
    } else {
        read(text).map(Some)
    }
}

async fn add_costs(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<CostsForm>,
) -> Result<Response, WebError> {
    let from = date(&form.from);
    let runner = optional(&form.runner, |text| {
        pence(text, false).and_then(|p| match p {
            0 => Err(
                "A runner's wage must be more than £0; leave it empty for the minimum wage.".into(),
            ),
            p => Ok(p),
        })
    });
    let (per_h, per_day) = (
        pence(&form.robot_per_h, false),
        pence(&form.robot_per_day, false),
    );
    let picked_by = optional(&form.picked_by, time_of_day);
    if let (Ok(from), Ok(runner), Ok(per_h), Ok(per_day), Ok(picked_by)) =
        (&from, &runner, &per_h, &per_day, &picked_by)
    {
        let rule = TransportCostRule {
            from: *from,
            runner_pence_per_h: *runner,
            robot_pence_per_h: *per_h,
            robot_pence_per_day: *per_day,
            picked_by_s: *picked_by,
        };
        transport_costs::set_rule(&state.db, &rule, &user.login).await?;
        return Ok(Redirect::to("/settings?saved=1#transport-costs").into_response());
    }
    let mut page = page(&state, user, false).await?;
    page.cost_from = page.cost_from.sent(&form.from, &from);
    page.cost_runner = page.cost_runner.sent(&form.runner, &runner);
    page.cost_robot_h = page.cost_robot_h.sent(&form.robot_per_h, &per_h);
    page.cost_robot_day = page.cost_robot_day.sent(&form.robot_per_day, &per_day);
    page.cost_picked_by = page.cost_picked_by.sent(&form.picked_by, &picked_by);
    unprocessable(&page)
}

async fn remove_costs(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<WageForm>,
) -> Result<Response, WebError> {
    let from = date(&form.from).map_err(|e| WebError::App(Error::Invalid(e)))?;
    transport_costs::remove_rule(&state.db, from, &user.login).await?;
    Ok(Redirect::to("/settings?saved=1#transport-costs").into_response())
}

/// A field's own picked-by time as sent; empty follows the farm's.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct FieldPickedByForm {
    field: String,
    picked_by: String,
}

async fn set_field_picked_by(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<FieldPickedByForm>,
) -> Result<Response, WebError> {
    match optional(&form.picked_by, time_of_day) {
        Ok(picked_by) => {
            transport_costs::set_field_picked_by(&state.db, &form.field, picked_by, &user.login)
                .await?;
            Ok(Redirect::to("/settings?saved=1#picked-by").into_response())
        }
        Err(problem) => {
            let mut page = page(&state, user, false).await?;
            page.field_problem = Some((form.field.trim().to_owned(), problem));
            unprocessable(&page)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pounds_are_read_as_whole_pence_or_refused() {
        assert_eq!(pence("12.21", true), Ok(1221));
        assert_eq!(pence("£0.8", false), Ok(80));
        assert_eq!(pence("3", false), Ok(300));
        assert_eq!(pence(".5", false), Ok(50));
        assert_eq!(pence("0", false), Ok(0));
        assert!(pence("0", true).is_err());
        for bad in ["", "abc", "1.234", "-1", "1e3", "99999", "1.2.3"] {
            assert!(pence(bad, false).is_err(), "{bad}");
        }
    }
}
