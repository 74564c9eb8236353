-- Experiments, their per-generation log and every evaluated genome.
CREATE TABLE experiments (
  id                INTEGER PRIMARY KEY,
  name              TEXT    NOT NULL,
  algorithm         TEXT    NOT NULL CHECK (algorithm IN ('ga', 'cmaes', 'random', 'grid')),
  config            TEXT    NOT NULL,              -- the validated experiment JSON
  seed              INTEGER NOT NULL,
  status            TEXT    NOT NULL DEFAULT 'queued'
                    CHECK (status IN ('queued', 'running', 'completed', 'cancelled', 'failed')),
  error             TEXT,                          -- why it failed, if it did
  evaluations_total INTEGER NOT NULL,              -- population_size x generations
  created_at        TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  started_at        TEXT,
  finished_at       TEXT
);

CREATE TABLE generations (
  experiment_id INTEGER NOT NULL REFERENCES experiments(id) ON DELETE CASCADE,
  generation    INTEGER NOT NULL,
  best_fitness  REAL    NOT NULL,
  mean_fitness  REAL    NOT NULL,
  worst_fitness REAL    NOT NULL,
  diversity     REAL    NOT NULL,                  -- mean per-gene std. dev. in unit space
  evaluations   INTEGER NOT NULL,
  finished_at   TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (experiment_id, generation)
);

CREATE TABLE evaluations (
  id                        INTEGER PRIMARY KEY,
  experiment_id             INTEGER NOT NULL REFERENCES experiments(id) ON DELETE CASCADE,
  generation                INTEGER NOT NULL,
  individual                INTEGER NOT NULL,      -- index in the generation's population
  frequency_hz              REAL NOT NULL,
  hip_pitch_amplitude_deg   REAL NOT NULL,
  hip_pitch_offset_deg      REAL NOT NULL,
  knee_pitch_amplitude_deg  REAL NOT NULL,
  knee_pitch_phase_rad      REAL NOT NULL,
  knee_pitch_offset_deg     REAL NOT NULL,
  ankle_pitch_amplitude_deg REAL NOT NULL,
  ankle_pitch_phase_rad     REAL NOT NULL,
  ankle_pitch_offset_deg    REAL NOT NULL,
  swing_amplitude           REAL NOT NULL,
  distance_m                REAL NOT NULL,
  speed_mps                 REAL NOT NULL,
  lateral_deviation_m       REAL NOT NULL,
  accumulated_deviation_m   REAL NOT NULL,
  fell                      INTEGER NOT NULL CHECK (fell IN (0, 1)),
  fall_time_s               REAL NOT NULL,         -- -1 when the robot did not fall
  gait_time_s               REAL NOT NULL,
  max_tilt_deg              REAL NOT NULL,
  min_torso_height_m        REAL NOT NULL,
  fitness                   REAL NOT NULL,
  sim_time_s                REAL NOT NULL,
  wall_time_s               REAL NOT NULL,
  worker                    TEXT NOT NULL,
  created_at                TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  UNIQUE (experiment_id, generation, individual)
);
