add_library(evogait_gait
  src/genome.cpp
  src/cpg.cpp
  src/controller.cpp
)
target_include_directories(evogait_gait PUBLIC include)
target_link_libraries(evogait_gait PUBLIC evogait_common)
evogait_target_defaults(evogait_gait)
