//! The Settings page (managers only): the farm's pay rates, which the top-up cost of every
//! plan generated or rescored afterwards, and the Season review, use. `GET /settings` shows
//! them (the defaults until saved), `POST /settings` checks and stores them.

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
    default_wage: f64,
    saved: bool,
}

/// The form as sent: pounds as text, parsed here so a bad one can be shown back.
#[derive(Debug, Deserialize)]
struct RatesForm {
    minimum_wage_per_h: String,
    strawberry: String,
    raspberry: String,
    blackberry: String,
    cherry: String,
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

fn page(user: User, inputs: Vec<Input>, saved: bool) -> SettingsPage {
    SettingsPage {
        signed_in: Some(user),
        inputs,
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

async fn show(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(shown): Query<Shown>,
) -> Result<Response, WebError> {
    let pay = settings::pay_rates(&state.db).await?;
    Ok(render(&page(user, inputs_of(&pay), shown.saved == "1"))?.into_response())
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
    Form(form): Form<RatesForm>,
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
    if inputs.iter().any(|input| input.error.is_some()) {
        let page = page(user, inputs, false);
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    }
    settings::save_pay_rates(&state.db, &pay).await?;
    Ok(Redirect::to("/settings?saved=1").into_response())
}
