//! The `harvest` command line: argument parsing (clap) and one small function per command.
//! Commands call the domain and database layers and print either text for a person or,
//! with `--json`, one JSON document for a script.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;

use chrono::NaiveDate;
use clap::{Args, Parser, Subcommand};

use crate::db::Db;
use crate::error::{Error, Result};

/// `println!` for command output that a closed pipe (`harvest … | head`) silently ends,
/// where `println!` would panic.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

/// Prints `value` as one line of JSON on standard output: every command's `--json`.
pub(crate) fn json_line<T: serde::Serialize>(value: &T) -> crate::error::Result<()> {
    let json =
        serde_json::to_string(value).map_err(|e| crate::error::Error::Invalid(e.to_string()))?;
    outln!("{json}");
    Ok(())
}

mod backup;
mod demo;
mod evaluate;
mod export;
mod fleet;
mod import;
mod model;
mod pay;
mod plan;
mod robots;
mod sample_data;
mod simulate;
mod status;
mod today;
mod user;

/// The default database: an SQLite file in the working directory, created on first use.
pub const DEFAULT_DATABASE_URL: &str = "sqlite://harvest.db";

/// Harvest planner: plans tomorrow's picking teams from the farm's tray check-ins.
#[derive(Debug, Parser)]
#[command(name = "harvest", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    /// Database to use: `sqlite://FILE` (created if missing) or `postgres://USER@HOST/DB`.
    #[arg(long, global = true, env = "DATABASE_URL", default_value = DEFAULT_DATABASE_URL)]
    pub database_url: String,

    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// Every command `harvest` has or will have.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Load the sample season (once) into the database and serve the web app.
    Demo(ServeArgs),
    /// Serve the web app on the database as it is.
    Serve(ServeArgs),
    /// Import check-ins, yield estimates, worker lists, field maps or timesheets (CSV, XLSX, XLS, ODS).
    Import(import::ImportArgs),
    /// Build and print the worker model: picking speeds and expertise levels per fruit.
    Model(model::ModelArgs),
    /// Allocate the available workers to tomorrow's teams (RR0–RR3) and store a draft plan.
    Plan(plan::PlanArgs),
    /// Replay a season: score every method's teams against the farm's own, day by day.
    Evaluate(evaluate::EvaluateArgs),
    /// Simulate a team in its field and recommend how many should run rather than pick.
    Simulate(simulate::SimulateArgs),
    /// The season at a glance: the last import, what is stored, the plans, the warnings.
    Status(status::StatusArgs),
    /// The day as it goes: progress per field and team from the check-ins so far, and a re-plan of the rest of the day.
    Today(today::TodayArgs),
    /// Write a date's published plan as CSV or XLSX, one row per member.
    Export(export::ExportArgs),
    /// Compare self-transport, human runners and crop-transport robots (priced at the farm's costs), or size a robot fleet for the season (--season).
    Robots(robots::RobotsArgs),
    /// Each worker's hours, piece pay, minimum wage and top-up per pay period, and the payroll CSV.
    Pay(pay::PayCommandArgs),
    /// Write a synthetic, realistic season of farm files (deterministic for a seed).
    SampleData(SampleDataArgs),
    /// Manage the people who log in to the web app, and their API tokens.
    User(user::UserArgs),
    /// Write a consistent, portable copy of the database to a file (while it serves).
    Backup(backup::BackupArgs),
    /// Restore a backup into an empty database (of either backend).
    Restore(backup::RestoreArgs),
}

/// Options of `demo` and `serve`.
#[derive(Debug, Args)]
pub struct ServeArgs {
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1:3000")]
    pub bind: SocketAddr,
    /// The largest upload accepted, in megabytes (MiB); larger ones are refused with 413.
    #[arg(long, env = "HARVEST_MAX_UPLOAD_MB", default_value_t = 50)]
    pub max_upload_mb: usize,
    /// Mark the session cookie `Secure`: set this when users reach the app over HTTPS.
    #[arg(long, env = "HARVEST_SECURE_COOKIES")]
    pub secure_cookies: bool,
    /// How long the `opt` method may search when a plan is generated, in milliseconds.
    #[arg(
        long,
        value_name = "MS",
        env = "HARVEST_OPT_BUDGET_MS",
        default_value_t = crate::planning::DEFAULT_BUDGET_MS
    )]
    pub opt_budget_ms: u64,
    /// How long a session lasts after logging in, in hours, however busy it is.
    #[arg(long, value_name = "HOURS", env = "HARVEST_SESSION_LIFETIME_H", default_value_t = 168, value_parser = clap::value_parser!(u32).range(1..))]
    pub session_lifetime_h: u32,
    /// How long a session may go unused before it ends, in hours.
    #[arg(long, value_name = "HOURS", env = "HARVEST_SESSION_IDLE_H", default_value_t = 12, value_parser = clap::value_parser!(u32).range(1..))]
    pub session_idle_h: u32,
    /// How long this server trusts a session it checked without asking the database again,
    /// in seconds: the most a logout or a disabled login on another server (or from the
    /// command line) is still let in here. 0 asks the database on every request.
    #[arg(
        long,
        value_name = "SECONDS",
        env = "HARVEST_SESSION_CACHE_S",
        default_value_t = 5
    )]
    pub session_cache_s: u64,
}

impl ServeArgs {
    /// The web server's settings these options ask for.
    pub fn web_config(&self) -> crate::web::WebConfig {
        crate::web::WebConfig {
            max_upload_bytes: self.max_upload_mb.saturating_mul(1 << 20),
            secure_cookies: self.secure_cookies,
            opt_budget: std::time::Duration::from_millis(self.opt_budget_ms),
            session_limits: crate::db::users::SessionLimits {
                lifetime_s: i64::from(self.session_lifetime_h) * 3600,
                idle_s: i64::from(self.session_idle_h) * 3600,
            },
            session_cache_life: std::time::Duration::from_secs(self.session_cache_s),
            ..crate::web::WebConfig::default()
        }
    }
}

/// Options of `sample-data`.
#[derive(Debug, Args)]
pub struct SampleDataArgs {
    /// Folder to write the season into (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Seed for every random choice: the same seed writes the same files.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Number of workers employed over the season.
    #[arg(long, default_value_t = 150)]
    pub workers: usize,
    /// Number of fields.
    #[arg(long, default_value_t = 16)]
    pub fields: usize,
    /// Number of team leaders.
    #[arg(long, default_value_t = 8)]
    pub team_leaders: usize,
    /// Number of picking days.
    #[arg(long, default_value_t = 120)]
    pub days: usize,
    /// First picking day of the season.
    #[arg(long, default_value = "2026-05-04")]
    pub start: NaiveDate,
    /// Number of leading weeks also written as one whole-season `checkins.xlsx` (0 for none).
    #[arg(long, default_value_t = 3)]
    pub xlsx_weeks: usize,
    /// Write into a folder that already has files (files of the same name are replaced).
    #[arg(long)]
    pub force: bool,
    /// Print a JSON summary instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Parses the command line, runs the command and turns the outcome into an exit code.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    // A server logs one line per request (its request id, status and time) unless told
    // otherwise; the other commands speak for themselves and log only warnings.
    init_tracing(if matches!(cli.command, Command::Serve(_)) {
        "info"
    } else {
        "warn"
    });
    let runtime = match tokio::runtime::Runtime::new() {
        Ok(runtime) => runtime,
        Err(error) => {
            eprintln!("harvest: cannot start the async runtime: {error}");
            return ExitCode::FAILURE;
        }
    };
    match runtime.block_on(run(cli)) {
        Ok(code) => code,
        Err(error) => {
            eprintln!("harvest: {error}");
            ExitCode::FAILURE
        }
    }
}

async fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Demo(args) => demo::demo(&cli.database_url, &args).await,
        Command::Serve(args) => demo::serve(&cli.database_url, &args).await,
        Command::SampleData(args) => sample_data::run(&args),
        Command::Import(args) => import::run(&cli.database_url, args).await,
        Command::Model(args) => model::run(&cli.database_url, args).await,
        Command::Plan(args) => plan::run(&cli.database_url, args).await,
        Command::Evaluate(args) => evaluate::run(&cli.database_url, args).await,
        Command::User(args) => user::run(&cli.database_url, args).await,
        Command::Simulate(args) => simulate::run(&cli.database_url, &args).await,
        Command::Status(args) => status::run(&cli.database_url, args).await,
        Command::Export(args) => export::run(&cli.database_url, &args).await,
        Command::Today(args) => today::run(&cli.database_url, &args).await,
        Command::Robots(args) if args.season => fleet::run(&cli.database_url, &args).await,
        Command::Robots(args) => robots::run(&cli.database_url, &args).await,
        Command::Pay(args) => pay::run(&cli.database_url, &args)
            .await
            .map(|()| ExitCode::SUCCESS),
        Command::Backup(args) => backup::backup(&cli.database_url, &args).await,
        Command::Restore(args) => backup::restore(&cli.database_url, &args).await,
    }
}

/// Who the audit trail says made a change from the command line: `cli:` and the operating
/// system's user (`$USER`, else `$LOGNAME`), or `cli` alone when neither is set. The command
/// line has no login of its own: whoever can run it can reach the database anyway.
pub(crate) fn cli_actor() -> String {
    std::env::var("USER")
        .or_else(|_| std::env::var("LOGNAME"))
        .ok()
        .filter(|user| !user.trim().is_empty())
        .map_or_else(|| "cli".to_owned(), |user| format!("cli:{}", user.trim()))
}

/// Connects to the database named on the command line, applying migrations.
pub(crate) async fn connect(database_url: &str) -> Result<Db> {
    Db::connect(database_url)
        .await
        .map_err(|error| match error {
            Error::Database(source) => {
                Error::Invalid(format!("cannot open database {database_url}: {source}"))
            }
            other => other,
        })
}

/// Logs to stderr at `HARVEST_LOG`'s levels, else at `default`.
fn init_tracing(default: &str) {
    use tracing_subscriber::EnvFilter;
    let filter = EnvFilter::try_from_env("HARVEST_LOG").unwrap_or_else(|_| EnvFilter::new(default));
    // A second initialisation (in tests) is harmless; ignore it.
    // Colours only on a terminal: a journal or a log file gets plain `key=value` text.
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_writer(std::io::stderr)
        .try_init();
}
