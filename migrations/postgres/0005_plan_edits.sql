-- What a plan was planned from (the manager's edited yields and team leaders per field, the
-- absences), the other methods' metrics beside it, the metrics before the last hand move, and
-- a third status: a published plan that a later publication of its date replaced.

ALTER TABLE plans DROP CONSTRAINT plans_status_check;
ALTER TABLE plans ADD CONSTRAINT plans_status_check
    CHECK (status IN ('draft', 'published', 'superseded'));
-- Every method's metrics on the same input, as a JSON array of {method, metrics}.
ALTER TABLE plans ADD COLUMN comparison TEXT NOT NULL DEFAULT '[]';
-- The metrics before the last hand move and what it was (NULL until a move).
ALTER TABLE plans ADD COLUMN previous_metrics TEXT;
ALTER TABLE plans ADD COLUMN last_move TEXT;
ALTER TABLE plans ADD COLUMN published_at TEXT;

-- At most one published plan per date (a second publication supersedes the first).
CREATE UNIQUE INDEX plans_one_published ON plans (date) WHERE status = 'published';

CREATE TABLE plan_fields (
    plan_id            BIGINT NOT NULL REFERENCES plans (id) ON DELETE CASCADE,
    field_id           TEXT NOT NULL,
    fruit              TEXT NOT NULL,
    team_leader        TEXT NOT NULL,
    estimated_yield_g  BIGINT NOT NULL CHECK (estimated_yield_g >= 0),
    PRIMARY KEY (plan_id, field_id)
);

CREATE TABLE plan_absences (
    plan_id    BIGINT NOT NULL REFERENCES plans (id) ON DELETE CASCADE,
    worker_id  TEXT NOT NULL,
    PRIMARY KEY (plan_id, worker_id)
);
