-- The worker model's input kept as a table: per worker, field and date, the trays checked in,
-- the first and last check-in times, the weight of them all and the first tray's key
-- (time_s * 100000 + weight_g: its MIN names the first tray of a day with its weight, see
-- src/db/picking_days.rs). Per field, not per fruit, so that a field's fruit set later still
-- counts, and so that the season replay reads the farm's actual teams from it.
--
-- Derived from check_ins and never edited by hand: every import, `--replace` and restore
-- recomputes the keys it touches in its own transaction (src/db/field_days.rs); a backup does
-- not carry it, a restore rebuilds it.
CREATE TABLE worker_field_days (
    worker_id       TEXT NOT NULL,
    field_id        TEXT NOT NULL,
    date            TEXT NOT NULL,
    trays           INTEGER NOT NULL CHECK (trays > 0),
    first_time_s    INTEGER NOT NULL,
    last_time_s     INTEGER NOT NULL,
    weight_g        INTEGER NOT NULL,
    first_tray_key  INTEGER NOT NULL,
    PRIMARY KEY (date, worker_id, field_id)
) WITHOUT ROWID;

INSERT INTO worker_field_days
    (worker_id, field_id, date, trays, first_time_s, last_time_s, weight_g, first_tray_key)
SELECT worker_id, field_id, date, COUNT(*), MIN(time_s), MAX(time_s), SUM(weight_g),
       MIN(time_s * 100000 + weight_g)
FROM check_ins
GROUP BY date, worker_id, field_id;
