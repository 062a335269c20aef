-- no-transaction
-- A fifth kind of import, `timesheets` (a time clock's export), and the spells it stores.
--
-- SQLite cannot change a CHECK constraint in place, so `imports` is rebuilt as `plans` was in
-- 0010: foreign keys off, so that dropping the old table does not cascade to the rows that
-- name their import, then one transaction. No trigger names `imports`.
PRAGMA foreign_keys = OFF;

BEGIN;

CREATE TABLE imports_rebuilt (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    file_name     TEXT NOT NULL,
    sha256        TEXT NOT NULL,
    kind          TEXT NOT NULL
        CHECK (kind IN ('check_ins', 'yield_estimates', 'workers', 'fields', 'timesheets')),
    replace       BOOLEAN NOT NULL DEFAULT FALSE,
    rows_read     INTEGER NOT NULL DEFAULT 0,
    accepted      INTEGER NOT NULL DEFAULT 0,
    duplicates    INTEGER NOT NULL DEFAULT 0,
    rejected      INTEGER NOT NULL DEFAULT 0,
    replaced      INTEGER NOT NULL DEFAULT 0,
    started_at    TEXT NOT NULL,
    finished_at   TEXT
);
INSERT INTO imports_rebuilt (id, file_name, sha256, kind, replace, rows_read, accepted,
        duplicates, rejected, replaced, started_at, finished_at)
    SELECT id, file_name, sha256, kind, replace, rows_read, accepted,
        duplicates, rejected, replaced, started_at, finished_at FROM imports;
DROP TABLE imports;
ALTER TABLE imports_rebuilt RENAME TO imports;
CREATE INDEX imports_sha256 ON imports (sha256);

-- The time clock's spells (src/db/imports/writer.rs): a worker clocked in at `clock_in_s` and out
-- at `clock_out_s` on `date` (seconds after midnight), with `break_min` unpaid minutes inside.
-- A day may hold several spells; they never overlap and a day holds at most 16 hours (the
-- import refuses a row that would break either, naming the spell it meets). An identical row
-- is the same spell: a re-import skips it; `--replace` swaps a date's spells.
CREATE TABLE timesheet_spells (
    worker_id    TEXT NOT NULL REFERENCES workers (id),
    date         TEXT NOT NULL,
    clock_in_s   INTEGER NOT NULL CHECK (clock_in_s >= 0 AND clock_in_s < 86400),
    clock_out_s  INTEGER NOT NULL CHECK (clock_out_s > clock_in_s AND clock_out_s < 86400),
    break_min    INTEGER NOT NULL CHECK (break_min >= 0),
    import_id    INTEGER NOT NULL REFERENCES imports (id),
    PRIMARY KEY (worker_id, date, clock_in_s)
);

CREATE INDEX timesheet_spells_date ON timesheet_spells (date);

COMMIT;

PRAGMA foreign_keys = ON;
