-- no-transaction
-- A sixth method, `opt` (RR3 optimised, issue 13), may be stored.
--
-- SQLite cannot change a CHECK constraint in place, so `plans` is rebuilt as in 0005
-- (SQLite's 12-step procedure): foreign keys off, so that dropping the old table does not
-- cascade to its teams, members, fields, absences and splits, then one transaction. The
-- triggers of 0007 on the other tables name `plans` in their bodies: between the drop and the
-- rename that table is missing, which a modern RENAME refuses, so the rename runs in legacy
-- mode (the triggers keep naming `plans`, which is right). The trigger on `plans` itself goes
-- with the old table and is made again.

PRAGMA foreign_keys = OFF;
PRAGMA legacy_alter_table = ON;

BEGIN;

CREATE TABLE plans_rebuilt (
    id                INTEGER PRIMARY KEY AUTOINCREMENT,
    date              TEXT NOT NULL,
    method            TEXT NOT NULL
        CHECK (method IN ('actual', 'rr0', 'rr1', 'rr2', 'rr3', 'opt')),
    status            TEXT NOT NULL CHECK (status IN ('draft', 'published', 'superseded')),
    created_at        TEXT NOT NULL,
    -- The day's metrics (execution_time_s, staff_time_s, …) as a JSON object.
    metrics           TEXT NOT NULL,
    -- Every method's metrics on the same input, as a JSON array of {method, metrics}.
    comparison        TEXT NOT NULL DEFAULT '[]',
    -- The metrics before the last hand move and what it was (NULL until a move).
    previous_metrics  TEXT,
    last_move         TEXT,
    published_at      TEXT,
    version           INTEGER NOT NULL DEFAULT 0
);
INSERT INTO plans_rebuilt (id, date, method, status, created_at, metrics, comparison,
        previous_metrics, last_move, published_at, version)
    SELECT id, date, method, status, created_at, metrics, comparison,
        previous_metrics, last_move, published_at, version FROM plans;
DROP TABLE plans;
ALTER TABLE plans_rebuilt RENAME TO plans;
CREATE INDEX plans_date ON plans (date, status);
CREATE UNIQUE INDEX plans_one_published ON plans (date) WHERE status = 'published';

CREATE TRIGGER plans_version AFTER UPDATE OF date, method, status, created_at, metrics,
    comparison, previous_metrics, last_move, published_at ON plans
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.id;
END;

COMMIT;

PRAGMA legacy_alter_table = OFF;
PRAGMA foreign_keys = ON;
