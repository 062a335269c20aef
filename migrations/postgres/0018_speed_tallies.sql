-- The worker model's speed tallies kept between imports (src/db/speed_tallies.rs): per worker
-- and fruit, what the picking days before `speed_tallies_state.through` add up to (the sum of
-- the daily speeds in date order, the days and trays used, the days picked). A nightly file
-- then refits the model from these rows (one per worker and fruit picked) and the latest
-- day's aggregates instead of from the whole season.
--
-- Derived and never edited by hand. `through` is NULL while nothing is kept; every change to
-- the check-ins or to a field's fruit adds one to `generation` in its own transaction and
-- clears `through` when it touches a date before it, so tallies computed from what was read
-- before a change are never kept. A backup does not carry them.
CREATE TABLE speed_tallies (
    worker_id    TEXT NOT NULL,
    fruit        TEXT NOT NULL,
    speed_sum    DOUBLE PRECISION NOT NULL,
    days_used    INTEGER NOT NULL,
    trays_used   INTEGER NOT NULL,
    days_picked  INTEGER NOT NULL CHECK (days_picked > 0),
    PRIMARY KEY (worker_id, fruit)
);

CREATE TABLE speed_tallies_state (
    id          INTEGER PRIMARY KEY CHECK (id = 1),
    through     DATE,
    generation  BIGINT NOT NULL
);

INSERT INTO speed_tallies_state (id, through, generation) VALUES (1, NULL, 0);
