//! `harvest plan`: generate a date's draft (with edited yields, team leaders and absences),
//! move workers in it, publish it, list and show stored plans — what the Plan pages do.

use std::collections::BTreeSet;
use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;

use crate::db::Db;
use crate::db::plans::{self, PlanListing, StoredPlan};
use crate::db::runner_splits::{self, Detail};
use crate::error::{Error, Result};
use crate::format::{hours, hours_change};
use crate::planner::{self, Edits, MoveError, kilograms_to_grams};
use crate::planning::{Method, Metrics};
use crate::team::split;

use super::pay::PayArgs;

/// Options of `plan`.
///
/// Without `--move`, `--publish`, `--list` or `--show`, plans `--date` afresh and stores it as
/// the date's draft (replacing an earlier draft). `--move` and `--publish` change the date's
/// stored draft instead: the moves first, in order, then the publication.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// The picking date (its yield estimates and weekly worker list must be imported).
    #[arg(long, required_unless_present_any = ["list", "show"])]
    pub date: Option<NaiveDate>,
    /// Allocation method: rr0, rr1, rr2, rr3 or opt (RR3 optimised) [default: the one whose
    /// plan has the lowest execution time].
    #[arg(long, value_parser = parse_method)]
    pub method: Option<Method>,
    /// How long opt may search, in milliseconds; a search cut short says so.
    #[arg(long, value_name = "MS", default_value_t = crate::planning::DEFAULT_BUDGET_MS,
          conflicts_with_all = ["moves", "publish", "list", "show"])]
    pub opt_budget_ms: u64,
    /// Workers on the weekly list who will not come, comma-separated.
    #[arg(long, value_delimiter = ',')]
    pub absent: Vec<String>,
    /// A field's estimated yield in kg instead of the sheet's, e.g. `F03=2100` (repeatable).
    #[arg(long = "yield", value_name = "FIELD=KG", value_parser = parse_yield)]
    pub yields: Vec<(String, u64)>,
    /// A field's team leader instead of the sheet's, e.g. `F03=Ivana Horvat` (repeatable).
    #[arg(long = "team-leader", value_name = "FIELD=NAME", value_parser = parse_pair)]
    pub team_leaders: Vec<(String, String)>,
    /// Move a worker of the date's draft to a team leader's team, e.g. `W123=Ivana Horvat`
    /// (repeatable; each move rescores the plan).
    #[arg(long = "move", value_name = "WORKER=LEADER", value_parser = parse_pair,
          conflicts_with_all = ["method", "absent", "yields", "team_leaders"])]
    pub moves: Vec<(String, String)>,
    /// Publish the date's draft (after any moves); the date's published plan is superseded.
    #[arg(long, conflicts_with_all = ["method", "absent", "yields", "team_leaders"])]
    pub publish: bool,
    /// List the stored plans (of `--date` when given), newest first.
    #[arg(long, conflicts_with_all = ["method", "absent", "yields", "team_leaders", "moves", "publish", "show"])]
    pub list: bool,
    /// Show the stored plan with this id, as stored.
    #[arg(long, value_name = "PLAN_ID",
          conflicts_with_all = ["date", "method", "absent", "yields", "team_leaders", "moves", "publish"])]
    pub show: Option<i64>,
    /// The pay rates of the top-up cost, for generating and moves.
    #[command(flatten)]
    pub pay: PayArgs,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

fn parse_method(text: &str) -> std::result::Result<Method, String> {
    Method::parse(text)
        .filter(|m| *m != Method::Actual)
        .ok_or_else(|| format!("'{text}' is not a method: rr0, rr1, rr2, rr3 or opt"))
}

fn parse_pair(text: &str) -> std::result::Result<(String, String), String> {
    let (key, value) = text
        .split_once('=')
        .ok_or_else(|| format!("'{text}': write KEY=VALUE"))?;
    let (key, value) = (key.trim(), value.trim());
    if key.is_empty() || value.is_empty() {
        return Err(format!("'{text}': both sides of = must be given"));
    }
    Ok((key.to_owned(), value.to_owned()))
}

fn parse_yield(text: &str) -> std::result::Result<(String, u64), String> {
    let (field, kg) = parse_pair(text)?;
    let grams = kilograms_to_grams(&kg)
        .ok_or_else(|| format!("'{text}': the yield must be a number of kg, 0 or more"))?;
    Ok((field, grams))
}

/// Runs `plan`.
pub(super) async fn run(database_url: &str, args: PlanArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    let outcome = dispatch(&db, &args).await;
    db.close().await;
    outcome.map(|()| ExitCode::SUCCESS)
}

async fn dispatch(db: &Db, args: &PlanArgs) -> Result<()> {
    if args.list {
        let listing = plans::list(db, args.date, 200).await?;
        return print_listing(&listing, args.json);
    }
    if let Some(id) = args.show {
        let stored = plans::load(db, id)
            .await?
            .ok_or_else(|| Error::Invalid(format!("there is no plan #{id}")))?;
        return print_plan(db, &stored, args.json).await;
    }
    let date = args
        .date
        .ok_or_else(|| Error::Invalid("--date is needed".into()))?;
    if args.moves.is_empty() && !args.publish {
        return generate(db, date, args).await;
    }
    let id = plans::draft_of(db, date).await?.ok_or_else(|| {
        Error::Invalid(format!(
            "{date} has no draft plan: generate one with harvest plan --date {date}"
        ))
    })?;
    let mut stored = plans::load(db, id)
        .await?
        .ok_or_else(|| Error::Invalid(format!("there is no plan #{id}")))?;
    let pay = args.pay.read(db, date).await?;
    for (worker, leader) in &args.moves {
        let position = stored
            .plan
            .teams
            .iter()
            .position(|t| t.team_leader.eq_ignore_ascii_case(leader))
            .ok_or_else(|| {
                let leaders: Vec<&str> = stored
                    .plan
                    .teams
                    .iter()
                    .map(|t| t.team_leader.as_str())
                    .collect();
                Error::Invalid(format!(
                    "--move {worker}={leader}: no team of {leader} in plan #{id}; its teams: {}",
                    leaders.join(", ")
                ))
            })?;
        stored = planner::move_worker_at_rates(
            db,
            id,
            worker,
            position,
            Some(pay.clone()),
            &super::cli_actor(),
        )
        .await
        .map_err(|e| match e {
            MoveError::App(error) => error,
            other => Error::Invalid(format!("--move {worker}={leader}: {other}")),
        })?;
    }
    if args.publish {
        plans::publish(db, id, &super::cli_actor())
            .await?
            .ok_or_else(|| Error::Invalid(format!("there is no plan #{id}")))?;
        stored = plans::load(db, id)
            .await?
            .ok_or_else(|| Error::Invalid(format!("there is no plan #{id}")))?;
    }
    print_plan(db, &stored, args.json).await
}

async fn generate(db: &Db, date: NaiveDate, args: &PlanArgs) -> Result<()> {
    let edits = Edits {
        method: args.method,
        yields_g: args.yields.iter().cloned().collect(),
        team_leaders: args.team_leaders.iter().cloned().collect(),
        absent: args.absent.iter().cloned().collect::<BTreeSet<_>>(),
    };
    let basis = planner::day_basis(db, date).await?;
    let pay = args.pay.read(db, date).await?;
    let budget = std::time::Duration::from_millis(args.opt_budget_ms);
    let generated =
        planner::generate_at_rates(db, &basis, &edits, pay, budget, &super::cli_actor()).await?;
    let stored = plans::load(db, generated.plan_id)
        .await?
        .ok_or_else(|| Error::Invalid(format!("plan #{} vanished", generated.plan_id)))?;
    print_plan(db, &stored, args.json).await
}

fn print_listing(listing: &[PlanListing], json: bool) -> Result<()> {
    if json {
        return super::json_line(&listing);
    }
    if listing.is_empty() {
        outln!("No plans stored.");
    }
    for plan in listing {
        outln!(
            "#{:<5} {}  {:<4} {:<10} execution time {}{}",
            plan.id,
            plan.date,
            plan.method,
            plan.status,
            hours(plan.execution_time_s),
            if plan.edited { " (edited by hand)" } else { "" }
        );
    }
    Ok(())
}

/// Prints the plan; as text, with each team's stored runner split as the plan page shows it.
async fn print_plan(db: &Db, stored: &StoredPlan, json: bool) -> Result<()> {
    if json {
        return super::json_line(stored);
    }
    let splits = runner_splits::summaries(db, stored.id).await?;
    let plan = &stored.plan;
    let status = match stored.status {
        plans::PlanStatus::Draft => "Draft",
        plans::PlanStatus::Published => "Published",
        plans::PlanStatus::Superseded => "Superseded",
    };
    outln!(
        "{status} plan #{} for {} by {} ({} workers in {} teams)",
        stored.id,
        plan.date,
        plan.method,
        plan.teams.iter().map(|t| t.workers.len()).sum::<usize>(),
        plan.teams.len()
    );
    for (position, team) in plan.teams.iter().enumerate() {
        let fields: Vec<String> = team
            .fields
            .iter()
            .map(|f| {
                format!(
                    "{} ({}, {:.0} kg)",
                    f.field_id,
                    f.fruit,
                    f.estimated_yield_g as f64 / 1000.0
                )
            })
            .collect();
        let unskilled = team.workers.iter().filter(|w| w.fruit_level < 0).count();
        outln!(
            "  {:<24} {:>3} workers ({unskilled} new to the fruit), ept {}  {}",
            team.team_leader,
            team.workers.len(),
            hours(team.ept_s),
            fields.join(", ")
        );
        let mut ids: Vec<&str> = team.workers.iter().map(|w| w.worker_id.as_str()).collect();
        ids.sort_unstable();
        let split = splits
            .iter()
            .find(|s| usize::try_from(s.position).ok() == Some(position));
        match split {
            Some(split) => {
                let field_plan =
                    runner_splits::find(db, stored.id, split.position, Detail::FieldPlan)
                        .await?
                        .map(|s| s.field_plan);
                let (_, line) = split::describe(split, field_plan.map(|p| p.finish_s), &ids);
                outln!("  {:<24} {line}", "");
            }
            // A fresh plan has no split at all: said once below rather than for every team.
            None if !splits.is_empty() => outln!(
                "  {:<24} Runner split: not run yet (harvest simulate --plan-date {} --team {:?} --store).",
                "",
                plan.date,
                team.team_leader
            ),
            None => {}
        }
    }
    if splits.is_empty() {
        outln!(
            "No runner split run yet: harvest simulate --plan-date {} --team LEADER --store, or the plan page.",
            plan.date
        );
    }
    outln!(
        "{}",
        metrics_line(&plan.metrics, stored.previous_metrics.as_ref())
    );
    if let Some(note) = planner::method_note(plan.method, &stored.comparison) {
        outln!("{note}");
    }
    if let Some(change) = &stored.last_move {
        outln!("Last move: {change}");
    }
    for other in stored.comparison.iter().filter(|c| c.method != plan.method) {
        outln!(
            "  by {}: execution time {}, staff time {}, unskilled {:.1} %, max−min ept {}",
            other.method,
            hours(other.metrics.execution_time_s),
            hours(other.metrics.staff_time_s),
            other.metrics.unskilled_pct,
            hours(other.metrics.max_min_ept_s)
        );
    }
    Ok(())
}

fn metrics_line(m: &Metrics, before: Option<&Metrics>) -> String {
    let change = |now: f64, then: fn(&Metrics) -> f64| {
        before.map_or_else(String::new, |b| {
            format!(" ({})", hours_change(now - then(b)))
        })
    };
    let best = match m.gap_to_bound() {
        Some(gap) => format!(
            "at most {} above the best possible {}, ",
            planner::gap_text(gap),
            hours(m.bound_s.unwrap_or(f64::NAN))
        ),
        None => String::new(),
    };
    format!(
        "Execution time {}{} ({best}LP bound {}), staff time {}{}, unskilled {:.1} %, max−min ept {}, \
         mean speed entropy {:.2} bits, minimum-wage top-up £{:.2}",
        hours(m.execution_time_s),
        change(m.execution_time_s, |b| b.execution_time_s),
        hours(m.lower_bound_s),
        hours(m.staff_time_s),
        change(m.staff_time_s, |b| b.staff_time_s),
        m.unskilled_pct,
        hours(m.max_min_ept_s),
        m.mean_speed_entropy,
        m.topup_cost
    )
}
