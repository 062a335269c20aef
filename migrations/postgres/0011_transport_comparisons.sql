-- A planned team's tray transport compared (self-transport, the runner split, 2–8 robots),
-- computed in the background, for the members it was computed for. Numbered 0009 on its
-- branch: another branch adds its own 0008 (the lead renumbers at merge).

CREATE TABLE transport_comparisons (
    plan_id         BIGINT NOT NULL,
    team_position   INTEGER NOT NULL,
    -- The team's worker ids when it was computed, sorted, `;`-separated: a move since makes
    -- the comparison stale.
    members         TEXT NOT NULL,
    -- The comparison's rows and settings as JSON (transport::Comparison).
    comparison      TEXT NOT NULL,
    -- The option that picks the block soonest, as shown (e.g. "4 robots").
    best            TEXT NOT NULL,
    -- The chart (SVG drawn by the app's charts module).
    chart_svg       TEXT NOT NULL,
    computed_at     TEXT NOT NULL,
    PRIMARY KEY (plan_id, team_position),
    FOREIGN KEY (plan_id, team_position) REFERENCES plan_teams (plan_id, position) ON DELETE CASCADE
);

-- A stored comparison changes the team pages: bump the plan's version (migration 0007).
CREATE TRIGGER transport_comparisons_version AFTER INSERT OR UPDATE OR DELETE ON transport_comparisons
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();
