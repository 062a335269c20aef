//! `harvest demo` and `harvest serve`.

use std::path::PathBuf;
use std::process::ExitCode;

use super::ServeArgs;
use crate::db::users::{Login, NewUser, Role};
use crate::db::{Db, stats};
use crate::error::{Error, Result};
use crate::import::{ImportOptions, data_files_in, import_file};
use crate::web::{self, AppState};

/// Serves the web app on the database as it is.
pub(super) async fn serve(database_url: &str, args: &ServeArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    serve_db(db, database_url, args).await
}

/// Loads the sample season into the database once (a second run reuses it), creates the
/// demo users once, then serves.
pub(super) async fn demo(database_url: &str, args: &ServeArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    let imports = stats::count(&db, "imports").await?;
    if imports == 0 {
        load_sample_season(&db).await?;
    } else {
        outln!("Using the data already in {database_url} ({imports} imports).");
    }
    create_demo_users(&db).await?;
    serve_db(db, database_url, args).await
}

/// The demo's manager login.
const DEMO_MANAGER: &str = "demo-manager";

/// The demo's team-leader login.
const DEMO_TEAM_LEADER: &str = "demo-leader";

/// Creates a demo manager and a demo team leader (bound to the first field's team leader)
/// when the database has no users, and prints their passwords; they are shown only then.
async fn create_demo_users(db: &Db) -> Result<()> {
    let users = stats::count(db, "users").await?;
    if users > 0 {
        outln!(
            "Log in as {DEMO_MANAGER} or {DEMO_TEAM_LEADER} with the passwords printed on the first run (or add a user with `harvest user add`)."
        );
        return Ok(());
    }
    let manager = Login::parse(DEMO_MANAGER)?;
    let new = NewUser {
        login: &manager,
        role: Role::Manager,
        team_leader: None,
        language: None,
    };
    let (user, password) = super::user::add(db, new, None).await?;
    super::user::print_created(&user, password.as_deref());
    let team_leader = stats::first_team_leader(db).await?;
    match team_leader {
        Some(name) => {
            let login = Login::parse(DEMO_TEAM_LEADER)?;
            let new = NewUser {
                login: &login,
                role: Role::TeamLeader,
                team_leader: Some(&name),
                language: None,
            };
            let (user, password) = super::user::add(db, new, None).await?;
            super::user::print_created(&user, password.as_deref());
        }
        None => outln!("No field names a team leader, so no demo team leader was created."),
    }
    Ok(())
}

async fn serve_db(db: Db, database_url: &str, args: &ServeArgs) -> Result<ExitCode> {
    let listener = web::bind(args.bind).await?;
    let address = listener
        .local_addr()
        .map_err(|e| Error::io("listener", e))?;
    outln!(
        "Harvest planner is serving http://{address}/ (database {database_url}); Ctrl-C stops it."
    );
    web::serve(
        listener,
        AppState::with_config(db.clone(), args.web_config()),
    )
    .await?;
    db.close().await;
    Ok(ExitCode::SUCCESS)
}

/// The committed sample season: beside the working directory when run from a checkout,
/// else beside the sources the binary was built from.
fn sample_season_dir() -> Option<PathBuf> {
    [
        PathBuf::from("sample_data/season"),
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("sample_data/season"),
    ]
    .into_iter()
    .find(|dir| dir.is_dir())
}

async fn load_sample_season(db: &Db) -> Result<()> {
    let dir = sample_season_dir().ok_or_else(|| {
        Error::Invalid("the sample season (sample_data/season) is missing; run `harvest sample-data --out sample_data/season`".into())
    })?;
    let options = ImportOptions {
        actor: super::cli_actor(),
        ..ImportOptions::default()
    };
    let all = data_files_in(&dir, &options.read)?;
    let tomorrow = last_yield_date(&all);
    let (files, held_back): (Vec<PathBuf>, Vec<PathBuf>) = all.into_iter().partition(|path| {
        tomorrow
            .as_deref()
            .is_none_or(|date| !is_file_of(path, date))
    });
    outln!(
        "Loading the sample season from {} ({} files)…",
        dir.display(),
        files.len()
    );
    let (mut accepted, mut rejected) = (0, 0);
    for path in &files {
        let summary = import_file(db, path, &options, &|_| {})
            .await
            .map_err(|e| Error::Invalid(e.to_string()))?;
        accepted += summary.accepted;
        rejected += summary.rejected;
    }
    let model = crate::db::worker_model::rebuild(db).await?;
    outln!(
        "Loaded {accepted} rows ({rejected} rejected); modelled {} worker–fruit pairs.",
        model.details().len()
    );
    if let Some(date) = tomorrow {
        let names: Vec<String> = held_back
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        let morning = morning_push_of(&date);
        let under_way = if names.contains(&morning) {
            format!(
                " After planning and publishing it, upload {morning} (the packhouse's push of \
                 the trays scanned by 10:00) to see the day under way on the Today page \
                 (/today); checkins_{date}.csv closes the day."
            )
        } else {
            String::new()
        };
        outln!(
            "The season's last day, {date}, is left as \"tomorrow\": upload its evening sheet \
             (yields_{date}.csv in {}) on the Imports page, then plan it.{under_way} \
             Not loaded: {}.",
            dir.display(),
            names.join(", ")
        );
    }
    Ok(())
}

/// The morning push of `date`'s check-ins that `harvest sample-data` writes for the season's
/// last day: the trays scanned up to 10:00, the first rows of that day's full file.
fn morning_push_of(date: &str) -> String {
    format!("checkins_{date}_morning.csv")
}

/// The last date with an evening sheet (`yields_D.csv`) among `files`: the demo leaves that
/// day's sheet, check-ins (the full day's and the morning push) and timesheet out, so that the
/// person trying it imports "tomorrow's" yields and plans the day, as a farm manager would, and
/// then pushes the morning's check-ins to see the day under way.
fn last_yield_date(files: &[PathBuf]) -> Option<String> {
    files
        .iter()
        .filter_map(|path| path.file_name()?.to_str())
        .filter_map(|name| name.strip_prefix("yields_")?.strip_suffix(".csv"))
        .max()
        .map(str::to_owned)
}

/// Whether `path` is that date's evening sheet, check-ins (the full day's or the morning
/// push) or timesheet.
fn is_file_of(path: &std::path::Path, date: &str) -> bool {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default();
    [
        format!("yields_{date}.csv"),
        format!("checkins_{date}.csv"),
        morning_push_of(date),
        format!("timesheet_{date}.csv"),
    ]
    .iter()
    .any(|file| file == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_demo_holds_back_every_file_of_the_committed_seasons_last_day() {
        let dir = sample_season_dir().expect("the committed sample season");
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .expect("the sample season")
            .map(|entry| entry.expect("an entry").path())
            .filter(|path| path.is_file())
            .collect();
        files.sort();
        let date = last_yield_date(&files).expect("a last day");
        let held_back: Vec<String> = files
            .iter()
            .filter(|path| is_file_of(path, &date))
            .map(|path| path.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(
            held_back,
            [
                format!("checkins_{date}.csv"),
                morning_push_of(&date),
                format!("timesheet_{date}.csv"),
                format!("yields_{date}.csv"),
            ]
        );
    }
}
