-- The Season review's finished results (src/db/reviews.rs), so that every server sharing the
-- database shows a review another one computed, and none runs the same replay again. `key`
-- names the data and the range a review was computed from (the newest import, the
-- overrides, the dates): a review is never edited, only replaced by one of newer data. A
-- cache: a backup does not carry it, and a restore forgets it.
CREATE TABLE season_reviews (
    key          TEXT PRIMARY KEY,
    finished_at  INTEGER NOT NULL,
    review       TEXT NOT NULL
);

CREATE INDEX season_reviews_finished ON season_reviews (finished_at);
