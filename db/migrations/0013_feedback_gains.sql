-- The feedback model's gains (gait/controller.h), one column per gene as gait::GeneSpecs
-- declares them. Rows stored before this migration are open-loop CPG gaits: their gains are 0.
ALTER TABLE evaluations ADD COLUMN ankle_pitch_gyro_gain_s REAL NOT NULL DEFAULT 0;
ALTER TABLE evaluations ADD COLUMN ankle_roll_gyro_gain_s REAL NOT NULL DEFAULT 0;
ALTER TABLE evaluations ADD COLUMN hip_roll_gyro_gain_s REAL NOT NULL DEFAULT 0;
ALTER TABLE evaluations ADD COLUMN heading_gain_per_rad REAL NOT NULL DEFAULT 0;
