-- A check-in names a known worker, field and import, checked once per statement instead of
-- once per row (issue 14). The three foreign keys of `check_ins` cost most of a large
-- import's time on PostgreSQL: each row's check is a query of its own with a row lock on the
-- parent. The same guarantees are kept by statement-level triggers with transition tables:
--
-- * an insert or update of check-ins naming a worker, field or import that does not exist
--   fails with SQLSTATE 23503 (foreign_key_violation), as the foreign key did;
-- * the parents it names are locked FOR KEY SHARE (all of them at once), so that a
--   concurrent delete of one waits for the import's transaction, as the foreign key's lock
--   made it wait;
-- * deleting a worker, field or import that check-ins name, or changing its id, fails the
--   same way (the foreign keys were NO ACTION).
--
-- SQLite keeps its foreign keys (its checks are an index look-up in the same process).

ALTER TABLE check_ins
    DROP CONSTRAINT check_ins_worker_id_fkey,
    DROP CONSTRAINT check_ins_field_id_fkey,
    DROP CONSTRAINT check_ins_import_id_fkey;

CREATE FUNCTION check_ins_parents_exist() RETURNS trigger LANGUAGE plpgsql AS $$
DECLARE
    missing TEXT;
BEGIN
    PERFORM 1 FROM workers WHERE id IN (SELECT worker_id FROM added) FOR KEY SHARE;
    PERFORM 1 FROM fields WHERE id IN (SELECT field_id FROM added) FOR KEY SHARE;
    PERFORM 1 FROM imports WHERE id IN (SELECT import_id FROM added) FOR KEY SHARE;
    SELECT 'worker ' || a.worker_id INTO missing FROM added a
        WHERE NOT EXISTS (SELECT 1 FROM workers w WHERE w.id = a.worker_id) LIMIT 1;
    IF missing IS NULL THEN
        SELECT 'field ' || a.field_id INTO missing FROM added a
            WHERE NOT EXISTS (SELECT 1 FROM fields f WHERE f.id = a.field_id) LIMIT 1;
    END IF;
    IF missing IS NULL THEN
        SELECT 'import ' || a.import_id INTO missing FROM added a
            WHERE NOT EXISTS (SELECT 1 FROM imports i WHERE i.id = a.import_id) LIMIT 1;
    END IF;
    IF missing IS NOT NULL THEN
        RAISE EXCEPTION 'insert or update on table "check_ins" violates foreign key: % does not exist', missing
            USING ERRCODE = 'foreign_key_violation';
    END IF;
    RETURN NULL;
END $$;

-- A trigger with transition tables has one event, hence one for inserts and one for updates.
CREATE TRIGGER check_ins_inserted_parents_exist AFTER INSERT ON check_ins
    REFERENCING NEW TABLE AS added
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_parents_exist();
CREATE TRIGGER check_ins_updated_parents_exist AFTER UPDATE ON check_ins
    REFERENCING NEW TABLE AS added
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_parents_exist();

-- The parents' side: `gone` holds the ids a delete or an update took away; `TG_ARGV[0]` names
-- the column of `check_ins` that refers to the table.
CREATE FUNCTION check_ins_keep_parents() RETURNS trigger LANGUAGE plpgsql AS $$
DECLARE
    named TEXT;
BEGIN
    -- Only the ids that went: an update of a worker's name keeps its id.
    EXECUTE format(
        'WITH taken AS MATERIALIZED (SELECT id FROM gone %s)
         SELECT t.id::text FROM taken t WHERE EXISTS (SELECT 1 FROM check_ins c WHERE c.%I = t.id)
         LIMIT 1',
        CASE WHEN TG_OP = 'UPDATE' THEN 'EXCEPT SELECT id FROM kept' ELSE '' END,
        TG_ARGV[0]) INTO named;
    IF named IS NOT NULL THEN
        RAISE EXCEPTION 'update or delete on table "%" violates foreign key: check-ins name % %', TG_TABLE_NAME, TG_ARGV[0], named
            USING ERRCODE = 'foreign_key_violation';
    END IF;
    RETURN NULL;
END $$;

CREATE TRIGGER workers_deleted_keep_check_ins AFTER DELETE ON workers
    REFERENCING OLD TABLE AS gone
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_keep_parents('worker_id');
CREATE TRIGGER workers_updated_keep_check_ins AFTER UPDATE ON workers
    REFERENCING OLD TABLE AS gone NEW TABLE AS kept
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_keep_parents('worker_id');
CREATE TRIGGER fields_deleted_keep_check_ins AFTER DELETE ON fields
    REFERENCING OLD TABLE AS gone
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_keep_parents('field_id');
CREATE TRIGGER fields_updated_keep_check_ins AFTER UPDATE ON fields
    REFERENCING OLD TABLE AS gone NEW TABLE AS kept
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_keep_parents('field_id');
CREATE TRIGGER imports_deleted_keep_check_ins AFTER DELETE ON imports
    REFERENCING OLD TABLE AS gone
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_keep_parents('import_id');
CREATE TRIGGER imports_updated_keep_check_ins AFTER UPDATE ON imports
    REFERENCING OLD TABLE AS gone NEW TABLE AS kept
    FOR EACH STATEMENT EXECUTE FUNCTION check_ins_keep_parents('import_id');
