-- The minutes a move between fields loses (issue 31): the re-plan of the rest of a day costs
-- each worker it moves so much picking. NULL (the row as before) means the default, 15.
ALTER TABLE settings ADD COLUMN move_minutes INTEGER
    CHECK (move_minutes >= 0 AND move_minutes <= 240);
