//! The People page (managers only): the logins with their last sign-in, adding a team leader
//! or a manager (a generated password shown once), linking a team leader to their team's
//! name, disabling a login and enabling it again, a new password for someone who forgot
//! theirs, the API tokens (made and revoked here, a new one shown once),
//! and the audit trail, latest first.
//!
//! `GET /people` (`?before=ID` pages the audit trail back), `POST /people` adds a login,
//! `POST /people/{login}/team` links, `POST /people/{login}/disable` disables,
//! `POST /people/{login}/enable` enables a disabled login again and
//! `POST /people/{login}/password` gives another login a new password (both generated and
//! shown once), `POST /people/tokens` and `POST /people/tokens/{id}/revoke`.

use askama::Template;
use axum::Router;
use axum::extract::{Form, Path, Query, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use serde::Deserialize;

use super::auth::Manager;
use super::error::{WebError, capitalise};
use super::{AppState, render};
use crate::db::Db;
use crate::db::audit::{self, Action, AuditEvent};
use crate::db::users::{self, ApiTokenListing, Login, Role, User, UserListing};
use crate::error::Error;
use crate::i18n::Lang;

/// Audit events the People page shows at once; older ones are a page back.
const EVENTS_SHOWN: i64 = 50;

/// Audit events an import's or a plan's page shows.
pub(super) const SUBJECT_EVENTS_SHOWN: i64 = 20;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/people", get(show).post(add))
        .route("/people/tokens", post(create_token))
        .route("/people/tokens/{id}/revoke", post(revoke_token))
        .route("/people/{login}/team", post(link_team))
        .route("/people/{login}/language", post(set_language))
        .route("/people/{login}/disable", post(disable))
        .route("/people/{login}/enable", post(enable))
        .route("/people/{login}/password", post(new_password))
}

/// An audit event as a page shows it.
pub(super) struct EventView {
    pub(super) at: String,
    pub(super) login: String,
    pub(super) action: &'static str,
    pub(super) detail: String,
}

impl From<AuditEvent> for EventView {
    fn from(event: AuditEvent) -> Self {
        EventView {
            at: crate::format::instant_s(&event.at),
            login: event.login,
            action: action_label(event.action),
            detail: event.detail,
        }
    }
}

fn action_label(action: Action) -> &'static str {
    match action {
        Action::Import => "Imported",
        Action::Replace => "Replaced",
        Action::Plan => "Planned",
        Action::Move => "Moved",
        Action::Publish => "Published",
        Action::Level => "Changed a level",
        Action::UserAdd => "Added a login",
        Action::UserDisable => "Disabled a login",
        Action::UserEnable => "Enabled a login again",
        Action::UserPassword => "Changed a password",
        Action::UserTeam => "Linked a team",
        Action::TokenAdd => "Made an API token",
        Action::TokenRevoke => "Revoked an API token",
        Action::Transport => "Chose tray transport",
        Action::PayRule => "Changed a pay rule",
        Action::Hours => "Corrected hours",
        Action::TransportCost => "Changed transport costs",
        Action::Replan => "Re-planned the rest of a day",
        Action::UserLanguage => "Set a language",
    }
}

/// The latest events about `subject` (an import, a plan), as its page shows them.
pub(super) async fn events_of(db: &Db, subject: &str) -> Result<Vec<EventView>, WebError> {
    Ok(audit::of_subject(db, subject, SUBJECT_EVENTS_SHOWN)
        .await?
        .into_iter()
        .map(EventView::from)
        .collect())
}

/// A login as the page lists it.
struct PersonView {
    login: String,
    role: &'static str,
    team_leader: Option<String>,
    /// Their language's code; empty for their browser's.
    language: String,
    last_login: String,
    disabled: Option<String>,
    is_me: bool,
}

impl PersonView {
    fn new(listing: UserListing, me: &User) -> PersonView {
        let user = listing.user;
        PersonView {
            is_me: user.id == me.id,
            role: match user.role {
                Role::Manager => "Manager",
                Role::TeamLeader => "Team leader",
            },
            login: user.login,
            team_leader: user.team_leader,
            language: user.language.unwrap_or_default(),
            last_login: listing
                .last_login_at
                .map_or_else(|| "never".to_owned(), crate::format::unix_instant),
            disabled: listing.disabled_at.map(crate::format::unix_instant),
        }
    }
}

/// An API token as the page lists it.
struct TokenView {
    id: i64,
    name: String,
    login: String,
    created: String,
    last_used: String,
}

impl From<ApiTokenListing> for TokenView {
    fn from(token: ApiTokenListing) -> Self {
        TokenView {
            id: token.id,
            name: token.name,
            login: token.login,
            created: crate::format::unix_instant(token.created_at),
            last_used: token
                .last_used_at
                .map_or_else(|| "never".to_owned(), crate::format::unix_instant),
        }
    }
}

/// A login just added, enabled again or given a new password, with that password: the only
/// time it is shown.
struct Created {
    /// What was done, as the sentence before the login: "Added team leader".
    done: String,
    login: String,
    password: String,
}

#[derive(Template)]
#[template(path = "people.html")]
struct PeoplePage {
    signed_in: Option<User>,
    /// English: the manager's pages stay English (their messages: `locales/en/people.ftl`).
    lang: Lang,
    people: Vec<PersonView>,
    team_leaders: Vec<String>,
    add: AddForm,
    login_error: Option<String>,
    team_error: Option<String>,
    created: Option<Created>,
    notice: Option<String>,
    tokens: Vec<TokenView>,
    token_name: String,
    token_error: Option<String>,
    new_token: Option<String>,
    events: Vec<EventView>,
    newer_events: bool,
    older_events: Option<i64>,
}

impl PeoplePage {
    /// The page as stored now, the audit trail from the event before `before`.
    async fn read(
        state: &AppState,
        user: User,
        before: Option<i64>,
    ) -> Result<PeoplePage, WebError> {
        let people = users::list_users(&state.db)
            .await?
            .into_iter()
            .map(|listing| PersonView::new(listing, &user))
            .collect();
        // One more than shown says whether there is an older page.
        let mut events = audit::latest(&state.db, before, EVENTS_SHOWN + 1).await?;
        let older_events = (events.len() as i64 > EVENTS_SHOWN).then(|| {
            events.truncate(EVENTS_SHOWN as usize);
            events.last().map_or(0, |event| event.id)
        });
        Ok(PeoplePage {
            signed_in: Some(user),
            lang: Lang::english(),
            people,
            team_leaders: users::known_team_leaders(&state.db).await?,
            add: AddForm::default(),
            login_error: None,
            team_error: None,
            created: None,
            notice: None,
            tokens: users::list_api_tokens(&state.db)
                .await?
                .into_iter()
                .map(TokenView::from)
                .collect(),
            token_name: String::new(),
            token_error: None,
            new_token: None,
            events: events.into_iter().map(EventView::from).collect(),
            newer_events: before.is_some(),
            older_events,
        })
    }

    /// The page, answered with `status`; one that shows a password or a token (its only
    /// copy) is not to be kept by the browser or a proxy (`Cache-Control: no-store`).
    fn answer(&self, status: StatusCode) -> Result<Response, WebError> {
        let mut response = (status, render(self)?).into_response();
        if self.created.is_some() || self.new_token.is_some() {
            response.headers_mut().insert(
                axum::http::header::CACHE_CONTROL,
                axum::http::HeaderValue::from_static("no-store"),
            );
        }
        Ok(response)
    }
}

/// The page with `notice` above the list, answered with `status`.
async fn with_notice(
    state: &AppState,
    user: User,
    notice: String,
    status: StatusCode,
) -> Result<Response, WebError> {
    let mut page = PeoplePage::read(state, user, None).await?;
    page.notice = Some(notice);
    page.answer(status)
}

/// A change the store refused (`Error::Invalid`) as the page with its sentence above the list
/// (400); any other error as itself.
async fn refused(state: &AppState, user: User, error: Error) -> Result<Response, WebError> {
    match error {
        Error::Invalid(message) => {
            with_notice(state, user, capitalise(&message), StatusCode::BAD_REQUEST).await
        }
        other => Err(other.into()),
    }
}

/// A change to a login the store does not know (`Error::Invalid`) as 404; any other error as
/// itself.
fn unknown_login(error: Error) -> WebError {
    match error {
        Error::Invalid(_) => WebError::NotFound,
        other => other.into(),
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct PageQuery {
    before: Option<i64>,
    done: String,
}

/// What a redirect back to the page says was done (`?done=`), by the login it was done to.
fn notice(done: &str) -> Option<String> {
    let (what, login) = done.split_once(':')?;
    match what {
        "team" => Some(format!("{login} is linked to their team.")),
        "language" => Some(format!("{login}'s language is set.")),
        "disabled" => Some(format!(
            "{login} is disabled: logged out everywhere, API tokens revoked."
        )),
        "revoked" => Some("The API token is revoked.".to_owned()),
        _ => None,
    }
}

async fn show(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<PageQuery>,
) -> Result<Response, WebError> {
    let mut page = PeoplePage::read(&state, user, query.before).await?;
    page.notice = notice(&query.done);
    page.answer(StatusCode::OK)
}

/// The add form's fields, as sent (shown back when one is wrong).
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct AddForm {
    login: String,
    role: String,
    team_leader: String,
    /// A language code; empty for their browser's.
    language: String,
}

impl AddForm {
    fn is_manager(&self) -> bool {
        self.role == Role::Manager.as_str()
    }
}

/// Adds a login with a generated password and shows the password once.
async fn add(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<AddForm>,
) -> Result<Response, WebError> {
    let actor = user.login.clone();
    let mut page = PeoplePage::read(&state, user.clone(), None).await?;
    let role = Role::parse(&form.role).unwrap_or(Role::TeamLeader);
    let login = Login::parse(&form.login);
    let team_leader = match role {
        Role::TeamLeader => Some(form.team_leader.as_str()),
        Role::Manager => None,
    };
    if let Err(error) = &login {
        page.login_error = Some(capitalise(&error.to_string()));
    }
    if team_leader.is_some_and(|name| name.trim().is_empty()) {
        page.team_error = Some("Enter the team leader's name as the farm's files write it.".into());
    }
    let login = match login {
        Ok(login) if page.team_error.is_none() => login,
        _ => {
            page.add = form;
            return page.answer(StatusCode::BAD_REQUEST);
        }
    };
    let (password, hash) = generated_password(&state).await?;
    let now = crate::db::now().unix_s();
    let new = users::NewUser {
        login: &login,
        role,
        team_leader,
        language: Some(form.language.as_str()),
    };
    match users::create_user(&state.db, new, &hash, now, &actor).await {
        Ok(created) => {
            tracing::info!(login = created.login, by = actor, "login added");
            // Read again, so that the list and the trail hold the new login.
            let mut page = PeoplePage::read(&state, user, None).await?;
            page.created = Some(Created {
                done: format!("Added {}", role_noun(role)),
                login: created.login,
                password,
            });
            page.answer(StatusCode::OK)
        }
        Err(Error::Invalid(message)) => {
            page.login_error = Some(capitalise(&message));
            page.add = form;
            page.answer(StatusCode::BAD_REQUEST)
        }
        Err(other) => Err(other.into()),
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct TeamForm {
    team_leader: String,
}

/// Links a team leader's login to a team-leader name.
async fn link_team(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(login): Path<String>,
    Form(form): Form<TeamForm>,
) -> Result<Response, WebError> {
    let login = Login::parse(&login).map_err(|_| WebError::NotFound)?;
    match users::set_team_leader(&state.db, &login, &form.team_leader, &user.login).await {
        Ok(linked) => {
            // The team pages a team leader sees are read by their team-leader name: what
            // this server kept of their session names the old team.
            state.sessions.forget_user(linked.id);
            Ok(Redirect::to(&format!("/people?done=team:{}", linked.login)).into_response())
        }
        Err(error) => refused(&state, user, error).await,
    }
}

#[derive(Debug, Deserialize)]
struct LanguageForm {
    /// A language code; empty for their browser's.
    language: String,
}

/// Sets a person's language (their pages and their team's printed sheet).
async fn set_language(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(login): Path<String>,
    Form(form): Form<LanguageForm>,
) -> Result<Response, WebError> {
    let login = Login::parse(&login).map_err(|_| WebError::NotFound)?;
    match users::set_language(&state.db, &login, Some(&form.language), &user.login).await {
        Ok(set) => {
            // What this server kept of their session has the old language.
            state.sessions.forget_user(set.id);
            Ok(Redirect::to(&format!("/people?done=language:{}", set.login)).into_response())
        }
        Err(error) => refused(&state, user, error).await,
    }
}

/// Disables a login: it is logged out everywhere and its API tokens are revoked. A manager
/// cannot disable their own login (nobody might be left to manage).
async fn disable(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(login): Path<String>,
) -> Result<Response, WebError> {
    let login = Login::parse(&login).map_err(|_| WebError::NotFound)?;
    if login.as_str() == user.login {
        let notice = "You cannot disable your own login; ask another manager.".to_owned();
        return with_notice(&state, user, notice, StatusCode::BAD_REQUEST).await;
    }
    let now = crate::db::now().unix_s();
    let disabled = users::disable_user(&state.db, &login, now, &user.login)
        .await
        .map_err(unknown_login)?;
    state.sessions.forget_user(disabled.id);
    tracing::info!(login = disabled.login, by = user.login, "login disabled");
    Ok(Redirect::to(&format!("/people?done=disabled:{}", disabled.login)).into_response())
}

fn role_noun(role: Role) -> &'static str {
    match role {
        Role::Manager => "manager",
        Role::TeamLeader => "team leader",
    }
}

/// A new password and its hash (hashing is slow: on the hashing threads, as at login).
async fn generated_password(state: &AppState) -> Result<(String, String), WebError> {
    let busy = || WebError::App(Error::Invalid(super::login::BUSY.to_owned()));
    let slot = state.hasher.slot().await.ok_or_else(busy)?;
    let (password, hash) = slot
        .run(|| {
            let password = users::generate_password();
            let hash = users::hash_password(&password);
            (password, hash)
        })
        .await
        .ok_or(WebError::Panicked)?;
    Ok((password, hash?))
}

/// The page with `user`'s new password for `login` shown once, under `done`.
async fn show_password(
    state: &AppState,
    user: User,
    done: String,
    login: String,
    password: String,
) -> Result<Response, WebError> {
    let mut page = PeoplePage::read(state, user, None).await?;
    page.created = Some(Created {
        done,
        login,
        password,
    });
    page.answer(StatusCode::OK)
}

/// Enables a disabled login again, with a new password shown once.
async fn enable(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(login): Path<String>,
) -> Result<Response, WebError> {
    let login = Login::parse(&login).map_err(|_| WebError::NotFound)?;
    let (password, hash) = generated_password(&state).await?;
    match users::enable_user(&state.db, &login, &hash, &user.login).await {
        Ok(enabled) => {
            tracing::info!(
                login = enabled.login,
                by = user.login,
                "login enabled again"
            );
            let done = format!("Enabled again: {}", role_noun(enabled.role));
            show_password(&state, user, done, enabled.login, password).await
        }
        Err(error) => refused(&state, user, error).await,
    }
}

/// Gives another login a new password (they forgot theirs), shown once; their sessions end.
/// A manager's own password is changed on the "change my password" page, which asks for the
/// old one.
async fn new_password(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(login): Path<String>,
) -> Result<Response, WebError> {
    let login = Login::parse(&login).map_err(|_| WebError::NotFound)?;
    if login.as_str() == user.login {
        return Ok(Redirect::to("/password").into_response());
    }
    let (password, hash) = generated_password(&state).await?;
    let (changed, _) = users::change_password(&state.db, &login, &hash, None, &user.login)
        .await
        .map_err(unknown_login)?;
    state.sessions.forget_user(changed.id);
    tracing::info!(login = changed.login, by = user.login, "password set");
    let done = format!(
        "Logged out everywhere, with a new password: {}",
        role_noun(changed.role)
    );
    show_password(&state, user, done, changed.login, password).await
}

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct TokenForm {
    name: String,
}

/// Creates an API token for the manager and shows it once.
async fn create_token(
    State(state): State<AppState>,
    Manager(user): Manager,
    Form(form): Form<TokenForm>,
) -> Result<Response, WebError> {
    let now = crate::db::now().unix_s();
    let created = users::create_api_token(&state.db, &user, &form.name, now, &user.login).await;
    // The page is read after the token is made, so that its list holds it.
    let mut page = PeoplePage::read(&state, user, None).await?;
    match created {
        Ok(token) => {
            page.new_token = Some(token);
            page.answer(StatusCode::OK)
        }
        Err(Error::Invalid(message)) => {
            page.token_name = form.name;
            page.token_error = Some(capitalise(&message));
            page.answer(StatusCode::BAD_REQUEST)
        }
        Err(other) => Err(other.into()),
    }
}

async fn revoke_token(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(id): Path<i64>,
) -> Result<Response, WebError> {
    if users::revoke_api_token(&state.db, id, &user.login).await? {
        Ok(Redirect::to("/people?done=revoked:#api-tokens").into_response())
    } else {
        Err(WebError::NotFound)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_redirect_says_what_was_done_and_nothing_else() {
        assert_eq!(
            notice("team:ivana").as_deref(),
            Some("ivana is linked to their team.")
        );
        assert!(notice("disabled:ivana").is_some_and(|n| n.contains("disabled")));
        assert_eq!(notice("<script>:x"), None);
        assert_eq!(notice(""), None);
    }
}
