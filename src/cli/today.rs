//! `harvest today --date D`: the day as it goes, from the check-ins pushed so far, and a
//! re-plan of the rest of it (`crate::today`).

use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;

use crate::db::settings;
use crate::error::{Error, Result};
use crate::today::{self, Today, TodayReplan, clock};

/// Options of `today`.
#[derive(Debug, Args)]
pub struct TodayArgs {
    /// The picking date.
    #[arg(long, value_name = "D")]
    pub date: NaiveDate,
    /// The moment to read the day at, HH:MM (default: the latest scan stored for the date).
    #[arg(long, value_name = "HH:MM", value_parser = parse_clock)]
    pub at: Option<u32>,
    /// Re-plan the rest of the day: the fewest moves between teams that bring its end
    /// forward most.
    #[arg(long)]
    pub replan: bool,
    /// With --replan: the most workers it may move (at most 200).
    #[arg(long, value_name = "N", default_value_t = 20, requires = "replan", value_parser = parse_moves)]
    pub max_moves: usize,
    /// With --replan: the minutes a move between fields loses (default: the farm's setting,
    /// else 15).
    #[arg(long, value_name = "MINUTES", requires = "replan")]
    pub move_minutes: Option<u32>,
    /// With --replan: accept its moves, publishing the plan's new version (the earlier one is
    /// kept, superseded); the moved workers' team leaders see it on their pages.
    #[arg(long, requires = "replan")]
    pub accept: bool,
    /// Print one JSON document instead of text: {"date", "at", "fields", "teams", "moves",
    /// "projected_end_before", "projected_end_after", …}. Without --replan there are no moves
    /// and both ends are the latest team's projected finish at its observed rate; with it, the
    /// re-plan's ends at the speeds updated with today's trays.
    #[arg(long)]
    pub json: bool,
}

fn parse_moves(text: &str) -> std::result::Result<usize, String> {
    text.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| *n <= today::MOST_MOVES)
        .ok_or_else(|| {
            format!(
                "'{text}' is not a number of moves from 0 to {}",
                today::MOST_MOVES
            )
        })
}

fn parse_clock(text: &str) -> std::result::Result<u32, String> {
    let bad = || format!("'{text}' is not a time of day: write HH:MM, e.g. 10:30");
    let (h, m) = text.trim().split_once(':').ok_or_else(bad)?;
    let (h, m): (u32, u32) = (h.parse().map_err(|_| bad())?, m.parse().map_err(|_| bad())?);
    (h < 24 && m < 60 && m.to_string().len() <= 2)
        .then_some(h * 3600 + m * 60)
        .ok_or_else(bad)
}

/// Reads the day, re-plans and accepts as asked, and prints it.
pub(super) async fn run(database_url: &str, args: &TodayArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    let outcome = read(&db, args).await;
    db.close().await;
    let (day, replan, accepted) = outcome?;
    if args.json {
        print_json(&day, replan.as_ref(), accepted.as_ref())?;
    } else {
        print_text(&day, replan.as_ref(), accepted.as_ref());
    }
    Ok(ExitCode::SUCCESS)
}

type Read = (Today, Option<TodayReplan>, Option<today::Accepted>);

async fn read(db: &crate::db::Db, args: &TodayArgs) -> Result<Read> {
    let day = today::load(db, args.date, args.at).await?;
    if day.teams.is_empty() {
        return Err(Error::Invalid(format!(
            "{} has no plan and no yield estimates: nothing to follow",
            args.date
        )));
    }
    if !args.replan {
        return Ok((day, None, None));
    }
    let minutes = match args.move_minutes {
        Some(m) if m > settings::MOST_MOVE_MINUTES => {
            return Err(Error::Invalid(format!(
                "--move-minutes {m}: a move cannot lose more than {} minutes",
                settings::MOST_MOVE_MINUTES
            )));
        }
        Some(m) => m,
        None => settings::move_minutes(db).await?,
    };
    let replan = today::replan(db, &day, minutes, args.max_moves).await?;
    let accepted = if args.accept {
        if replan.moves.is_empty() {
            return Err(Error::Invalid(format!(
                "{} There is nothing to accept.",
                replan.summary()
            )));
        }
        let moves: Vec<(String, String)> = replan
            .moves
            .iter()
            .map(|m| (m.worker_id.clone(), m.to.clone()))
            .collect();
        Some(today::accept(db, &day, &moves, &super::cli_actor()).await?)
    } else {
        None
    };
    Ok((day, Some(replan), accepted))
}

fn at_clock(s: Option<u32>) -> Option<String> {
    s.map(clock)
}

fn print_json(
    day: &Today,
    replan: Option<&TodayReplan>,
    accepted: Option<&today::Accepted>,
) -> Result<()> {
    super::json_line(&today::Report::of(day, replan, accepted))
}

fn print_text(day: &Today, replan: Option<&TodayReplan>, accepted: Option<&today::Accepted>) {
    let plan = day.plan.as_ref().map_or_else(
        || "no plan: the field map's teams".to_owned(),
        |p| format!("plan #{} ({})", p.plan_id, p.status),
    );
    outln!(
        "{} at {}, {plan}; picking started {}",
        day.date,
        clock(day.at_s),
        clock(day.picking_start_s)
    );
    outln!("fields (estimate / picked / left, kg):");
    for f in &day.fields {
        let grew = if f.estimate_grew {
            format!(
                " (grew from {:.0}: it yields more than estimated)",
                f.planned_kg
            )
        } else {
            String::new()
        };
        outln!(
            "  {:<10} {:<20} {:>8.0} {:>8.0} {:>8.0}{grew}",
            f.field_id,
            f.team_leader,
            f.estimated_kg,
            f.picked_kg,
            f.remaining_kg
        );
    }
    outln!("teams:");
    let never = || "—".to_owned();
    for t in &day.teams {
        outln!(
            "  {}: {} scanned, {} not yet; {:.0} kg/h over the last hour, {:.0} since the start; {:.0} kg left; planned finish {}, projected {}",
            t.team_leader,
            t.present.len(),
            t.absent.len(),
            t.rate_kg_per_h,
            t.rate_since_start_kg_per_h,
            t.remaining_kg,
            at_clock(t.planned_finish_s).unwrap_or_else(never),
            at_clock(t.projected_finish_s).unwrap_or_else(never)
        );
    }
    if let Some(replan) = replan {
        outln!("re-plan: {}", replan.summary());
    }
    if let Some(accepted) = accepted {
        outln!(
            "accepted: plan #{} published in place of #{} (kept, superseded): {}",
            accepted.plan_id,
            accepted.superseded,
            accepted.detail
        );
    }
}
