//! The audit trail (migration 0013): who imported, replaced, planned, moved, published,
//! changed a level or managed a login, and when. Each event is written in the same
//! transaction as the change it records ([`record_in`]), so there is never a change without
//! its event nor an event without its change.

use serde::Serialize;

use super::{Db, Tx};
use crate::error::{Error, Result};
use crate::{on_pool, on_tx};

/// What was done.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    /// A file was imported.
    Import,
    /// A file replaced the stored rows of the dates it covers.
    Replace,
    /// A date's plan was generated and stored as its draft.
    Plan,
    /// A worker was moved by hand between two teams of a draft.
    Move,
    /// A plan was published.
    Publish,
    /// A manager set or cleared a worker's expertise level at a fruit.
    Level,
    /// A login was added.
    UserAdd,
    /// A login was disabled.
    UserDisable,
    /// A disabled login was enabled again (with a new password).
    UserEnable,
    /// A password was changed (by its owner or from the command line).
    UserPassword,
    /// A team leader's login was linked to another team's name.
    UserTeam,
    /// An API token was made.
    TokenAdd,
    /// An API token was revoked.
    TokenRevoke,
    /// A manager chose a planned team's tray transport.
    Transport,
    /// A manager changed a pay rule or setting (a dated wage or piece rate, the pay period).
    PayRule,
    /// A manager corrected a worker's hours for a day.
    Hours,
    /// A manager changed the transport costs or a picked-by time.
    TransportCost,
    /// A manager accepted a re-plan of the rest of a day: a new published version.
    Replan,
    /// A person's language was set (by themselves or by a manager).
    UserLanguage,
}

impl Action {
    const ALL: [Action; 19] = [
        Action::Import,
        Action::Replace,
        Action::Plan,
        Action::Move,
        Action::Publish,
        Action::Level,
        Action::UserAdd,
        Action::UserDisable,
        Action::UserEnable,
        Action::UserPassword,
        Action::UserTeam,
        Action::TokenAdd,
        Action::TokenRevoke,
        Action::Transport,
        Action::PayRule,
        Action::Hours,
        Action::TransportCost,
        Action::Replan,
        Action::UserLanguage,
    ];

    /// The name stored in `audit_events.action`.
    pub fn as_str(self) -> &'static str {
        match self {
            Action::Import => "import",
            Action::Replace => "replace",
            Action::Plan => "plan",
            Action::Move => "move",
            Action::Publish => "publish",
            Action::Level => "level",
            Action::UserAdd => "user_add",
            Action::UserDisable => "user_disable",
            Action::UserEnable => "user_enable",
            Action::UserPassword => "user_password",
            Action::UserTeam => "user_team",
            Action::TokenAdd => "token_add",
            Action::TokenRevoke => "token_revoke",
            Action::Transport => "transport",
            Action::PayRule => "pay_rule",
            Action::Hours => "hours",
            Action::TransportCost => "transport_cost",
            Action::Replan => "replan",
            Action::UserLanguage => "user_language",
        }
    }

    /// Reads a stored name.
    pub fn parse(text: &str) -> Option<Action> {
        Action::ALL.into_iter().find(|a| a.as_str() == text)
    }
}

/// The subject of events about import `id`.
pub fn import_subject(id: i64) -> String {
    format!("import:{id}")
}

/// The subject of events about plan `id`.
pub fn plan_subject(id: i64) -> String {
    format!("plan:{id}")
}

/// One change to record: who made it, what it was, what it was done to and how.
#[derive(Clone, Debug)]
pub struct NewEvent<'a> {
    /// Who: a user's login, or `cli:OSUSER` ([`crate::cli`] names it).
    pub login: &'a str,
    /// What was done.
    pub action: Action,
    /// What it was done to, as `KIND:ID` (`import:12`, `plan:5`, `worker:W001`, `user:anna`).
    pub subject: String,
    /// A sentence for the reader: the file and its counts, the move, the level.
    pub detail: String,
}

/// A recorded event.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct AuditEvent {
    /// Its id: later events have larger ids.
    pub id: i64,
    /// When, RFC 3339 UTC.
    pub at: String,
    /// Who.
    pub login: String,
    /// What was done.
    pub action: Action,
    /// What it was done to (`KIND:ID`).
    pub subject: String,
    /// How.
    pub detail: String,
}

#[derive(sqlx::FromRow)]
struct Row {
    id: i64,
    at: String,
    login: String,
    action: String,
    subject: String,
    detail: String,
}

impl Row {
    fn into_event(self) -> Result<AuditEvent> {
        Ok(AuditEvent {
            action: Action::parse(&self.action).ok_or_else(|| {
                Error::Corrupt(format!(
                    "audit event {}: unknown action {:?}",
                    self.id, self.action
                ))
            })?,
            id: self.id,
            at: self.at,
            login: self.login,
            subject: self.subject,
            detail: self.detail,
        })
    }
}

/// Records `event` inside the change's transaction `tx`.
#[tracing::instrument(skip_all, fields(action = event.action.as_str()))]
pub async fn record_in(tx: &mut Tx, event: &NewEvent<'_>) -> Result<()> {
    let at = super::now().text();
    on_tx!(tx, conn => {
        sqlx::query(
            "INSERT INTO audit_events (at, login, action, subject, detail)
             VALUES ($1, $2, $3, $4, $5)",
        )
        .bind(&at)
        .bind(event.login)
        .bind(event.action.as_str())
        .bind(&event.subject)
        .bind(&event.detail)
        .execute(&mut *conn)
        .await?;
    });
    Ok(())
}

/// The latest `limit` events, newest first; with `before`, those older than the event of
/// that id (the next page).
#[tracing::instrument(skip(db))]
pub async fn latest(db: &Db, before: Option<i64>, limit: i64) -> Result<Vec<AuditEvent>> {
    let rows: Vec<Row> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT id, at, login, action, subject, detail FROM audit_events
             WHERE id < $1 ORDER BY id DESC LIMIT $2",
        )
        .bind(before.unwrap_or(i64::MAX))
        .bind(limit)
        .fetch_all(pool)
        .await?
    });
    rows.into_iter().map(Row::into_event).collect()
}

/// The latest `limit` events about `subject` (see [`import_subject`], [`plan_subject`]),
/// newest first.
#[tracing::instrument(skip(db))]
pub async fn of_subject(db: &Db, subject: &str, limit: i64) -> Result<Vec<AuditEvent>> {
    let rows: Vec<Row> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT id, at, login, action, subject, detail FROM audit_events
             WHERE subject = $1 ORDER BY id DESC LIMIT $2",
        )
        .bind(subject)
        .bind(limit)
        .fetch_all(pool)
        .await?
    });
    rows.into_iter().map(Row::into_event).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn action_names_read_back() {
        for action in Action::ALL {
            assert_eq!(Action::parse(action.as_str()), Some(action));
        }
        assert_eq!(Action::parse("delete_everything"), None);
    }
}
