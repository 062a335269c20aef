-- The tray transport a manager chose for a planned team (the comparison's fastest option
-- when there is no row here), as data: who carries the trays and how many carriers. The
-- team pages follow it: with runners, the runner split's view; with robots or
-- self-transport, every member picks (web::team). Numbered 0016 on its branch: another
-- branch adds its own 0015 (the lead renumbers at merge if needed).

CREATE TABLE transport_choices (
    plan_id         BIGINT NOT NULL,
    team_position   INTEGER NOT NULL,
    -- `self_transport`, `runners` or `robots` (transport::Transport).
    kind            TEXT NOT NULL CHECK (kind IN ('self_transport', 'runners', 'robots')),
    -- How many runners or robots; 0 for self-transport.
    carriers        INTEGER NOT NULL,
    -- The manager's login.
    chosen_by       TEXT NOT NULL,
    chosen_at       TEXT NOT NULL,
    PRIMARY KEY (plan_id, team_position),
    FOREIGN KEY (plan_id, team_position) REFERENCES plan_teams (plan_id, position) ON DELETE CASCADE,
    CHECK ((kind = 'self_transport' AND carriers = 0) OR (kind <> 'self_transport' AND carriers > 0))
);

-- A choice changes the team pages: bump the plan's version (migration 0007).
CREATE TRIGGER transport_choices_version AFTER INSERT OR UPDATE OR DELETE ON transport_choices
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();
