# The live robot: live::LiveRobot on DDS in ROS 2's wire conventions, with rendered cameras.
add_executable(evogait-robot robot_main.cpp robot_app.cpp)
target_link_libraries(evogait-robot PRIVATE evogait_live evogait_render evogait_dds evogait_ros2_msgs evogait_service)
evogait_target_defaults(evogait-robot)
