-- People managed in the browser: a login can be disabled (its sessions and API tokens stop
-- working), its last sign-in is kept, a session also ends after an idle time (its last use,
-- kept to the minute), and the audit trail says who changed what. Instants of the users and
-- sessions are whole seconds since the Unix epoch, as in 0002; an audit event's time is
-- RFC 3339 UTC text, read by people.
ALTER TABLE users ADD COLUMN disabled_at BIGINT;
ALTER TABLE users ADD COLUMN last_login_at BIGINT;
ALTER TABLE sessions ADD COLUMN last_seen_at BIGINT NOT NULL DEFAULT 0;
UPDATE sessions SET last_seen_at = created_at;

-- One row per change, written in the change's own transaction. `login` is who made it (a
-- user's login, or `cli:OSUSER` for the command line); `subject` names what changed as
-- `KIND:ID` (import:12, plan:5, worker:W001, user:anna, token:3).
CREATE TABLE audit_events (
    id          BIGSERIAL PRIMARY KEY,
    at          TEXT NOT NULL,
    login       TEXT NOT NULL,
    action      TEXT NOT NULL,
    subject     TEXT NOT NULL,
    detail      TEXT NOT NULL
);
CREATE INDEX audit_events_subject ON audit_events (subject, id);
