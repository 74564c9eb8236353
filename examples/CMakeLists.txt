# Example clients of the project's services.
add_executable(evogait-nao-client nao_client.cpp)
target_link_libraries(evogait-nao-client PRIVATE evogait_dds evogait_ros2_msgs evogait_gait evogait_render CLI11::CLI11)
evogait_target_defaults(evogait-nao-client)
