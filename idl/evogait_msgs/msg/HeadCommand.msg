# HeadYaw and HeadPitch. Published on /nao/head/command.
uint8 POSITION=0
uint8 VELOCITY=1
std_msgs/Header header
uint8 mode      # POSITION: yaw and pitch in rad, reached at full speed; VELOCITY: rad/s, held
float64 yaw
float64 pitch
