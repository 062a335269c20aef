-- The check of migration 0017 (a check-in names a known worker, field and import, once per
-- statement), made cheaper: the transition table is read once, for the distinct ids of its
-- three columns, instead of six times (a lock and an existence check per column, each a join
-- with every added row). The same locks, and the same refusals with the same SQLSTATE and
-- message. A nightly file's 6,197 check-ins: 62 ms of checking before, 11 ms after
-- (BENCHMARKS.md, issue 14).
CREATE OR REPLACE FUNCTION check_ins_parents_exist() RETURNS trigger LANGUAGE plpgsql AS $$
DECLARE
    worker_ids TEXT[];
    field_ids TEXT[];
    import_ids BIGINT[];
    missing TEXT;
BEGIN
    SELECT array_agg(DISTINCT worker_id), array_agg(DISTINCT field_id), array_agg(DISTINCT import_id)
        INTO worker_ids, field_ids, import_ids FROM added;
    PERFORM 1 FROM workers WHERE id = ANY (worker_ids) FOR KEY SHARE;
    PERFORM 1 FROM fields WHERE id = ANY (field_ids) FOR KEY SHARE;
    PERFORM 1 FROM imports WHERE id = ANY (import_ids) FOR KEY SHARE;
    SELECT 'worker ' || x INTO missing FROM unnest(worker_ids) x
        WHERE NOT EXISTS (SELECT 1 FROM workers w WHERE w.id = x) LIMIT 1;
    IF missing IS NULL THEN
        SELECT 'field ' || x INTO missing FROM unnest(field_ids) x
            WHERE NOT EXISTS (SELECT 1 FROM fields f WHERE f.id = x) LIMIT 1;
    END IF;
    IF missing IS NULL THEN
        SELECT 'import ' || x INTO missing FROM unnest(import_ids) x
            WHERE NOT EXISTS (SELECT 1 FROM imports i WHERE i.id = x) LIMIT 1;
    END IF;
    IF missing IS NOT NULL THEN
        RAISE EXCEPTION 'insert or update on table "check_ins" violates foreign key: % does not exist', missing
            USING ERRCODE = 'foreign_key_violation';
    END IF;
    RETURN NULL;
END $$;
