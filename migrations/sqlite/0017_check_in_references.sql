-- PostgreSQL checks the references of `check_ins` once per statement from this migration on
-- (see postgres/0017_check_in_references.sql). SQLite keeps its foreign keys: each check is an
-- index look-up in the importing process, not a query of its own. Nothing changes here; the
-- file keeps the two folders' numbers the same.
SELECT 1;
