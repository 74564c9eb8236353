-- The swing foot's clearance of every trial (sim::kIndicators): the median over the steps of
-- the swing sole's highest lift. Rows stored before this migration read 0.
ALTER TABLE evaluations ADD COLUMN swing_clearance_m REAL NOT NULL DEFAULT 0;
