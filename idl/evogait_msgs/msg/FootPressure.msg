# The foot pressure sensors, four per foot: front-left, front-right, rear-left, rear-right (N,
# each 0-25). Published on /nao/fsr at the control rate.
std_msgs/Header header
float64[4] left_n
float64[4] right_n
