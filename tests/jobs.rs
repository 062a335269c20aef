//! Background jobs claimed in the database (`harvest::jobs`, migration 0014), on both
//! backends: progress read back from the row, one run per key, a slot per process, a panic
//! reported, and a job whose server stopped beating shown as failed and claimed again.

use harvest::jobs::{ABANDONED_AFTER_S, Jobs, Status};
use harvest::on_pool;

use crate::db_test;
use crate::util::TestDb;

/// Waits until the job of `key` shows something other than `unwanted` statuses.
async fn status_once_past(jobs: &Jobs, key: &str, unwanted: &[Option<Status>]) -> Option<Status> {
    loop {
        let status = jobs.status(key).await.expect("status");
        if !unwanted.contains(&status) {
            return status;
        }
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
}

/// The stored claims of `key` (one per run).
async fn claims(test: &TestDb, key: &str) -> i64 {
    on_pool!(&test.db, pool => sqlx::query_scalar("SELECT claims FROM jobs WHERE key = $1")
        .bind(key).fetch_one(pool).await.expect("the job's row"))
}

db_test! {
    async fn a_job_writes_its_progress_to_its_row_then_finishes(test: TestDb) {
        let jobs = Jobs::new(test.db.clone(), 1);
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        assert!(jobs.start("a", |progress| async move {
            progress.set_total(4);
            progress.step();
            wait.await.ok();
            Ok(())
        }).await.expect("claim"));

        let status = status_once_past(&jobs, "a", &[
            Some(Status::Queued),
            Some(Status::Running { done: 0, total: 0 }),
            Some(Status::Running { done: 0, total: 4 }),
        ]).await;

        assert_eq!(status, Some(Status::Running { done: 1, total: 4 }));
        assert_eq!(status.expect("a status").percent(), 25);
        // Another process's view of the same database sees the same row.
        let elsewhere = Jobs::new(test.db.clone(), 1);
        assert_eq!(elsewhere.status("a").await.expect("status"), Some(Status::Running { done: 1, total: 4 }));
        go.send(()).expect("the job waits");
        jobs.wait_idle().await;
        assert_eq!(elsewhere.status("a").await.expect("status"), Some(Status::Finished));
    }
}

db_test! {
    async fn a_key_queued_or_running_on_any_server_is_not_started_again(test: TestDb) {
        let here = Jobs::new(test.db.clone(), 2);
        let there = Jobs::new(test.db.clone(), 2);
        assert_ne!(here.claimant(), there.claimant());
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        assert!(here.start("same", |_| async move {
            wait.await.ok();
            Ok(())
        }).await.expect("claim"));

        assert!(!here.start("same", |_| async { Err("must not run".into()) }).await.expect("claim"));
        assert!(!there.start("same", |_| async { Err("must not run".into()) }).await.expect("claim"));

        assert_eq!(claims(&test, "same").await, 1);
        go.send(()).expect("the job waits");
        here.wait_idle().await;
        assert_eq!(there.status("same").await.expect("status"), Some(Status::Finished));
        // A finished key is run again when asked, by whichever server is asked.
        assert!(there.start("same", |_| async { Err("bad seed".into()) }).await.expect("claim"));
        there.wait_idle().await;
        assert_eq!(
            here.status("same").await.expect("status"),
            Some(Status::Failed { message: "bad seed".into() })
        );
        assert_eq!(claims(&test, "same").await, 2);
    }
}

db_test! {
    async fn jobs_beyond_the_concurrency_wait_their_turn_queued(test: TestDb) {
        let jobs = Jobs::new(test.db.clone(), 1);
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        jobs.start("first", |_| async move {
            wait.await.ok();
            Ok(())
        }).await.expect("claim");
        // The first runs before the second is asked for (the two spawned tasks could
        // otherwise take the one slot in either order).
        status_once_past(&jobs, "first", &[Some(Status::Queued)]).await;
        jobs.start("second", |_| async { Ok(()) }).await.expect("claim");

        assert_eq!(jobs.status("second").await.expect("status"), Some(Status::Queued));
        go.send(()).expect("the job waits");
        jobs.wait_idle().await;
        assert_eq!(jobs.status("second").await.expect("status"), Some(Status::Finished));
    }
}

db_test! {
    async fn a_panicking_job_is_reported_as_failed(test: TestDb) {
        let jobs = Jobs::new(test.db.clone(), 1);

        jobs.start("boom", |_| async { panic!("a bug") }).await.expect("claim");
        jobs.wait_idle().await;

        assert!(matches!(jobs.status("boom").await.expect("status"), Some(Status::Failed { .. })));
        assert_eq!(jobs.status("never").await.expect("status"), None);
    }
}

db_test! {
    async fn a_job_whose_server_stopped_beating_is_shown_failed_and_claimed_again(test: TestDb) {
        let jobs = Jobs::new(test.db.clone(), 1);
        let now = harvest::db::now().unix_s();
        // A job claimed by a server that died: running, its heartbeat a little over the limit.
        on_pool!(&test.db, pool => sqlx::query(
            "INSERT INTO jobs (key, state, done, total, claimed_by, claims, heartbeat_at, started_at)
             VALUES ('runners/1/0', 'running', 3, 14, 'gone/1/0', 1, $1, '2026-06-05T18:00:00Z'),
                    ('runners/1/1', 'running', 3, 14, 'alive/1/0', 1, $2, '2026-06-05T18:00:00Z')")
            .bind(now - ABANDONED_AFTER_S - 5)
            .bind(now)
            .execute(pool).await.expect("arrange the jobs").rows_affected());

        let abandoned = jobs.status("runners/1/0").await.expect("status");
        let alive = jobs.status("runners/1/1").await.expect("status");

        assert!(
            matches!(&abandoned, Some(Status::Failed { message }) if message.contains("stopped")),
            "{abandoned:?}"
        );
        assert_eq!(alive, Some(Status::Running { done: 3, total: 14 }));
        assert!(!jobs.start("runners/1/1", |_| async { Ok(()) }).await.expect("claim"));
        assert!(jobs.start("runners/1/0", |_| async { Ok(()) }).await.expect("claim"));
        jobs.wait_idle().await;
        assert_eq!(jobs.status("runners/1/0").await.expect("status"), Some(Status::Finished));
        assert_eq!(claims(&test, "runners/1/0").await, 2);
        let statuses = jobs.statuses("runners/1/").await.expect("statuses");
        assert_eq!(statuses.len(), 2);
    }
}

db_test! {
    async fn of_two_servers_claiming_one_new_key_at_once_exactly_one_runs_it(test: TestDb) {
        let one = Jobs::new(harvest::db::Db::open(&test.url).await.expect("a pool"), 1);
        let other = Jobs::new(harvest::db::Db::open(&test.url).await.expect("a pool"), 1);

        // Neither job may end before both claims are in: a finished key may be run again.
        let (go, wait) = tokio::sync::watch::channel(false);
        let job = |mut wait: tokio::sync::watch::Receiver<bool>| {
            move |_| async move {
                wait.wait_for(|go| *go).await.ok();
                Ok(())
            }
        };

        let (first, second) = tokio::join!(
            one.start("runners/7/0", job(wait.clone())),
            other.start("runners/7/0", job(wait)),
        );

        let started = [first.expect("claim"), second.expect("claim")];
        assert_eq!(started.iter().filter(|s| **s).count(), 1, "{started:?}");
        go.send(true).expect("a job waits");
        one.wait_idle().await;
        other.wait_idle().await;
        assert_eq!(claims(&test, "runners/7/0").await, 1);
        let keys = ["runners/7/0".to_owned(), "runners/7/1".to_owned()];
        let statuses = one.statuses_of(&keys).await.expect("statuses");
        assert_eq!(statuses.len(), 1);
        assert_eq!(statuses["runners/7/0"], Status::Finished);
    }
}

db_test! {
    async fn a_followed_job_says_its_time_left_at_its_pace_since_it_left_the_queue(test: TestDb) {
        let jobs = Jobs::new(test.db.clone(), 1);
        let now = harvest::db::now().unix_s();
        let at = |s: i64| chrono::DateTime::from_timestamp(s, 0).expect("time").format("%Y-%m-%dT%H:%M:%SZ").to_string();
        // 10 of 40 steps in the 20 s since it started running: 60 s left at that pace.
        on_pool!(&test.db, pool => sqlx::query(
            "INSERT INTO jobs (key, state, done, total, claimed_by, claims, heartbeat_at, started_at)
             VALUES ('a', 'running', 10, 40, 'alive/1/0', 1, $1, $2),
                    ('b', 'running', 0, 40, 'alive/1/0', 1, $1, $2),
                    ('c', 'queued', 0, 0, 'alive/1/0', 1, $1, $2)")
            .bind(now).bind(at(now - 20))
            .execute(pool).await.expect("arrange the jobs").rows_affected());

        let followed = jobs.followed(&["a".into(), "b".into(), "c".into(), "never".into()]).await.expect("followed");
        let left: Vec<Option<u64>> = followed.iter().map(|f| f.as_ref().and_then(|f| f.left_s)).collect();

        // Within a second or two: the clock moved on between the insert and the read.
        assert!(matches!(left[0], Some(60..=63)), "{left:?}");
        assert_eq!(left[1..], [None, None, None], "no step done, queued, never claimed");
        assert!(followed[3].is_none());

        // A job's running time starts when it leaves the queue, not when it was claimed: `d`
        // waits behind `blocker` for the one slot, its claim made to look old meanwhile.
        let (free, blocked) = tokio::sync::oneshot::channel::<()>();
        jobs.start("blocker", |_| async move {
            blocked.await.ok();
            Ok(())
        }).await.expect("claim");
        status_once_past(&jobs, "blocker", &[Some(Status::Queued)]).await;
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        jobs.start("d", |progress| async move {
            progress.set_total(2);
            wait.await.ok();
            Ok(())
        }).await.expect("claim");
        let aged = on_pool!(&test.db, pool => sqlx::query("UPDATE jobs SET started_at = '2026-01-01T00:00:00Z' WHERE key = 'd' AND state = 'queued'")
            .execute(pool).await.expect("age the claim").rows_affected());
        assert_eq!(aged, 1, "d left the queue with the slot taken");
        free.send(()).expect("the blocker waits");
        status_once_past(&jobs, "d", &[Some(Status::Queued), Some(Status::Running { done: 0, total: 0 })]).await;
        let started: String = on_pool!(&test.db, pool => sqlx::query_scalar("SELECT started_at FROM jobs WHERE key = 'd'")
            .fetch_one(pool).await.expect("the row"));
        go.send(()).expect("the job waits");
        jobs.wait_idle().await;
        assert!(started.as_str() > "2026-06-01", "started_at kept the claim's time: {started}");
    }
}
