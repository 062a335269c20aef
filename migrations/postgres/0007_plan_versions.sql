-- A version for every plan that each change of it bumps: the plan row itself (a move's new
-- metrics, publishing, superseding), its teams, members, fields, absences and runner splits.
-- The web caches a rendered plan page by (plan id, version), so that a page under load is one
-- small read instead of a 600-row load; a stale version can never be served because every
-- write path, the CLI's included, goes through these triggers.

ALTER TABLE plans ADD COLUMN version BIGINT NOT NULL DEFAULT 0;

CREATE FUNCTION plans_bump_own_version() RETURNS trigger AS $$
BEGIN
    IF NEW.version = OLD.version THEN
        NEW.version := OLD.version + 1;
    END IF;
    RETURN NEW;
END;
$$ LANGUAGE plpgsql;

CREATE TRIGGER plans_version BEFORE UPDATE ON plans
    FOR EACH ROW EXECUTE FUNCTION plans_bump_own_version();

CREATE FUNCTION plans_bump_version_of_part() RETURNS trigger AS $$
BEGIN
    IF TG_OP = 'DELETE' THEN
        UPDATE plans SET version = version + 1 WHERE id = OLD.plan_id;
    ELSE
        UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
    END IF;
    RETURN NULL;
END;
$$ LANGUAGE plpgsql;

CREATE TRIGGER plan_teams_version AFTER INSERT OR UPDATE OR DELETE ON plan_teams
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();

CREATE TRIGGER plan_members_version AFTER INSERT OR UPDATE OR DELETE ON plan_members
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();

CREATE TRIGGER plan_fields_version AFTER INSERT OR UPDATE OR DELETE ON plan_fields
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();

CREATE TRIGGER plan_absences_version AFTER INSERT OR UPDATE OR DELETE ON plan_absences
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();

CREATE TRIGGER runner_splits_version AFTER INSERT OR UPDATE OR DELETE ON runner_splits
    FOR EACH ROW EXECUTE FUNCTION plans_bump_version_of_part();
