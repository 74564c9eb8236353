-- A stored evaluation judged by both engines (POST /api/v1/evaluations/{id}/crosscheck): each
-- engine's indicators and how far they agree, as JSON, linked to the evaluation.
CREATE TABLE crosschecks (
  id            INTEGER PRIMARY KEY,
  evaluation_id INTEGER NOT NULL REFERENCES evaluations(id) ON DELETE CASCADE,
  bullet        TEXT    NOT NULL,   -- the indicators in Bullet (JSON, one key per indicator)
  mujoco        TEXT    NOT NULL,   -- the indicators in MuJoCo
  agreement     TEXT    NOT NULL,   -- same_outcome, speed_ratio, lateral_deviation_difference_m, torso_path_rms_m
  created_at    TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE INDEX crosschecks_by_evaluation ON crosschecks (evaluation_id, id);
