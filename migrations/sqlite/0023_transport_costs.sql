-- What tray transport costs the farm (issue 27), dated like the pay rules (0022): from
-- `applies_from` until the next row's, a runner's wage an hour (NULL: the minimum wage in
-- force on the day), a robot's cost an hour in use and a day hired, and the farm's "picked
-- by" time (seconds after midnight; NULL: no deadline). A field may have its own picked-by
-- time (`field_picked_by`, not dated: a field's packhouse cut-off or heat of the day is a
-- fact of the field), which wins over the farm's. Without a row in force the comparison is
-- not priced and the fastest option is in use.
CREATE TABLE transport_costs (
    applies_from         TEXT PRIMARY KEY,
    runner_pence_per_h   INTEGER CHECK (runner_pence_per_h > 0 AND runner_pence_per_h <= 100000),
    robot_pence_per_h    INTEGER NOT NULL
        CHECK (robot_pence_per_h >= 0 AND robot_pence_per_h <= 1000000),
    robot_pence_per_day  INTEGER NOT NULL
        CHECK (robot_pence_per_day >= 0 AND robot_pence_per_day <= 1000000),
    picked_by_s          INTEGER CHECK (picked_by_s > 0 AND picked_by_s < 86400)
);

CREATE TABLE field_picked_by (
    field_id     TEXT PRIMARY KEY REFERENCES fields (id),
    picked_by_s  INTEGER NOT NULL CHECK (picked_by_s > 0 AND picked_by_s < 86400)
);

-- The transport in use follows the recommendation, which these prices decide: a change bumps
-- the version of every plan with a stored comparison, so that its kept team pages go
-- (migration 0007, web::page_cache).
CREATE TRIGGER transport_costs_insert_version AFTER INSERT ON transport_costs
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER transport_costs_update_version AFTER UPDATE ON transport_costs
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER transport_costs_delete_version AFTER DELETE ON transport_costs
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER field_picked_by_insert_version AFTER INSERT ON field_picked_by
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER field_picked_by_update_version AFTER UPDATE ON field_picked_by
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER field_picked_by_delete_version AFTER DELETE ON field_picked_by
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
-- The pickers' pay (the minimum wage and the piece rate) prices every option too.
CREATE TRIGGER minimum_wages_insert_version AFTER INSERT ON minimum_wages
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER minimum_wages_update_version AFTER UPDATE ON minimum_wages
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER minimum_wages_delete_version AFTER DELETE ON minimum_wages
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER piece_rates_insert_version AFTER INSERT ON piece_rates
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER piece_rates_update_version AFTER UPDATE ON piece_rates
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
CREATE TRIGGER piece_rates_delete_version AFTER DELETE ON piece_rates
BEGIN
    UPDATE plans SET version = version + 1 WHERE id IN (SELECT plan_id FROM transport_comparisons);
END;
