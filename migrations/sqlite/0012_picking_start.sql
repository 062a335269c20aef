-- When the farm's picking day starts, seconds after midnight: the team pages show the field
-- plan's times as clock times from it. NULL (the row as 0009 made it) means the default, 6:00.
ALTER TABLE settings ADD COLUMN picking_start_s INTEGER
    CHECK (picking_start_s >= 0 AND picking_start_s < 86400);
