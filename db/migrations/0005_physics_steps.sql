-- Physics steps of every trial, so that a stored evaluation has every indicator of the
-- simulator's (sim::kIndicators). Rows stored before this migration read 0.
ALTER TABLE evaluations ADD COLUMN physics_steps INTEGER NOT NULL DEFAULT 0;
