//! The Settings page (managers only): the farm's pay rates, which the top-up cost of every
//! plan generated or rescored afterwards, and the Season review, use; and when picking
//! starts, from which the team pages give the field plan's clock times. `GET /settings`
//! shows them (the defaults until saved), `POST /settings` checks and stores them.

use askama::Template;
use axum::Router;
use axum::extract::{Form, Query, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::get;
use importers::Fruit;
use serde::Deserialize;

use super::auth::Manager;
use super::error::WebError;
use super::{AppState, render};
use crate::db::settings;
use crate::db::users::User;
use crate::format::hours;
use crate::planning::{PayRates, UK_NATIONAL_LIVING_WAGE_FROM_2024_04_01};

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/settings", get(show).post(save))
}

/// One input of the form: its name, label, the text shown in it and its problem.
struct Input {
    name: &'static str,
    label: String,
    value: String,
    error: Option<String>,
}

#[derive(Template)]
#[template(path = "settings.html")]
struct SettingsPage {
    signed_in: Option<User>,
    inputs: Vec<Input>,
    /// When picking starts, `H:MM`.
    start: Input,
    default_wage: f64,
    saved: bool,
}

/// The form as sent: pounds and the start as text, parsed here so a bad one can be shown
/// back.
#[derive(Debug, Deserialize)]
struct SettingsForm {
    minimum_wage_per_h: String,
    strawberry: String,
    raspberry: String,
    blackberry: String,
    cherry: String,
    #[serde(default)]
    picking_start: String,
}

#[derive(Debug, Deserialize)]
struct Shown {
    #[serde(default)]
    saved: String,
}

/// The form's inputs by name: the wage (no fruit), then each fruit's piece rate.
const INPUTS: [(&str, Option<Fruit>); 5] = [
    ("minimum_wage_per_h", None),
    ("strawberry", Some(Fruit::Strawberry)),
    ("raspberry", Some(Fruit::Raspberry)),
    ("blackberry", Some(Fruit::Blackberry)),
    ("cherry", Some(Fruit::Cherry)),
];

fn label(fruit: Option<Fruit>) -> String {
    fruit.map_or_else(
        || "Minimum wage (£ per hour)".to_owned(),
        |fruit| format!("{fruit} piece rate (£ per kg)"),
    )
}

fn page(user: User, inputs: Vec<Input>, start: Input, saved: bool) -> SettingsPage {
    SettingsPage {
        signed_in: Some(user),
        inputs,
        start,
        default_wage: UK_NATIONAL_LIVING_WAGE_FROM_2024_04_01,
        saved,
    }
}

fn inputs_of(pay: &PayRates) -> Vec<Input> {
    INPUTS
        .into_iter()
        .map(|(name, fruit)| Input {
            name,
            label: label(fruit),
            value: format!(
                "{:.2}",
                fruit.map_or(pay.minimum_wage_per_h, |f| pay.rate_per_kg(f))
            ),
            error: None,
        })
        .collect()
}

fn start_input(value: String, error: Option<String>) -> Input {
    Input {
        name: "picking_start",
        label: "Picking starts at (hours:minutes)".to_owned(),
        value,
        error,
    }
}

/// Reads a time of day as `H:MM` or `HH:MM` (24-hour): seconds after midnight.
fn time_of_day(text: &str) -> Result<u32, String> {
    let text = text.trim();
    let bad = || format!("'{text}' is not a time of day: write it as hours:minutes, e.g. 6:00");
    let (h, m) = text.split_once(':').ok_or_else(bad)?;
    let digits = |part: &str, most: usize| {
        (1..=most).contains(&part.len()) && part.bytes().all(|b| b.is_ascii_digit())
    };
    if !digits(h, 2) || !digits(m, 2) || m.len() != 2 {
        return Err(bad());
    }
    let (h, m): (u32, u32) = (h.parse().map_err(|_| bad())?, m.parse().map_err(|_| bad())?);
    if h < 24 && m < 60 {
        Ok(h * 3600 + m * 60)
    } else {
        Err(bad())
    }
}

async fn show(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(shown): Query<Shown>,
) -> Result<Response, WebError> {
    let pay = settings::pay_rates(&state.db).await?;
    let start = start_input(
        hours(f64::from(settings::picking_start_s(&state.db).await?)),
        None,
    );
    Ok(render(&page(user, inputs_of(&pay), start, shown.saved == "1"))?.into_response())
}

/// Reads pounds: a number, more than zero for the wage, zero or more for a piece rate.
fn pounds(text: &str, wage: bool) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .trim_start_matches('£')
        .parse()
        .map_err(|_| format!("'{}' is not an amount of pounds", text.trim()))?;
    match (value.is_finite(), wage) {
        (true, true) if value > 0.0 => Ok(value),
        (true, false) if value >= 0.0 => Ok(value),
        (_, true) => Err("The minimum wage must be more than £0 per hour.".into()),
        (_, false) => Err("A piece rate must be £0 per kg or more.".into()),
    }
}

async fn save(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<SettingsForm>,
) -> Result<Response, WebError> {
    let sent = [
        &form.minimum_wage_per_h,
        &form.strawberry,
        &form.raspberry,
        &form.blackberry,
        &form.cherry,
    ];
    let mut pay = PayRates::default();
    let mut inputs = Vec::with_capacity(INPUTS.len());
    for ((name, fruit), text) in INPUTS.into_iter().zip(sent) {
        let parsed = pounds(text, fruit.is_none());
        match (&parsed, fruit) {
            (Ok(value), None) => pay.minimum_wage_per_h = *value,
            (Ok(value), Some(fruit)) => pay.piece_rate_per_kg[fruit.index()] = *value,
            (Err(_), _) => {}
        }
        inputs.push(Input {
            name,
            label: label(fruit),
            value: text.trim().to_owned(),
            error: parsed.err(),
        });
    }
    let picking_start = time_of_day(&form.picking_start);
    let start = start_input(
        form.picking_start.trim().to_owned(),
        picking_start.as_ref().err().cloned(),
    );
    match picking_start {
        Ok(picking_start_s) if inputs.iter().all(|input| input.error.is_none()) => {
            settings::save(&state.db, &pay, picking_start_s).await?;
            Ok(Redirect::to("/settings?saved=1").into_response())
        }
        _ => {
            let page = page(user, inputs, start, false);
            Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response())
        }
    }
}
