# Start (walk = true) or stop (walk = false) the gait from its genes: the ten of Table I (its
# units), then the feedback model's four gains (0 for the paper's open-loop CPG).
# Published on /nao/gait/command.
std_msgs/Header header
bool walk
float64 frequency_hz
float64 hip_pitch_amplitude_deg
float64 hip_pitch_offset_deg
float64 knee_pitch_amplitude_deg
float64 knee_pitch_phase_rad
float64 knee_pitch_offset_deg
float64 ankle_pitch_amplitude_deg
float64 ankle_pitch_phase_rad
float64 ankle_pitch_offset_deg
float64 swing_amplitude
float64 ankle_pitch_gyro_gain_s
float64 ankle_roll_gyro_gain_s
float64 hip_roll_gyro_gain_s
float64 heading_gain_per_rad
