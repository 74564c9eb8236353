#include "evogait/gait/genome.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evogait/common/error.h"

namespace evogait::gait {
namespace {

std::string ErrorOf(const nlohmann::json& j) {
  try {
    GenomeFromJson(j);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    return e.what();
  }
  return "";
}

nlohmann::json Example() {
  return nlohmann::json::parse(R"({"frequency_hz": 1.0, "hip_pitch_amplitude_deg": 20,
    "hip_pitch_offset_deg": -25, "knee_pitch_amplitude_deg": 20, "knee_pitch_phase_rad": 1.57,
    "knee_pitch_offset_deg": 40, "ankle_pitch_amplitude_deg": 10, "ankle_pitch_phase_rad": 0,
    "ankle_pitch_offset_deg": -20, "swing_amplitude": 30})");
}

}  // namespace

// The nine genes other than the frequency span the paper's "2^51 possible walking gaits".
TEST(Genome, GridSizeIsAboutTwoToThe51) {
  const double bits = Log2GridSizeWithoutFrequency();
  EXPECT_GT(bits, 51.0);
  EXPECT_LT(bits, 52.0);
}

// Table I ranges and level counts, gene by gene.
// FindGene finds every declared gene by its key, Table I's and the feedback model's, and
// nothing else.
TEST(Genome, FindGeneByKey) {
  for (const auto& s : GeneSpecs()) EXPECT_EQ(FindGene(s.key), &s) << s.key;
  ASSERT_NE(FindGene("heading_gain_per_rad"), nullptr);
  EXPECT_TRUE(FindGene("heading_gain_per_rad")->feedback);
  EXPECT_FALSE(FindGene("swing_amplitude")->feedback);
  EXPECT_EQ(FindGene("speed_mps"), nullptr);
}

TEST(Genome, TableOneRanges) {
  const auto& s = GeneSpecs();
  EXPECT_EQ(s[1].key, "hip_pitch_amplitude_deg");
  EXPECT_EQ(s[1].max, 62.0);
  EXPECT_EQ(s[2].min, -100.0);
  EXPECT_EQ(s[2].levels, 125);
  EXPECT_DOUBLE_EQ(s[4].min, -2.0 * std::numbers::pi);
  EXPECT_EQ(s[4].levels, 12);
  EXPECT_EQ(s[8].min, -75.0);
  EXPECT_EQ(s[8].max, 45.0);
  EXPECT_EQ(s[9].levels, 100);
}

// Grid levels include both ends for ordinary genes and exclude max for phases.
TEST(Genome, LevelsAndNearestLevel) {
  const auto& s = GeneSpecs();
  EXPECT_DOUBLE_EQ(s[1].Level(0), 0.0);
  EXPECT_DOUBLE_EQ(s[1].Level(61), 62.0);
  EXPECT_DOUBLE_EQ(s[7].Level(0), -std::numbers::pi);
  EXPECT_NEAR(s[7].Level(5), 2.0 * std::numbers::pi / 3.0, 1e-12);
  EXPECT_EQ(s[7].NearestLevel(std::numbers::pi), 0);  // +pi is the same phase as -pi
  for (int k = 0; k < s[2].levels; ++k) EXPECT_EQ(s[2].NearestLevel(s[2].Level(k)), k);
}

// The issue's example genome parses, and JSON round-trips at full double precision.
TEST(Genome, JsonRoundTripIsExact) {
  Genome g = GenomeFromJson(Example());
  EXPECT_EQ(g.hip_pitch_offset_deg, -25.0);
  g.knee_pitch_phase_rad = 1.0 / 3.0;
  g.swing_amplitude = 30.000000000000004;
  const Genome back = GenomeFromJson(nlohmann::json::parse(ToJson(g).dump()));
  EXPECT_EQ(back, g);
}

// Bad input is rejected with a message that names the field.
TEST(Genome, ValidationNamesTheField) {
  auto j = Example();
  j["hip_pitch_amplitude_deg"] = 70;
  EXPECT_NE(ErrorOf(j).find("hip_pitch_amplitude_deg"), std::string::npos);
  j = Example();
  j["knee_gain"] = 1;
  EXPECT_EQ(ErrorOf(j), "knee_gain: unknown field");
  j = Example();
  j.erase("swing_amplitude");
  EXPECT_EQ(ErrorOf(j), "swing_amplitude: missing field");
  j = Example();
  j["frequency_hz"] = "fast";
  EXPECT_EQ(ErrorOf(j), "frequency_hz: expected a number");
  EXPECT_EQ(ErrorOf(nlohmann::json::array()), "document: expected a JSON object");
}

// A phase's grid spans one period: its levels are distinct angles, even for the knee, whose
// Table I range [-2 pi, 2 pi] spans two (12 levels 30 degrees apart, not 6 angles twice), and
// phi and phi + 2 pi, the same gait, snap to the same level.
TEST(Genome, PhaseLevelsAreDistinctAngles) {
  const double two_pi = 2.0 * std::numbers::pi;
  for (const auto& spec : GeneSpecs()) {
    if (!spec.periodic) continue;
    SCOPED_TRACE(std::string(spec.key));
    EXPECT_DOUBLE_EQ(spec.SearchMax() - spec.SearchMin(), two_pi);
    EXPECT_GE(spec.SearchMin(), spec.min);
    EXPECT_LE(spec.SearchMax(), spec.max);
    for (int a = 0; a < spec.levels; ++a)
      for (int b = a + 1; b < spec.levels; ++b) {
        const double d = std::remainder(spec.Level(a) - spec.Level(b), two_pi);
        EXPECT_GT(std::fabs(d), 1e-9) << "levels " << a << " and " << b << " are the same angle";
      }
    for (int k = 0; k < spec.levels; ++k) {
      const double phi = spec.Level(k);
      EXPECT_EQ(spec.NearestLevel(phi), k);
      if (phi + two_pi <= spec.max) {
        EXPECT_EQ(spec.NearestLevel(phi + two_pi), k);
      }
      if (phi - two_pi >= spec.min) {
        EXPECT_EQ(spec.NearestLevel(phi - two_pi), k);
      }
    }
  }
  const auto& knee = GeneSpecs()[4];
  EXPECT_NEAR(knee.Level(1) - knee.Level(0), std::numbers::pi / 6.0, 1e-12);
  EXPECT_EQ(knee.NearestLevel(1.0), knee.NearestLevel(1.0 - two_pi));
  EXPECT_DOUBLE_EQ(knee.SearchMin(), -std::numbers::pi);  // the ankle's period too
}

// Snapping moves every gene onto a grid level, and a grid genome is unchanged by it.
TEST(Genome, SnapToLevels) {
  Genome g = GenomeFromJson(Example());
  g.hip_pitch_amplitude_deg = 20.3;
  const Genome s = SnapToLevels(g);
  const auto& spec = GeneSpecs()[1];
  EXPECT_DOUBLE_EQ(s.hip_pitch_amplitude_deg, spec.Level(spec.NearestLevel(20.3)));
  EXPECT_EQ(SnapToLevels(s), s);
}

}  // namespace evogait::gait
