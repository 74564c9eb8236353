#include "evogait/gait/genome.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"

namespace evogait::gait {
namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

double GeneSpec::Level(int k) const {
  const int divisions = periodic ? levels : levels - 1;
  return min + (max - min) * static_cast<double>(k) / static_cast<double>(divisions);
}

int GeneSpec::NearestLevel(double v) const {
  const int divisions = periodic ? levels : levels - 1;
  const double clamped = std::clamp(v, min, max);
  const double pos = (clamped - min) / (max - min) * static_cast<double>(divisions);
  int k = static_cast<int>(std::lround(pos));
  if (periodic && k == levels) k = 0;  // max is the same phase as min
  return std::clamp(k, 0, levels - 1);
}

const std::array<GeneSpec, kGeneCount>& GeneSpecs() {
  static const std::array<GeneSpec, kGeneCount> specs = {{
      {"frequency_hz", 0.1, 2.5, 25, false},
      {"hip_pitch_amplitude_deg", 0.0, 62.0, 62, false},
      {"hip_pitch_offset_deg", -100.0, 25.0, 125, false},
      {"knee_pitch_amplitude_deg", 0.0, 65.0, 65, false},
      {"knee_pitch_phase_rad", -2.0 * kPi, 2.0 * kPi, 12, true},
      {"knee_pitch_offset_deg", 0.0, 130.0, 130, false},
      {"ankle_pitch_amplitude_deg", 0.0, 60.0, 60, false},
      {"ankle_pitch_phase_rad", -kPi, kPi, 6, true},
      {"ankle_pitch_offset_deg", -75.0, 45.0, 120, false},
      {"swing_amplitude", 0.0, 100.0, 100, false},
  }};
  return specs;
}

std::array<double, kGeneCount> ToVector(const Genome& g) {
  return {g.frequency_hz,           g.hip_pitch_amplitude_deg,  g.hip_pitch_offset_deg,
          g.knee_pitch_amplitude_deg, g.knee_pitch_phase_rad,   g.knee_pitch_offset_deg,
          g.ankle_pitch_amplitude_deg, g.ankle_pitch_phase_rad, g.ankle_pitch_offset_deg,
          g.swing_amplitude};
}

Genome FromVector(const std::array<double, kGeneCount>& v) {
  Genome g;
  g.frequency_hz = v[0];
  g.hip_pitch_amplitude_deg = v[1];
  g.hip_pitch_offset_deg = v[2];
  g.knee_pitch_amplitude_deg = v[3];
  g.knee_pitch_phase_rad = v[4];
  g.knee_pitch_offset_deg = v[5];
  g.ankle_pitch_amplitude_deg = v[6];
  g.ankle_pitch_phase_rad = v[7];
  g.ankle_pitch_offset_deg = v[8];
  g.swing_amplitude = v[9];
  return g;
}

static void ValidateNamed(const Genome& g, std::string_view path) {
  const auto v = ToVector(g);
  const auto& specs = GeneSpecs();
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const std::string name = JoinPath(path, specs[i].key);
    if (!std::isfinite(v[i])) ThrowInvalid(name + ": must be a finite number");
    if (v[i] < specs[i].min || v[i] > specs[i].max) {
      ThrowInvalid(name + ": " + FormatNumber(v[i]) + " is outside [" +
                   FormatNumber(specs[i].min) + ", " + FormatNumber(specs[i].max) + "]");
    }
  }
}

void Validate(const Genome& g) { ValidateNamed(g, ""); }

Genome GenomeFromJson(const nlohmann::json& j, std::string_view path) {
  const auto& specs = GeneSpecs();
  RequireObjectWithKeys(j, path,
                        {specs[0].key, specs[1].key, specs[2].key, specs[3].key, specs[4].key,
                         specs[5].key, specs[6].key, specs[7].key, specs[8].key, specs[9].key});
  std::array<double, kGeneCount> v{};
  for (std::size_t i = 0; i < kGeneCount; ++i) v[i] = ReadNumber(j, specs[i].key, path);
  Genome g = FromVector(v);
  ValidateNamed(g, path);
  return g;
}

nlohmann::json ToJson(const Genome& g) {
  nlohmann::json j = nlohmann::json::object();
  const auto v = ToVector(g);
  const auto& specs = GeneSpecs();
  for (std::size_t i = 0; i < kGeneCount; ++i) j[std::string(specs[i].key)] = v[i];
  return j;
}

Genome SnapToLevels(const Genome& g) {
  auto v = ToVector(g);
  const auto& specs = GeneSpecs();
  for (std::size_t i = 0; i < kGeneCount; ++i) v[i] = specs[i].Level(specs[i].NearestLevel(v[i]));
  return FromVector(v);
}

double Log2GridSizeWithoutFrequency() {
  double bits = 0.0;
  const auto& specs = GeneSpecs();
  for (std::size_t i = 1; i < kGeneCount; ++i) bits += std::log2(specs[i].levels);
  return bits;
}

}  // namespace evogait::gait
