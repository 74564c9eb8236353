# Start (walk = true) or stop (walk = false) the CPG gait from its ten genes (Table I units).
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
