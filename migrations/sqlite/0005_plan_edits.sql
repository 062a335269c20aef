-- no-transaction
-- What a plan was planned from (the manager's edited yields and team leaders per field, the
-- absences), the other methods' metrics beside it, the metrics before the last hand move, and
-- a third status: a published plan that a later publication of its date replaced.
--
-- SQLite cannot change a CHECK constraint in place, so `plans` is rebuilt (SQLite's
-- documented 12-step procedure): foreign keys off, so that dropping the old table does not
-- cascade to plan_teams / plan_members, then one transaction for the rebuild.

PRAGMA foreign_keys = OFF;

BEGIN;

CREATE TABLE plans_rebuilt (
    id                INTEGER PRIMARY KEY AUTOINCREMENT,
    date              TEXT NOT NULL,
    method            TEXT NOT NULL CHECK (method IN ('actual', 'rr0', 'rr1', 'rr2', 'rr3')),
    status            TEXT NOT NULL CHECK (status IN ('draft', 'published', 'superseded')),
    created_at        TEXT NOT NULL,
    -- The day's metrics (execution_time_s, staff_time_s, …) as a JSON object.
    metrics           TEXT NOT NULL,
    -- Every method's metrics on the same input, as a JSON array of {method, metrics}.
    comparison        TEXT NOT NULL DEFAULT '[]',
    -- The metrics before the last hand move and what it was (NULL until a move).
    previous_metrics  TEXT,
    last_move         TEXT,
    published_at      TEXT
);
INSERT INTO plans_rebuilt (id, date, method, status, created_at, metrics)
    SELECT id, date, method, status, created_at, metrics FROM plans;
DROP TABLE plans;
ALTER TABLE plans_rebuilt RENAME TO plans;
CREATE INDEX plans_date ON plans (date, status);

-- At most one published plan per date (a second publication supersedes the first).
CREATE UNIQUE INDEX plans_one_published ON plans (date) WHERE status = 'published';

CREATE TABLE plan_fields (
    plan_id            INTEGER NOT NULL REFERENCES plans (id) ON DELETE CASCADE,
    field_id           TEXT NOT NULL,
    fruit              TEXT NOT NULL,
    team_leader        TEXT NOT NULL,
    estimated_yield_g  INTEGER NOT NULL CHECK (estimated_yield_g >= 0),
    PRIMARY KEY (plan_id, field_id)
);

CREATE TABLE plan_absences (
    plan_id    INTEGER NOT NULL REFERENCES plans (id) ON DELETE CASCADE,
    worker_id  TEXT NOT NULL,
    PRIMARY KEY (plan_id, worker_id)
);

COMMIT;

PRAGMA foreign_keys = ON;
