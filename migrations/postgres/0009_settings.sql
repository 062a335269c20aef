-- The farm's settings: one row, absent until a manager first saves them (the application's
-- defaults apply until then). Pay rates are pounds: the hourly minimum wage and the piece
-- rate per kilogram of each fruit, which the plans' top-up cost uses.
CREATE TABLE settings (
    id                      INTEGER PRIMARY KEY CHECK (id = 1),
    minimum_wage_per_h      DOUBLE PRECISION NOT NULL CHECK (minimum_wage_per_h > 0),
    strawberry_rate_per_kg  DOUBLE PRECISION NOT NULL CHECK (strawberry_rate_per_kg >= 0),
    raspberry_rate_per_kg   DOUBLE PRECISION NOT NULL CHECK (raspberry_rate_per_kg >= 0),
    blackberry_rate_per_kg  DOUBLE PRECISION NOT NULL CHECK (blackberry_rate_per_kg >= 0),
    cherry_rate_per_kg      DOUBLE PRECISION NOT NULL CHECK (cherry_rate_per_kg >= 0)
);
