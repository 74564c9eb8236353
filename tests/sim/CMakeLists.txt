# The engine-neutral core: it links no engine.
evogait_add_test(sim_tests
  SOURCES options_test.cpp indicators_test.cpp fitness_test.cpp sim_model_test.cpp servo_test.cpp
          trial_json_test.cpp conditions_test.cpp sensors_test.cpp
  LIBS evogait_sim_core)

# Every output of the indicators, so it links the store, the DDS types and the gateway's views.
evogait_add_test(indicator_table_tests SOURCES indicator_table_test.cpp
  LIBS evogait_sim_core evogait_store evogait_dds evogait_gateway SQLite::SQLite3)
