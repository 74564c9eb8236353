#include "evogait/gait/genome.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/common/fields_json.h"

namespace evogait::gait {
namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

double GeneSpec::SearchMin() const { return periodic ? 0.5 * (min + max) - kPi : min; }
double GeneSpec::SearchMax() const { return periodic ? 0.5 * (min + max) + kPi : max; }

double GeneSpec::Level(int k) const {
  const int divisions = periodic ? levels : levels - 1;
  return SearchMin() + (SearchMax() - SearchMin()) * static_cast<double>(k) / static_cast<double>(divisions);
}

int GeneSpec::NearestLevel(double v) const {
  const int divisions = periodic ? levels : levels - 1;
  double clamped = std::clamp(v, min, max);
  if (periodic) {  // into the searched period: the same angle
    clamped = SearchMin() + std::fmod(clamped - SearchMin(), 2.0 * kPi);
    if (clamped < SearchMin()) clamped += 2.0 * kPi;
  }
  const double pos = (clamped - SearchMin()) / (SearchMax() - SearchMin()) * static_cast<double>(divisions);
  int k = static_cast<int>(std::lround(pos));
  if (periodic && k == levels) k = 0;  // max is the same phase as min
  return std::clamp(k, 0, levels - 1);
}

const std::array<GeneSpec, kGeneCount>& GeneSpecs() {
  static const std::array<GeneSpec, kGeneCount> specs = {{
      {"frequency_hz", 0.1, 2.5, 25, false, false, "Common frequency of all oscillators (Hz).", &Genome::frequency_hz},
      {"hip_pitch_amplitude_deg", 0.0, 62.0, 62, false, false, "Hip pitch amplitude (degrees).", &Genome::hip_pitch_amplitude_deg},
      {"hip_pitch_offset_deg", -100.0, 25.0, 125, false, false, "Hip pitch offset (degrees).", &Genome::hip_pitch_offset_deg},
      {"knee_pitch_amplitude_deg", 0.0, 65.0, 65, false, false, "Knee pitch amplitude (degrees).", &Genome::knee_pitch_amplitude_deg},
      {"knee_pitch_phase_rad", -2.0 * kPi, 2.0 * kPi, 12, true, false, "Knee pitch phase relative to the hip (radians).",
       &Genome::knee_pitch_phase_rad},
      {"knee_pitch_offset_deg", 0.0, 130.0, 130, false, false, "Knee pitch offset (degrees).", &Genome::knee_pitch_offset_deg},
      {"ankle_pitch_amplitude_deg", 0.0, 60.0, 60, false, false, "Ankle pitch amplitude (degrees).", &Genome::ankle_pitch_amplitude_deg},
      {"ankle_pitch_phase_rad", -kPi, kPi, 6, true, false, "Ankle pitch phase relative to the hip (radians).", &Genome::ankle_pitch_phase_rad},
      {"ankle_pitch_offset_deg", -75.0, 45.0, 120, false, false, "Ankle pitch offset (degrees).", &Genome::ankle_pitch_offset_deg},
      {"swing_amplitude", 0.0, 100.0, 100, false, false, "Lateral swing amplitude, coupling hip and ankle roll (percent).",
       &Genome::swing_amplitude},
      {"ankle_pitch_gyro_gain_s", -0.3, 0.3, 61, false, true,
       "Feedback: both ankles' pitch correction per torso pitch rate (rad per rad/s).", &Genome::ankle_pitch_gyro_gain_s},
      {"ankle_roll_gyro_gain_s", -0.3, 0.3, 61, false, true,
       "Feedback: both ankles' roll correction per torso roll rate (rad per rad/s).", &Genome::ankle_roll_gyro_gain_s},
      {"hip_roll_gyro_gain_s", -0.3, 0.3, 61, false, true,
       "Feedback: both hips' roll correction per torso roll rate (rad per rad/s).", &Genome::hip_roll_gyro_gain_s},
      {"heading_gain_per_rad", -3.0, 3.0, 61, false, true,
       "Feedback: stride asymmetry per radian of integrated heading (left hip amplitude x (1 + k yaw), right x (1 - k "
       "yaw)).",
       &Genome::heading_gain_per_rad},
  }};
  return specs;
}

const GeneSpec* FindGene(std::string_view key) {
  for (const auto& s : GeneSpecs())
    if (s.key == key) return &s;
  return nullptr;
}

std::array<double, kGeneCount> ToVector(const Genome& g) {
  std::array<double, kGeneCount> v{};
  for (std::size_t i = 0; i < kGeneCount; ++i) v[i] = g.*GeneSpecs()[i].field;
  return v;
}

Genome FromVector(const std::array<double, kGeneCount>& v) {
  Genome g;
  for (std::size_t i = 0; i < kGeneCount; ++i) g.*GeneSpecs()[i].field = v[i];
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
  std::vector<std::string_view> keys;
  for (const auto& s : specs) keys.push_back(s.key);
  fields::RequireKnownKeys(j, path, keys);
  Genome g;
  for (const auto& s : specs) {
    if (s.feedback && !j.contains(s.key)) continue;  // the open-loop CPG: 0
    g.*s.field = ReadNumber(j, s.key, path);
  }
  ValidateNamed(g, path);
  return g;
}

bool ClosedLoop(const Genome& g) {
  for (const auto& s : GeneSpecs())
    if (s.feedback && g.*s.field != 0.0) return true;
  return false;
}

nlohmann::json GenomeSchema() {
  nlohmann::json properties = nlohmann::json::object();
  nlohmann::json required = nlohmann::json::array();
  for (const auto& s : GeneSpecs()) {
    properties[std::string(s.key)] = {{"type", "number"}, {"minimum", s.min}, {"maximum", s.max}, {"description", s.meaning}};
    if (!s.feedback) required.push_back(s.key);
  }
  return {{"type", "object"},
          {"description",
           "The ten genes of Table I, all required, and the feedback model's four gains (0 when left out); full "
           "double precision."},
          {"additionalProperties", false},
          {"required", required},
          {"properties", properties}};
}

nlohmann::json ToJson(const Genome& g) {
  nlohmann::json j = nlohmann::json::object();
  const auto v = ToVector(g);
  const auto& specs = GeneSpecs();
  const bool closed = ClosedLoop(g);
  for (std::size_t i = 0; i < kGeneCount; ++i)
    if (closed || !specs[i].feedback) j[std::string(specs[i].key)] = v[i];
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
  for (std::size_t i = 1; i < kTableIGeneCount; ++i) bits += std::log2(specs[i].levels);
  return bits;
}

}  // namespace evogait::gait
