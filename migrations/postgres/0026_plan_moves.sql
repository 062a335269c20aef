-- The workers a re-plan of the rest of a day moved (issue 31), kept with the version it
-- published: each counts for the team it was sent to until they scan a tray after the moment
-- the re-plan was read at (at_s, seconds after midnight). A later re-plan's version carries
-- the earlier moves still in effect.
CREATE TABLE plan_moves (
    plan_id      BIGINT NOT NULL REFERENCES plans (id) ON DELETE CASCADE,
    worker_id    TEXT NOT NULL,
    team_leader  TEXT NOT NULL,
    at_s         INTEGER NOT NULL CHECK (at_s >= 0 AND at_s < 86400),
    PRIMARY KEY (plan_id, worker_id)
);
