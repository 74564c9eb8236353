-- The explicit servo's response time (trial.servo.velocity_response_s) became 2 ms by default.
-- An experiment stored before it has no such field in its configuration: it ran on the
-- one-step law (0), and read now it would get the new default. Resumed, it would then run its
-- remaining trials at steps finer than 2 ms (the robust conditions' 1 ms, a 0.5 ms trial) on
-- another servo law than its first ones, and a replay of a stored evaluation would not be the
-- trial that was stored. So the law it ran on is written into it. At the default 2 ms step the
-- two laws are the same to the bit. Constraint-servo experiments have no response time.
UPDATE experiments
   SET config = json_set(config, '$.trial.servo.velocity_response_s', 0.0)
 WHERE json_valid(config)
   AND json_type(config, '$.trial.servo') = 'object'
   AND json_type(config, '$.trial.servo.velocity_response_s') IS NULL
   AND COALESCE(json_extract(config, '$.trial.servo.mode'), 'explicit') = 'explicit';
