//! Stored transport comparisons (migration 0011): a planned team's self-transport, runner
//! split and robots compared, with its chart, for the members it was computed for; and the
//! manager's choice among its options (migration 0016, `transport_choices`: a kind and a
//! count, not a label). Without a choice the comparison's recommended option is in use: the
//! cheapest that finishes in time at the transport costs in force on the plan's date
//! ([`crate::team::costs`], [`super::transport_costs::pricing`]), or the fastest when the farm
//! set no costs.

use super::audit::{self, Action, NewEvent};
use crate::db::{Db, join_list};
use crate::error::{Error, Result};
use crate::team::costs::Pricing;
use crate::team::transport::{Comparison, Transport, TransportRow};
use crate::{on_pool, on_tx};

/// A manager's choice of a team's transport.
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// Who carries the trays.
    pub transport: Transport,
    /// The manager's login.
    pub chosen_by: String,
    /// When, RFC 3339.
    pub chosen_at: String,
}

/// A stored comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct StoredComparison {
    /// The comparison (its `members` are those it was computed for).
    pub comparison: Comparison,
    /// The manager's choice, if one was made.
    pub choice: Option<Choice>,
    /// SVG.
    pub chart_svg: String,
    /// When, RFC 3339.
    pub computed_at: String,
    /// What its options are priced with on the plan's date; `None` when unpriced.
    pub pricing: Option<Pricing>,
}

impl StoredComparison {
    /// The transport in use: the manager's choice, else the recommended option.
    pub fn chosen(&self) -> Option<ChosenTransport> {
        ChosenTransport::of(
            &self.comparison,
            self.choice.as_ref().map(|c| c.transport),
            self.pricing.as_ref(),
        )
    }
}

/// What the team pages read: the transport in use and whom it was worked out for.
#[derive(Clone, Debug, PartialEq)]
pub struct ChosenTransport {
    /// The members the comparison was computed for, sorted.
    pub members: Vec<String>,
    /// Who carries the trays.
    pub transport: Transport,
    /// Whether a manager chose it; otherwise it is the comparison's recommended option.
    pub by_manager: bool,
    /// Its row of the comparison (block time, trays per hour).
    pub row: Option<TransportRow>,
}

impl ChosenTransport {
    fn of(
        comparison: &Comparison,
        choice: Option<Transport>,
        pricing: Option<&Pricing>,
    ) -> Option<Self> {
        let recommended = || {
            comparison
                .recommended(pricing)
                .map(|(i, _)| comparison.rows[i].transport)
        };
        let transport = choice.or_else(recommended)?;
        Some(ChosenTransport {
            members: comparison.members.clone(),
            transport,
            by_manager: choice.is_some(),
            row: comparison
                .rows
                .iter()
                .find(|row| row.transport == transport)
                .cloned(),
        })
    }
}

#[derive(sqlx::FromRow)]
struct ComparisonRow {
    date: chrono::NaiveDate,
    comparison: String,
    chart_svg: String,
    computed_at: String,
    kind: Option<String>,
    carriers: Option<i64>,
    chosen_by: Option<String>,
    chosen_at: Option<String>,
}

fn parse_comparison(json: &str) -> Result<Comparison> {
    serde_json::from_str(json)
        .map_err(|e| Error::Corrupt(format!("a stored transport comparison: {e}")))
}

fn parse_transport(kind: &str, carriers: i64) -> Result<Transport> {
    usize::try_from(carriers)
        .ok()
        .and_then(|count| Transport::from_kind(kind, count))
        .ok_or_else(|| Error::Corrupt(format!("a stored transport of {carriers} {kind:?}")))
}

/// Stores (or replaces) the comparison of a plan's team. A manager's choice is kept.
#[tracing::instrument(skip(db, comparison, chart_svg))]
pub async fn store(
    db: &Db,
    plan_id: i64,
    position: i32,
    comparison: &Comparison,
    chart_svg: &str,
) -> Result<()> {
    let json = serde_json::to_string(comparison).map_err(|e| Error::Corrupt(e.to_string()))?;
    // `best` (migration 0011) is the fastest option's label, kept for people reading the
    // table by hand; the pages read the options from the comparison's rows.
    let best = comparison
        .best()
        .map(|row| row.transport.label())
        .ok_or_else(|| Error::Invalid("a comparison without options".into()))?;
    let computed_at = super::now().text();
    on_pool!(db, pool => {
        sqlx::query(
            "INSERT INTO transport_comparisons
                 (plan_id, team_position, members, comparison, best, chart_svg, computed_at)
             VALUES ($1, $2, $3, $4, $5, $6, $7)
             ON CONFLICT (plan_id, team_position) DO UPDATE SET
                 members = excluded.members, comparison = excluded.comparison,
                 best = excluded.best, chart_svg = excluded.chart_svg,
                 computed_at = excluded.computed_at",
        )
        .bind(plan_id)
        .bind(position)
        .bind(join_list(&comparison.members))
        .bind(&json)
        .bind(&best)
        .bind(chart_svg)
        .bind(&computed_at)
        .execute(pool)
        .await?;
    });
    Ok(())
}

/// The stored comparison of a plan's team, with the manager's choice.
#[tracing::instrument(skip(db))]
pub async fn find(db: &Db, plan_id: i64, position: i32) -> Result<Option<StoredComparison>> {
    let row: Option<ComparisonRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.date, c.comparison, c.chart_svg, c.computed_at,
                    ch.kind, CAST(ch.carriers AS BIGINT) AS carriers, ch.chosen_by, ch.chosen_at
             FROM transport_comparisons c
             JOIN plans p ON p.id = c.plan_id
             LEFT JOIN transport_choices ch
               ON ch.plan_id = c.plan_id AND ch.team_position = c.team_position
             WHERE c.plan_id = $1 AND c.team_position = $2",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?
    });
    let Some(row) = row else {
        return Ok(None);
    };
    let choice = match (row.kind, row.carriers, row.chosen_by, row.chosen_at) {
        (Some(kind), Some(carriers), Some(chosen_by), Some(chosen_at)) => Some(Choice {
            transport: parse_transport(&kind, carriers)?,
            chosen_by,
            chosen_at,
        }),
        _ => None,
    };
    let comparison = parse_comparison(&row.comparison)?;
    Ok(Some(StoredComparison {
        pricing: pricing_of(db, row.date, &comparison).await?,
        comparison,
        choice,
        chart_svg: row.chart_svg,
        computed_at: row.computed_at,
    }))
}

async fn pricing_of(
    db: &Db,
    date: chrono::NaiveDate,
    comparison: &Comparison,
) -> Result<Option<Pricing>> {
    super::transport_costs::pricing(
        db,
        date,
        &comparison.field_id,
        comparison.fruit,
        comparison.kg,
    )
    .await
}

/// The transport in use for a plan's team, without the chart: `None` when no comparison was
/// run (the runner split is then the plan).
#[tracing::instrument(skip(db))]
pub async fn chosen(db: &Db, plan_id: i64, position: i32) -> Result<Option<ChosenTransport>> {
    let row: Option<(chrono::NaiveDate, String, Option<String>, Option<i64>)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.date, c.comparison, ch.kind, CAST(ch.carriers AS BIGINT)
             FROM transport_comparisons c
             JOIN plans p ON p.id = c.plan_id
             LEFT JOIN transport_choices ch
               ON ch.plan_id = c.plan_id AND ch.team_position = c.team_position
             WHERE c.plan_id = $1 AND c.team_position = $2",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?
    });
    let Some((date, json, kind, carriers)) = row else {
        return Ok(None);
    };
    let choice = match (kind, carriers) {
        (Some(kind), Some(carriers)) => Some(parse_transport(&kind, carriers)?),
        _ => None,
    };
    let comparison = parse_comparison(&json)?;
    let pricing = match choice {
        Some(_) => None,
        None => pricing_of(db, date, &comparison).await?,
    };
    Ok(ChosenTransport::of(&comparison, choice, pricing.as_ref()))
}

/// A manager's choice of `transport` for a plan's team, which must be one of the options of
/// its stored comparison ([`Error::Invalid`] otherwise); recorded in the audit trail as
/// `actor`'s, in the same transaction. It stays when the comparison is run again.
#[tracing::instrument(skip(db))]
pub async fn choose(
    db: &Db,
    plan_id: i64,
    position: i32,
    transport: Transport,
    actor: &str,
) -> Result<()> {
    let chosen_at = super::now().text();
    let carriers = i64::try_from(transport.carrier_count())
        .map_err(|_| Error::Invalid("too many carriers".into()))?;
    let mut tx = db.begin().await?;
    let json: Option<String> = on_tx!(&mut tx, conn => {
        sqlx::query_scalar(
            "SELECT comparison FROM transport_comparisons WHERE plan_id = $1 AND team_position = $2",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(&mut *conn)
        .await?
    });
    let json = json
        .ok_or_else(|| Error::Invalid("the team's transport has not been compared yet".into()))?;
    if !parse_comparison(&json)?
        .rows
        .iter()
        .any(|row| row.transport == transport)
    {
        return Err(Error::Invalid(format!(
            "{} is not one of the options compared for this team",
            transport.label()
        )));
    }
    on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO transport_choices
                 (plan_id, team_position, kind, carriers, chosen_by, chosen_at)
             VALUES ($1, $2, $3, $4, $5, $6)
             ON CONFLICT (plan_id, team_position) DO UPDATE SET
                 kind = excluded.kind, carriers = excluded.carriers,
                 chosen_by = excluded.chosen_by, chosen_at = excluded.chosen_at",
        )
        .bind(plan_id)
        .bind(position)
        .bind(transport.kind())
        .bind(carriers)
        .bind(actor)
        .bind(&chosen_at)
        .execute(&mut *conn)
        .await?;
    });
    let event = NewEvent {
        login: actor,
        action: Action::Transport,
        subject: audit::plan_subject(plan_id),
        detail: format!(
            "chose {} for team {} of plan {plan_id}",
            transport.label(),
            position + 1
        ),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await
}
