//! The day as it goes (issue 31): a morning push and then the full day's file stored once,
//! `harvest today` following them, the re-plan and its acceptance reaching the team leaders,
//! the Today page and its API, on both backends.

use std::fmt::Write as _;
use std::path::Path;

use harvest::on_pool;
use serde_json::Value;

use crate::db_test;
use crate::util::{TestDb, harvest, run_ok};

const DAY: &str = "2025-06-10";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write a test file");
    path.display().to_string()
}

/// Ana Horvat's team (W1–W3) picks F1 (200 kg), Dimitar Stan's (W4–W6) F2 (60 kg); a day of
/// history before so that the model knows their speeds.
fn a_farm(dir: &Path) -> Vec<String> {
    let mut history = String::from("WorkerID,FieldID,Weight,Date,Time\n");
    for (worker, field, every) in [
        ("W1", "F1", 10),
        ("W2", "F1", 12),
        ("W3", "F1", 14),
        ("W4", "F2", 10),
        ("W5", "F2", 12),
        ("W6", "F2", 14),
    ] {
        for tray in 0..6 {
            let minutes = 6 * 60 + 20 + tray * every;
            writeln!(
                history,
                "{worker},{field},4000,2025-06-09,{:02}:{:02}",
                minutes / 60,
                minutes % 60
            )
            .unwrap();
        }
    }
    vec![
        write(
            dir,
            "fields.csv",
            "FieldID,Name,Fruit,TeamLeader,Rows,RowLengthM,RowSpacingM,Stations\n\
            F1,North,strawberry,Ana Horvat,10,100,1.5,\nF2,South,strawberry,Dimitar Stan,10,100,1.5,\n",
        ),
        write(
            dir,
            "workers_week_2025-W24.csv",
            "WorkerID,Name,Available\nW1,Olena Popescu,yes\nW2,Radu Wojcik,yes\n\
            W3,Iryna Novak,yes\nW4,Mihai Petrov,yes\nW5,Zofia Patel,yes\nW6,Luis Gheorghe,yes\n",
        ),
        write(dir, "checkins_2025-06-09.csv", &history),
        write(
            dir,
            "yields_2025-06-10.csv",
            "FieldID,Date,EstimatedKg\nF1,2025-06-10,200\nF2,2025-06-10,60\n",
        ),
    ]
}

/// The day's scans up to `until` (minutes after midnight): W1–W3 a 4 kg tray on F1 every 20
/// minutes from 6:20, W4–W6 one on F2 every 30 minutes from 6:30.
fn scans(until: u32) -> String {
    let mut rows = String::from("WorkerID,FieldID,Weight,Date,Time\n");
    for (workers, field, first, every) in [
        (["W1", "W2", "W3"], "F1", 380, 20),
        (["W4", "W5", "W6"], "F2", 390, 30),
    ] {
        let mut at = first;
        while at <= until {
            for worker in workers {
                writeln!(
                    rows,
                    "{worker},{field},4000,{DAY},{:02}:{:02}",
                    at / 60,
                    at % 60
                )
                .unwrap();
            }
            at += every;
        }
    }
    rows
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).expect("JSON")
}

/// The farm imported, the day planned and published, and the morning's push (to 8:00).
async fn a_morning(test: &TestDb, dir: &Path) {
    let mut import = vec!["import"];
    let files = a_farm(dir);
    import.extend(files.iter().map(String::as_str));
    run_ok(test, &import);
    run_ok(test, &["plan", "--date", DAY, "--method", "rr3"]);
    // The teams as the farm runs them: W1–W3 with Ana Horvat, W4–W6 with Dimitar Stan.
    let planned: Vec<(String, String)> = on_pool!(&test.db, pool => {
        sqlx::query_as(
            "SELECT m.worker_id, t.team_leader FROM plan_members m
             JOIN plan_teams t ON t.plan_id = m.plan_id AND t.position = m.team_position",
        )
        .fetch_all(pool)
        .await
        .unwrap()
    });
    for (worker, leader) in planned {
        let home = if worker.as_str() <= "W3" {
            "Ana Horvat"
        } else {
            "Dimitar Stan"
        };
        if leader != home {
            run_ok(
                test,
                &["plan", "--date", DAY, "--move", &format!("{worker}={home}")],
            );
        }
    }
    run_ok(test, &["plan", "--date", DAY, "--publish"]);
    let morning = write(dir, "checkins_2025-06-10_morning.csv", &scans(8 * 60));
    let pushed = json(&run_ok(test, &["import", "--json", &morning]));
    assert_eq!(pushed["files"][0]["accepted"], 30, "{pushed}");
}

db_test! {
    async fn harvest_today_follows_a_morning_push_and_the_full_day_stores_each_tray_once(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        a_morning(&test, dir.path()).await;

        let day = json(&run_ok(&test, &["today", "--date", DAY, "--json"]));
        assert_eq!(day["at"], "8:00", "the day as far as it was pushed");
        // Ana's team: 18 trays (72 kg) of 200 kg; 9 trays in the last hour: 36 kg/h; 128 kg
        // left at 36 kg/h is 3:33:20 → 11:33.
        let ana = &day["teams"].as_array().unwrap().iter().find(|t| t["team_leader"] == "Ana Horvat").cloned().expect("Ana's team");
        assert_eq!((ana["rate_kg_per_h"].as_f64(), ana["rate_since_start_kg_per_h"].as_f64()), (Some(36.0), Some(36.0)));
        assert_eq!(ana["projected_finish"], "11:33", "{ana}");
        assert_eq!(ana["present"], serde_json::json!(["W1", "W2", "W3"]));
        let f1 = &day["fields"][0];
        assert_eq!((f1["field_id"].as_str(), f1["picked_kg"].as_f64(), f1["remaining_kg"].as_f64()), (Some("F1"), Some(72.0), Some(128.0)));
        // Dimitar's: 12 trays (48 kg) of 60; 24 kg in the last hour; 12 kg left → 8:30.
        let dimitar = &day["teams"].as_array().unwrap().iter().find(|t| t["team_leader"] == "Dimitar Stan").cloned().expect("Dimitar's team");
        assert_eq!(dimitar["projected_finish"], "8:30", "{dimitar}");
        assert_eq!(day["moves"], serde_json::json!([]));
        assert_eq!(day["projected_end_before"], "11:33");

        // No moves allowed: nothing proposed, the end unchanged.
        let none = json(&run_ok(&test, &["today", "--date", DAY, "--replan", "--max-moves", "0", "--json"]));
        assert_eq!(none["moves"], serde_json::json!([]));
        assert_eq!(none["projected_end_before"], none["projected_end_after"]);
        // The re-plan sends Dimitar's pickers, whose field is nearly done, to Ana's: never all
        // of them, and the day ends sooner.
        let replan = json(&run_ok(&test, &["today", "--date", DAY, "--replan", "--json"]));
        let moves = replan["moves"].as_array().expect("moves");
        assert!((1..=2).contains(&moves.len()), "{replan}");
        for m in moves {
            assert_eq!((m["from"].as_str(), m["to"].as_str()), (Some("Dimitar Stan"), Some("Ana Horvat")), "{m}");
        }
        let (before, after) = (replan["replan"]["end_before_s"].as_u64().unwrap(), replan["replan"]["end_after_s"].as_u64().unwrap());
        assert!(after + 60 <= before, "{replan}");
        let text = run_ok(&test, &["today", "--date", DAY, "--replan"]);
        assert!(text.contains("re-plan: Move ") && text.contains("from Dimitar Stan's team to Ana Horvat's: the day ends"), "{text}");

        // The full day's file later: the morning's 30 rows are recognised, the rest stored.
        let full = write(dir.path(), "checkins_2025-06-10.csv", &scans(11 * 60));
        let summary = json(&run_ok(&test, &["import", "--json", &full]));
        assert_eq!((summary["files"][0]["duplicates"].as_u64(), summary["files"][0]["accepted"].as_u64()), (Some(30), Some(45)), "{summary}");
        let stored: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COUNT(*) FROM check_ins WHERE date = '2025-06-10'").fetch_one(pool).await.unwrap()
        });
        assert_eq!(stored, 30 + 45);
        // The morning as it was can still be read.
        let again = json(&run_ok(&test, &["today", "--date", DAY, "--at", "08:00", "--json"]));
        assert_eq!(again["teams"], day["teams"]);
        // Dimitar's field is picked past its 60 kg: the estimate grows and nothing is negative.
        let late = json(&run_ok(&test, &["today", "--date", DAY, "--json"]));
        let f2 = late["fields"].as_array().unwrap().iter().find(|f| f["field_id"] == "F2").cloned().unwrap();
        assert_eq!(f2["estimate_grew"], true, "{f2}");
        assert!(f2["remaining_kg"].as_f64().unwrap() >= 0.0);
        let bad = harvest(&test.url, &["today", "--date", DAY, "--at", "25:00"]);
        assert_eq!(bad.status.code(), Some(2), "{}", String::from_utf8_lossy(&bad.stderr));
    }
}

db_test! {
    async fn a_manager_accepts_the_re_plan_and_the_moved_workers_team_leader_sees_them(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        a_morning(&test, dir.path()).await;
        let published: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT id FROM plans WHERE status = 'published'").fetch_one(pool).await.unwrap()
        });
        let app = crate::web::TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let overview = manager.get(app.url("/")).send().await.expect("GET").text().await.expect("page");
        assert!(overview.contains(&format!("href=\"/today/{DAY}\"")), "the overview links the day under way");
        let page = manager.get(app.url(&format!("/today/{DAY}"))).send().await.expect("GET").text().await.expect("page");
        assert!(page.contains("Today: 2025-06-10 at 8:00") && page.contains("id=\"today-teams\""), "{page}");
        assert!(page.contains("<svg"), "the chart of picked kg: {page}");
        let page = manager.get(app.url(&format!("/today/{DAY}?at=8:00&replan=1&max_moves=5"))).send().await.expect("GET").text().await.expect("page");
        assert!(page.contains("id=\"replan-summary\"") && page.contains("from Dimitar Stan&#39;s team to Ana Horvat&#39;s"), "{page}");
        assert!(page.contains("id=\"accept-form\""), "{page}");
        // The API gives the CLI's document.
        let token = app.api_token(harvest::db::users::Role::Manager).await;
        let api: Value = reqwest::Client::new().get(app.url(&format!("/api/v1/today/{DAY}?replan=1&max_moves=5")))
            .bearer_auth(&token).send().await.expect("GET").json().await.expect("JSON");
        let cli = json(&run_ok(&test, &["today", "--date", DAY, "--replan", "--max-moves", "5", "--json"]));
        assert_eq!(api, cli);

        // A move to a team not in the plan changes nothing, and says so.
        let refused = manager.post(app.url(&format!("/today/{DAY}/accept")))
            .form(&[("at", "8:00"), ("moves", "[[\"W4\",\"Nobody\"]]")]).send().await.expect("POST");
        assert_eq!(refused.status(), reqwest::StatusCode::UNPROCESSABLE_ENTITY);
        assert!(refused.text().await.expect("page").contains("has no team of Nobody: nothing was changed"));
        let plans: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COUNT(*) FROM plans").fetch_one(pool).await.unwrap()
        });
        assert_eq!(plans, 1);

        // Accepting the proposal publishes a new version; the earlier one is kept, superseded.
        let moved: Vec<String> = cli["moves"].as_array().unwrap().iter().map(|m| m["worker_id"].as_str().unwrap().to_owned()).collect();
        let pairs: Vec<(String, String)> = moved.iter().map(|w| (w.clone(), "Ana Horvat".to_owned())).collect();
        let accepted = manager.post(app.url(&format!("/today/{DAY}/accept")))
            .form(&[("at", "8:00"), ("moves", serde_json::to_string(&pairs).unwrap().as_str())]).send().await.expect("POST");
        assert_eq!(accepted.status(), reqwest::StatusCode::SEE_OTHER, "{}", accepted.text().await.unwrap_or_default());
        let to = accepted.headers()["location"].to_str().unwrap().to_owned();
        assert!(to.starts_with(&format!("/today/{DAY}?at=8:00&accepted=")), "{to}");
        let statuses: Vec<(i64, String)> = on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT id, status FROM plans ORDER BY id").fetch_all(pool).await.unwrap()
        });
        assert_eq!(statuses.len(), 2);
        assert_eq!(statuses[0], (published, "superseded".to_owned()));
        assert_eq!(statuses[1].1, "published");
        let shown = manager.get(app.url(&to)).send().await.expect("GET").text().await.expect("page");
        assert!(shown.contains("id=\"accepted\""), "{shown}");
        let audit: Vec<(String, String)> = on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT action, detail FROM audit_events WHERE action = 'replan'").fetch_all(pool).await.unwrap()
        });
        assert_eq!(audit.len(), 1);
        assert!(audit[0].1.contains(&format!("plan #{published} superseded")) && audit[0].1.contains("to Ana Horvat"), "{audit:?}");
        // Ana Horvat, leading the team the workers joined, sees them on her page.
        let ana = app.team_leader("Ana Horvat").await;
        let team = ana.get(app.url("/team")).send().await.expect("GET").text().await.expect("page");
        let names = [("W4", "Mihai Petrov"), ("W5", "Zofia Patel"), ("W6", "Luis Gheorghe")];
        for worker in &moved {
            let name = names.iter().find(|(id, _)| id == worker).map(|(_, n)| *n).unwrap();
            assert!(team.contains(name), "{name} on Ana's page: {team}");
        }
        // The accepted moves count at once: a re-plan now does not propose them again.
        let after = json(&run_ok(&test, &["today", "--date", DAY, "--replan", "--json"]));
        for m in after["moves"].as_array().unwrap() {
            assert!(!moved.contains(&m["worker_id"].as_str().unwrap().to_owned()), "{after}");
        }
        let ana_now = after["teams"].as_array().unwrap().iter().find(|t| t["team_leader"] == "Ana Horvat").cloned().unwrap();
        assert_eq!(ana_now["present"].as_array().unwrap().len(), 3 + moved.len(), "{ana_now}");
    }
}
