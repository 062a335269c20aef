-- A sixth method, `opt` (RR3 optimised, issue 13), may be stored.

ALTER TABLE plans DROP CONSTRAINT plans_method_check;
ALTER TABLE plans ADD CONSTRAINT plans_method_check
    CHECK (method IN ('actual', 'rr0', 'rr1', 'rr2', 'rr3', 'opt'));
