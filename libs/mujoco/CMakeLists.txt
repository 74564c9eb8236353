# The MuJoCo engine behind the Engine interface (libs/sim/include/evogait/sim/engine.h).
find_package(mujoco REQUIRED)
add_library(evogait_mujoco src/mujoco_world.cpp)
target_include_directories(evogait_mujoco PUBLIC include)
target_link_libraries(evogait_mujoco PUBLIC evogait_sim_core PRIVATE mujoco::mujoco)
evogait_target_defaults(evogait_mujoco)
