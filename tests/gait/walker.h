// A walking genome for the gait library's tests (Table I's genes, no feedback).
#pragma once

#include "evogait/gait/genome.h"

namespace evogait::gait::test_genomes {

inline Genome Walker() {
  Genome g;
  g.frequency_hz = 1.25;
  g.hip_pitch_amplitude_deg = 20;
  g.hip_pitch_offset_deg = -25;
  g.knee_pitch_amplitude_deg = 15;
  g.knee_pitch_phase_rad = -1.2;
  g.knee_pitch_offset_deg = 40;
  g.ankle_pitch_amplitude_deg = 10;
  g.ankle_pitch_phase_rad = 0.7;
  g.ankle_pitch_offset_deg = -20;
  g.swing_amplitude = 50;
  return g;
}

}  // namespace evogait::gait::test_genomes
