-- The finished fleet sizings of the "Robots for the season" page (issue 27, src/db/reviews.rs),
-- kept like the Season review's (0020) so that every server sharing the database shows one
-- another computed. `key` names what it was computed from (the data, the pay rules and
-- transport costs, the range and the fleet sizes). A cache: a backup does not carry it, and
-- a restore forgets it.
CREATE TABLE fleet_sizings (
    key          TEXT PRIMARY KEY,
    finished_at  BIGINT NOT NULL,
    review       TEXT NOT NULL
);

CREATE INDEX fleet_sizings_finished ON fleet_sizings (finished_at);
