-- PostgreSQL's once-per-statement check of the check-ins' references is made cheaper here
-- (see postgres/0019_check_in_references_once.sql). SQLite keeps its foreign keys; nothing
-- changes here; the file keeps the two folders' numbers the same.
SELECT 1;
