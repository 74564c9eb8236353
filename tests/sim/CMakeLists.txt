evogait_add_test(sim_tests
  SOURCES options_test.cpp indicators_test.cpp fitness_test.cpp sim_model_test.cpp
          physics_world_test.cpp trial_test.cpp trial_json_test.cpp robust_test.cpp
  LIBS evogait_sim)
