-- The runner split of a plan's team, computed in the background: the sweep, the
-- recommendation, and the team's field plan at it, for the members it was computed for.

CREATE TABLE runner_splits (
    plan_id         INTEGER NOT NULL,
    team_position   INTEGER NOT NULL,
    -- The team's worker ids when it was computed, sorted, `;`-separated: a move since makes
    -- the split stale.
    members         TEXT NOT NULL,
    -- e.g. SSI_W-OSI
    strategy        TEXT NOT NULL,
    first_seed      INTEGER NOT NULL,
    seed_count      INTEGER NOT NULL,
    runners         INTEGER NOT NULL,
    runner_share    REAL NOT NULL,
    -- The sweep's points and recommendation as a JSON object.
    report          TEXT NOT NULL,
    -- The sweep chart (SVG drawn by the app's charts module).
    sweep_svg       TEXT NOT NULL,
    -- The field plan at the recommendation (pickers' patches, runners' pickups) as JSON.
    field_plan      TEXT NOT NULL,
    computed_at     TEXT NOT NULL,
    PRIMARY KEY (plan_id, team_position),
    FOREIGN KEY (plan_id, team_position) REFERENCES plan_teams (plan_id, position) ON DELETE CASCADE
);
