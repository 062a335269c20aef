-- Workers, fields, the raw records a farm sends, and the record of every import.

CREATE TABLE workers (
    id          TEXT PRIMARY KEY NOT NULL,
    name        TEXT,
    active      BOOLEAN NOT NULL DEFAULT TRUE,
    created_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);

CREATE TABLE fields (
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
    -- Set when the field was created from a check-in and needs a person to fill it in.
    needs_review    BOOLEAN NOT NULL DEFAULT FALSE
);

CREATE TABLE imports (
    id            INTEGER PRIMARY KEY AUTOINCREMENT,
    file_name     TEXT NOT NULL,
    sha256        TEXT NOT NULL,
    kind          TEXT NOT NULL CHECK (kind IN ('check_ins', 'yield_estimates', 'workers', 'fields')),
    replace       BOOLEAN NOT NULL DEFAULT FALSE,
    rows_read     INTEGER NOT NULL DEFAULT 0,
    accepted      INTEGER NOT NULL DEFAULT 0,
    duplicates    INTEGER NOT NULL DEFAULT 0,
    rejected      INTEGER NOT NULL DEFAULT 0,
    replaced      INTEGER NOT NULL DEFAULT 0,
    started_at    TEXT NOT NULL,
    finished_at   TEXT
);
CREATE INDEX imports_sha256 ON imports (sha256);

CREATE TABLE import_rejects (
    import_id   INTEGER NOT NULL REFERENCES imports (id) ON DELETE CASCADE,
    row_number  INTEGER NOT NULL,
    raw_row     TEXT NOT NULL,
    reason      TEXT NOT NULL,
    PRIMARY KEY (import_id, row_number)
);

-- What a `--replace` import swapped out: per covered date (or week), how many stored rows went.
CREATE TABLE import_replacements (
    import_id   INTEGER NOT NULL REFERENCES imports (id) ON DELETE CASCADE,
    date        TEXT NOT NULL,
    rows        INTEGER NOT NULL,
    PRIMARY KEY (import_id, date)
);

CREATE TABLE check_ins (
    id          INTEGER PRIMARY KEY,
    worker_id   TEXT NOT NULL REFERENCES workers (id),
    field_id    TEXT NOT NULL REFERENCES fields (id),
    date        TEXT NOT NULL,
    time_s      INTEGER NOT NULL CHECK (time_s >= 0 AND time_s < 86400),
    weight_g    INTEGER NOT NULL CHECK (weight_g > 0),
    import_id   INTEGER NOT NULL REFERENCES imports (id)
);
-- An identical tray record is the same tray: re-imports skip it.
CREATE UNIQUE INDEX check_ins_identity ON check_ins (date, worker_id, field_id, time_s, weight_g);
CREATE INDEX check_ins_worker ON check_ins (worker_id, date);

CREATE TABLE yield_estimates (
    date                TEXT NOT NULL,
    field_id            TEXT NOT NULL REFERENCES fields (id),
    estimated_yield_g   INTEGER NOT NULL CHECK (estimated_yield_g >= 0),
    team_leader         TEXT,
    import_id           INTEGER NOT NULL REFERENCES imports (id),
    PRIMARY KEY (date, field_id)
);

-- The weekly worker list: who is expected in the ISO week starting `week_start` (a Monday).
CREATE TABLE availability (
    worker_id   TEXT NOT NULL REFERENCES workers (id),
    week_start  TEXT NOT NULL,
    available   BOOLEAN NOT NULL,
    import_id   INTEGER NOT NULL REFERENCES imports (id),
    PRIMARY KEY (worker_id, week_start)
);
