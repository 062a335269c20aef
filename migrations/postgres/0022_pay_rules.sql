-- The pay rules, dated (issue 26): the hourly minimum wage and each fruit's piece rate apply
-- from a date until the next row's, so that a day is paid at the rates in force on it. The
-- settings row gains how pay periods run and what the top-up is assessed over, and loses its
-- single wage and per-kg rates, which move here.
--
-- A farm that never set its own wage gets the UK National Living Wage table (21 and over):
-- £11.44 from 2024-04-01, £12.21 from 2025-04-01, £12.71 from 2026-04-01. A farm that had set
-- another wage had it for every date, and keeps it so (from 2000-01-01). The piece rates
-- stored (else the defaults of 0009's era: strawberry 80p, raspberry £2.00, blackberry
-- £1.80, cherry £1.10 per kg) apply from 2000-01-01.
CREATE TABLE minimum_wages (
    applies_from  DATE PRIMARY KEY,
    pence_per_h   INTEGER NOT NULL CHECK (pence_per_h > 0 AND pence_per_h <= 100000)
);

-- `per` is what a rate is paid for: a kilogram, a tray (a scan) or a punnet (a tray holds
-- `punnets_per_tray` of them, which a punnet rate needs and no other has).
CREATE TABLE piece_rates (
    applies_from      DATE NOT NULL,
    fruit             TEXT NOT NULL
        CHECK (fruit IN ('strawberry', 'raspberry', 'blackberry', 'cherry')),
    pence             INTEGER NOT NULL CHECK (pence >= 0 AND pence <= 100000),
    per               TEXT NOT NULL CHECK (per IN ('kg', 'tray', 'punnet')),
    punnets_per_tray  INTEGER CHECK (punnets_per_tray > 0 AND punnets_per_tray <= 1000),
    CHECK ((per = 'punnet') = (punnets_per_tray IS NOT NULL)),
    PRIMARY KEY (applies_from, fruit)
);

INSERT INTO minimum_wages (applies_from, pence_per_h)
    SELECT v.d::DATE, v.p
    FROM (VALUES ('2024-04-01', 1144), ('2025-04-01', 1221), ('2026-04-01', 1271)) AS v (d, p)
    WHERE NOT EXISTS (SELECT 1 FROM settings WHERE abs(minimum_wage_per_h - 11.44) > 0.0001);
INSERT INTO minimum_wages (applies_from, pence_per_h)
    SELECT DATE '2000-01-01', CAST(round((minimum_wage_per_h * 100)::NUMERIC) AS INTEGER) FROM settings
    WHERE abs(minimum_wage_per_h - 11.44) > 0.0001;

INSERT INTO piece_rates (applies_from, fruit, pence, per)
    SELECT DATE '2000-01-01', 'strawberry', CAST(round((strawberry_rate_per_kg * 100)::NUMERIC) AS INTEGER), 'kg'
        FROM settings
    UNION ALL SELECT DATE '2000-01-01', 'raspberry', CAST(round((raspberry_rate_per_kg * 100)::NUMERIC) AS INTEGER), 'kg'
        FROM settings
    UNION ALL SELECT DATE '2000-01-01', 'blackberry', CAST(round((blackberry_rate_per_kg * 100)::NUMERIC) AS INTEGER), 'kg'
        FROM settings
    UNION ALL SELECT DATE '2000-01-01', 'cherry', CAST(round((cherry_rate_per_kg * 100)::NUMERIC) AS INTEGER), 'kg'
        FROM settings;
INSERT INTO piece_rates (applies_from, fruit, pence, per)
    SELECT DATE '2000-01-01', v.f, v.p, 'kg'
    FROM (VALUES ('strawberry', 80), ('raspberry', 200), ('blackberry', 180), ('cherry', 110)) AS v (f, p)
    WHERE NOT EXISTS (SELECT 1 FROM settings);

ALTER TABLE settings DROP COLUMN minimum_wage_per_h;
ALTER TABLE settings DROP COLUMN strawberry_rate_per_kg;
ALTER TABLE settings DROP COLUMN raspberry_rate_per_kg;
ALTER TABLE settings DROP COLUMN blackberry_rate_per_kg;
ALTER TABLE settings DROP COLUMN cherry_rate_per_kg;

-- NULL is the default: weekly periods from Monday (0 = Monday … 6 = Sunday), assessed per
-- day, and a fair piece rate gives the average worker 120 % of the minimum.
ALTER TABLE settings ADD COLUMN pay_period TEXT CHECK (pay_period IN ('day', 'week'));
ALTER TABLE settings ADD COLUMN week_starts INTEGER CHECK (week_starts >= 0 AND week_starts <= 6);
ALTER TABLE settings ADD COLUMN assessment TEXT CHECK (assessment IN ('spell', 'day', 'period'));
ALTER TABLE settings ADD COLUMN fair_pct INTEGER CHECK (fair_pct >= 100 AND fair_pct <= 300);

-- A manager's correction of a worker's paid time on a day: it replaces the time clock's (or
-- the scans' estimate) for pay, is shown as a correction, and the audit trail says who made
-- it and why.
CREATE TABLE hours_corrections (
    worker_id     TEXT NOT NULL REFERENCES workers (id),
    date          DATE NOT NULL,
    paid_s        INTEGER NOT NULL CHECK (paid_s >= 0 AND paid_s <= 57600),
    reason        TEXT NOT NULL CHECK (length(reason) <= 500),
    corrected_by  TEXT NOT NULL,
    corrected_at  TEXT NOT NULL,
    PRIMARY KEY (worker_id, date)
);
