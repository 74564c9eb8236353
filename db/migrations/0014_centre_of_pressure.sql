-- The centre of pressure's margin inside the support polygon (sim::kIndicators): its least
-- distance and the share of the time on the ground at least 5 mm inside. Rows stored before
-- this migration read 0.
ALTER TABLE evaluations ADD COLUMN cop_margin_min_m REAL NOT NULL DEFAULT 0;
ALTER TABLE evaluations ADD COLUMN cop_within_share REAL NOT NULL DEFAULT 0;
