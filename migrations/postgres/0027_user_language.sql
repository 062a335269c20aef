-- A person's language (issue 30): the code of a message file in locales/ (`en`, `ru`, `pl`,
-- …) their translated pages are shown in. NULL means their browser's Accept-Language.
ALTER TABLE users ADD COLUMN language TEXT
    CHECK (language IS NULL OR (length(language) BETWEEN 2 AND 35));
