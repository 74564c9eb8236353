# Position goals by URDF joint name, reached at a fraction of each joint's maximum speed
# (NAOqi ALMotion.setAngles). Published on /joint_commands.
std_msgs/Header header
string[] names
float64[] angles
float64 fraction_max_speed
