-- A fifth kind of import, `timesheets` (a time clock's export), and the spells it stores.
ALTER TABLE imports DROP CONSTRAINT imports_kind_check;
ALTER TABLE imports ADD CONSTRAINT imports_kind_check
    CHECK (kind IN ('check_ins', 'yield_estimates', 'workers', 'fields', 'timesheets'));

-- The time clock's spells (src/db/imports/writer.rs): a worker clocked in at `clock_in_s` and out
-- at `clock_out_s` on `date` (seconds after midnight), with `break_min` unpaid minutes inside.
-- A day may hold several spells; they never overlap and a day holds at most 16 hours (the
-- import refuses a row that would break either, naming the spell it meets). An identical row
-- is the same spell: a re-import skips it; `--replace` swaps a date's spells.
CREATE TABLE timesheet_spells (
    worker_id    TEXT NOT NULL REFERENCES workers (id),
    date         DATE NOT NULL,
    clock_in_s   INTEGER NOT NULL CHECK (clock_in_s >= 0 AND clock_in_s < 86400),
    clock_out_s  INTEGER NOT NULL CHECK (clock_out_s > clock_in_s AND clock_out_s < 86400),
    break_min    INTEGER NOT NULL CHECK (break_min >= 0),
    import_id    BIGINT NOT NULL REFERENCES imports (id),
    PRIMARY KEY (worker_id, date, clock_in_s)
);

CREATE INDEX timesheet_spells_date ON timesheet_spells (date);
