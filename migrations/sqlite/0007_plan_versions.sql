-- A version for every plan that each change of it bumps: the plan row itself (a move's new
-- metrics, publishing, superseding), its teams, members, fields, absences and runner splits.
-- The web caches a rendered plan page by (plan id, version), so that a page under load is one
-- small read instead of a 600-row load; a stale version can never be served because every
-- write path, the CLI's included, goes through these triggers.

ALTER TABLE plans ADD COLUMN version INTEGER NOT NULL DEFAULT 0;

CREATE TRIGGER plans_version AFTER UPDATE OF date, method, status, created_at, metrics,
    comparison, previous_metrics, last_move, published_at ON plans
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.id;
END;

CREATE TRIGGER plan_teams_insert_version AFTER INSERT ON plan_teams
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_teams_update_version AFTER UPDATE ON plan_teams
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_teams_delete_version AFTER DELETE ON plan_teams
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = OLD.plan_id;
END;

CREATE TRIGGER plan_members_insert_version AFTER INSERT ON plan_members
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_members_update_version AFTER UPDATE ON plan_members
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_members_delete_version AFTER DELETE ON plan_members
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = OLD.plan_id;
END;

CREATE TRIGGER plan_fields_insert_version AFTER INSERT ON plan_fields
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_fields_update_version AFTER UPDATE ON plan_fields
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_fields_delete_version AFTER DELETE ON plan_fields
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = OLD.plan_id;
END;

CREATE TRIGGER plan_absences_insert_version AFTER INSERT ON plan_absences
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_absences_update_version AFTER UPDATE ON plan_absences
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER plan_absences_delete_version AFTER DELETE ON plan_absences
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = OLD.plan_id;
END;

CREATE TRIGGER runner_splits_insert_version AFTER INSERT ON runner_splits
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER runner_splits_update_version AFTER UPDATE ON runner_splits
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = NEW.plan_id;
END;

CREATE TRIGGER runner_splits_delete_version AFTER DELETE ON runner_splits
BEGIN
    UPDATE plans SET version = version + 1 WHERE id = OLD.plan_id;
END;
