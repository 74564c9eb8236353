-- Counters kept with each experiment, so that reading an experiment costs the same with 100
-- or 100,000 evaluations: the number of stored evaluations and generations and the best
-- fitness, maintained by triggers in the same transaction as each insert (the database stays
-- the one source of truth; no program can forget to update them). Backfilled for existing rows.
ALTER TABLE experiments ADD COLUMN evaluations_done INTEGER NOT NULL DEFAULT 0;
ALTER TABLE experiments ADD COLUMN generations_done INTEGER NOT NULL DEFAULT 0;
ALTER TABLE experiments ADD COLUMN best_fitness REAL;

UPDATE experiments SET
  evaluations_done = (SELECT COUNT(*) FROM evaluations v WHERE v.experiment_id = experiments.id),
  generations_done = (SELECT COUNT(*) FROM generations g WHERE g.experiment_id = experiments.id),
  best_fitness = (SELECT MAX(fitness) FROM evaluations v WHERE v.experiment_id = experiments.id);

CREATE TRIGGER evaluations_count AFTER INSERT ON evaluations BEGIN
  UPDATE experiments SET evaluations_done = evaluations_done + 1,
    best_fitness = CASE WHEN best_fitness IS NULL OR NEW.fitness > best_fitness THEN NEW.fitness ELSE best_fitness END
  WHERE id = NEW.experiment_id;
END;

CREATE TRIGGER generations_count AFTER INSERT ON generations BEGIN
  UPDATE experiments SET generations_done = generations_done + 1 WHERE id = NEW.experiment_id;
END;

-- One generation's evaluations in id order (the generation filter of the API) without
-- scanning the experiment's other generations.
CREATE INDEX evaluations_by_generation ON evaluations (experiment_id, generation, id);
