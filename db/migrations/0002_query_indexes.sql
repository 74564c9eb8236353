-- Indexes for the queries users and the API run most: best evaluations of an experiment and
-- experiments by status.
CREATE INDEX evaluations_by_fitness ON evaluations (experiment_id, fitness DESC);
CREATE INDEX experiments_by_status ON experiments (status, id);
