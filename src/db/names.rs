//! Workers as people know them: by name. A worker's display name is optional (a worker list
//! may not give one), so every page shows the name when there is one and the id beside it,
//! since two people can share a name.

use std::collections::HashMap;

use chrono::NaiveDate;

use crate::db::Db;
use crate::error::Result;
use crate::on_pool;

/// The display names of workers, by worker id; a worker without one is absent.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Names(HashMap<String, String>);

impl Names {
    /// The display name of `worker_id`, when it has one.
    pub fn get(&self, worker_id: &str) -> Option<&str> {
        self.0.get(worker_id).map(String::as_str)
    }

    /// The display name of `worker_id`, else the id itself: what sorts and what a plain-text
    /// line shows.
    pub fn of<'a>(&'a self, worker_id: &'a str) -> &'a str {
        self.get(worker_id).unwrap_or(worker_id)
    }
}

impl FromIterator<(String, String)> for Names {
    fn from_iter<I: IntoIterator<Item = (String, String)>>(pairs: I) -> Names {
        Names(
            pairs
                .into_iter()
                .filter(|(_, name)| !name.trim().is_empty())
                .collect(),
        )
    }
}

/// The display names of every worker who has one (a farm has hundreds at most: one small read
/// serves a plan's members, its absences and the week's list alike).
#[tracing::instrument(skip(db))]
pub async fn worker_names(db: &Db) -> Result<Names> {
    let rows: Vec<(String, String)> = on_pool!(db, pool => {
        sqlx::query_as("SELECT id, name FROM workers WHERE name IS NOT NULL")
            .fetch_all(pool)
            .await?
    });
    Ok(rows.into_iter().collect())
}

/// The team each worker was in on the last plan before `date` (published, else a draft; the
/// latest date first): worker id → that team's leader. Workers in no such plan are absent.
#[tracing::instrument(skip(db))]
pub async fn last_teams(db: &Db, date: NaiveDate) -> Result<HashMap<String, String>> {
    let rows: Vec<(String, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT m.worker_id, t.team_leader FROM plan_members m
             JOIN plan_teams t ON t.plan_id = m.plan_id AND t.position = m.team_position
             WHERE m.plan_id = (
                 SELECT id FROM plans WHERE date < $1 AND status IN ('published', 'draft')
                 ORDER BY date DESC, CASE status WHEN 'published' THEN 0 ELSE 1 END, id DESC
                 LIMIT 1)",
        )
        .bind(date)
        .fetch_all(pool)
        .await?
    });
    Ok(rows.into_iter().collect())
}
