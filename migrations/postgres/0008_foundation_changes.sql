-- Two changes once made by editing 0001_foundation.sql in place, against the rule in
-- migrations/README.md (a database made before the edits failed its checksum); 0001 is back
-- as it was first applied, and the changes are here:
-- * check_ins loses its per-worker index, for the speed of the nightly import (ab33a57);
-- * a field needs review until a field map describes it, so `needs_review` defaults to TRUE
--   (a field first seen in check-ins or yield estimates is inserted by id alone; 45a021d).
-- Both are written so that a database whose 0001 already had them ends the same.
ALTER TABLE fields ALTER COLUMN needs_review SET DEFAULT TRUE;
DROP INDEX IF EXISTS check_ins_worker;
