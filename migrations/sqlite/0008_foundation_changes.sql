-- no-transaction
-- Two changes once made by editing 0001_foundation.sql in place, against the rule in
-- migrations/README.md (a database made before the edits failed its checksum); 0001 is back
-- as it was first applied, and the changes are here:
-- * check_ins loses its per-worker index, for the speed of the nightly import (ab33a57);
-- * a field needs review until a field map describes it, so `needs_review` defaults to TRUE
--   (a field first seen in check-ins or yield estimates is inserted by id alone; 45a021d).
-- Both are written so that a database whose 0001 already had them ends the same.
--
-- SQLite cannot change a column's default: `fields` is rebuilt. check_ins and yield_estimates
-- reference it, and swapping a referenced table is only possible with foreign keys off, which
-- SQLite allows only outside a transaction: hence `no-transaction` above and one explicit
-- transaction here.
PRAGMA foreign_keys = OFF;
BEGIN;
CREATE TABLE fields_rebuilt (
    id              TEXT PRIMARY KEY NOT NULL,
    name            TEXT,
    -- NULL until someone says which fruit grows here (a field first seen in check-ins).
    fruit           TEXT CHECK (fruit IN ('strawberry', 'raspberry', 'blackberry', 'cherry')),
    team_leader     TEXT,
    rows            INTEGER CHECK (rows > 0),
    row_length_m    REAL CHECK (row_length_m > 0),
    row_spacing_m   REAL CHECK (row_spacing_m > 0),
    -- Packing stations as `x:y` pairs in metres, `;`-separated.
    stations        TEXT,
    -- Set until a field map describes the field (one first seen in check-ins or yield
    -- estimates needs a person to fill it in); the field import clears it.
    needs_review    BOOLEAN NOT NULL DEFAULT TRUE
);
INSERT INTO fields_rebuilt (id, name, fruit, team_leader, rows, row_length_m, row_spacing_m, stations, needs_review)
    SELECT id, name, fruit, team_leader, rows, row_length_m, row_spacing_m, stations, needs_review FROM fields;
DROP TABLE fields;
ALTER TABLE fields_rebuilt RENAME TO fields;
DROP INDEX IF EXISTS check_ins_worker;
COMMIT;
PRAGMA foreign_keys = ON;
