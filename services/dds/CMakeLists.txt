# DDS types generated from idl/ by fastddsgen at build time (never committed), and the small
# DDS layer the services share.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(idl "${EVOGAIT_SOURCE_DIR}/idl/evogait.idl")
# The options' types, generated from the code's declarations (evogait-sim schema --idl) and
# committed, so that other vendors' tools read the same file; Idl.OptionsAreCurrent checks it.
set(options_idl "${EVOGAIT_SOURCE_DIR}/idl/evogait_types.idl")
set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(gen_sources "${gen_dir}/evogait.cxx" "${gen_dir}/evogaitPubSubTypes.cxx"
                "${gen_dir}/evogait_types.cxx" "${gen_dir}/evogait_typesPubSubTypes.cxx")
set(gen_headers "${gen_dir}/evogait.h" "${gen_dir}/evogaitPubSubTypes.h"
                "${gen_dir}/evogait_types.h" "${gen_dir}/evogait_typesPubSubTypes.h")
add_custom_command(
  OUTPUT ${gen_sources} ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}"
  COMMAND ${FASTDDSGEN} -replace -d "${gen_dir}" "${idl}" "${options_idl}"
  DEPENDS "${idl}" "${options_idl}"
  COMMENT "fastddsgen idl/evogait.idl idl/evogait_types.idl"
  VERBATIM)

# Generated code is compiled without our -Werror and included as a system header.
add_library(evogait_msgs ${gen_sources})
target_include_directories(evogait_msgs SYSTEM PUBLIC "${gen_dir}")
target_link_libraries(evogait_msgs PUBLIC fastrtps fastcdr)

# ROS 2's message types on the wire (idl/ros2.idl), for the live robot.
set(ros2_idl "${EVOGAIT_SOURCE_DIR}/idl/ros2.idl")
set(ros2_sources "${gen_dir}/ros2.cxx" "${gen_dir}/ros2PubSubTypes.cxx")
add_custom_command(
  OUTPUT ${ros2_sources} "${gen_dir}/ros2.h" "${gen_dir}/ros2PubSubTypes.h"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}"
  COMMAND ${FASTDDSGEN} -replace -d "${gen_dir}" "${ros2_idl}"
  DEPENDS "${ros2_idl}"
  COMMENT "fastddsgen idl/ros2.idl"
  VERBATIM)
add_library(evogait_ros2_msgs ${ros2_sources})
target_include_directories(evogait_ros2_msgs SYSTEM PUBLIC "${gen_dir}")
target_link_libraries(evogait_ros2_msgs PUBLIC fastrtps fastcdr)

add_library(evogait_dds
  src/participant.cpp
  src/convert.cpp
  src/worker_filter.cpp
)
target_include_directories(evogait_dds PUBLIC include)
target_link_libraries(evogait_dds PUBLIC evogait_msgs evogait_sim_core)
evogait_target_defaults(evogait_dds)

# Which trial runs on which worker: pure bookkeeping (no DDS, no clock), tested on its own.
add_library(evogait_dispatcher src/dispatcher.cpp)
target_include_directories(evogait_dispatcher PUBLIC include)
evogait_target_defaults(evogait_dispatcher)

# The simulator farm over DDS as an experiment::Evaluator: the one scheduler of every service
# that sends trials to workers (the evolution service, the gateway).
add_library(evogait_remote_farm src/remote_farm.cpp)
target_link_libraries(evogait_remote_farm PUBLIC evogait_dds evogait_dispatcher evogait_experiment)
evogait_target_defaults(evogait_remote_farm)
