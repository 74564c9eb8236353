# The migrations are embedded in the library, so binaries need no files at run time.
set(EVOGAIT_MIGRATIONS
  0001_initial.sql
  0002_query_indexes.sql
  0003_evaluations_by_experiment.sql
  0004_artefacts_and_conditions.sql
  0005_physics_steps.sql
  0006_experiment_counters.sql
  0007_crosschecks.sql
  0008_gait_energy_and_steps.sql
  0009_nsga2.sql
  0010_servo_response_time.sql
  0011_experiment_leases.sql
  0012_swing_clearance.sql
  0013_feedback_gains.sql
  0014_centre_of_pressure.sql
)
set(migrations_cpp "${CMAKE_CURRENT_BINARY_DIR}/migrations_embedded.cpp")
set(body "// Generated from db/migrations by libs/store/CMakeLists.txt. Do not edit.\n#include \"migrations.h\"\nnamespace evogait::store {\nconst std::vector<Migration>& Migrations() {\n  static const std::vector<Migration> m = {\n")
foreach(file IN LISTS EVOGAIT_MIGRATIONS)
  set(path "${EVOGAIT_SOURCE_DIR}/db/migrations/${file}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
  file(READ "${path}" sql)
  string(REGEX MATCH "^[0-9]+" number "${file}")
  math(EXPR version "${number}")
  string(APPEND body "    {${version}, \"${file}\", R\"evogait_sql(${sql})evogait_sql\"},\n")
endforeach()
string(APPEND body "  };\n  return m;\n}\n}  // namespace evogait::store\n")
file(CONFIGURE OUTPUT "${migrations_cpp}" CONTENT "${body}" @ONLY)

add_library(evogait_store
  src/store.cpp
  ${migrations_cpp}
)
target_include_directories(evogait_store PUBLIC include PRIVATE src)
target_link_libraries(evogait_store PUBLIC evogait_common evogait_sim_core PRIVATE SQLite::SQLite3)
evogait_target_defaults(evogait_store)
