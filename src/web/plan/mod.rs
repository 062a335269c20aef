//! The manager's "Plan tomorrow" flow: pick a date ([`pick`]), edit the evening's yields and
//! team leaders and tick off absences, generate ([`form`]: every method scored, the chosen one
//! stored as the date's draft), move workers between teams and see the metrics change, publish
//! ([`page`]). Plus the plans API ([`api`]). Showing a stored plan reads what is stored: no
//! model build, no LP.

mod api;
mod form;
mod page;
mod pick;

use axum::Router;

use super::AppState;
use crate::db::plans::PlanStatus;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .merge(pick::router())
        .merge(form::router())
        .merge(page::router())
        .merge(api::router())
}

/// A plan's status as a heading word: `Draft`, `Published`, `Superseded`.
fn status_word(status: PlanStatus) -> &'static str {
    match status {
        PlanStatus::Draft => "Draft",
        PlanStatus::Published => "Published",
        PlanStatus::Superseded => "Superseded",
    }
}
