-- Recent evaluations of one experiment in insertion order (progress rate, default listing).
CREATE INDEX evaluations_by_experiment ON evaluations (experiment_id, id);
