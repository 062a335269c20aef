-- Background jobs (a team's runner split or transport comparison, a season review), claimed
-- here so that several servers on one database run each job once and all show its progress
-- (src/jobs.rs). SQLite serves from one process, but uses the same table: one code path.
-- The results stay where each job stores them (runner_splits, transport_comparisons); a row
-- holds the job's state, progress and failure.

CREATE TABLE jobs (
    -- What the job computes, e.g. `runners/PLAN/POSITION`: one row per key, replaced when the
    -- job is run again.
    key             TEXT PRIMARY KEY,
    state           TEXT NOT NULL CHECK (state IN ('queued', 'running', 'finished', 'failed')),
    -- Steps finished of steps in all (0 of 0 while unknown), written at most every 250 ms.
    done            BIGINT NOT NULL DEFAULT 0,
    total           BIGINT NOT NULL DEFAULT 0,
    -- The server process that claimed it (host, process id and a random part).
    claimed_by      TEXT NOT NULL,
    -- How many times the key was claimed: each claim is one run.
    claims          BIGINT NOT NULL DEFAULT 1,
    -- Seconds since the Unix epoch of the claimant's last sign of life; a queued or running job
    -- whose heartbeat is a minute old is taken as abandoned and may be claimed again.
    heartbeat_at    BIGINT NOT NULL,
    -- Why it failed, for the user.
    error           TEXT,
    started_at      TEXT NOT NULL,
    finished_at     TEXT
);
