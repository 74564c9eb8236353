#include "evogait/evolve/search_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "evogait/common/error.h"
#include "test_functions.h"

namespace evogait::evolve {
namespace {

constexpr double kPi = std::numbers::pi;

// An amplitude (0..60, 61 levels), a phase (-pi..pi, 6 levels) and a fixed frequency.
SearchSpace MixedSpace() {
  SearchSpace s;
  s.dims.push_back({"amplitude_deg", 0.0, 60.0, 61, false, std::nullopt});
  s.dims.push_back({"phase_rad", -kPi, kPi, 6, true, std::nullopt});
  s.dims.push_back({"frequency_hz", 0.1, 2.5, 25, false, 1.0});
  return s;
}

// Expects Validate() to throw an Error whose message contains `field`.
void ExpectInvalid(const SearchSpace& s, const std::string& field) {
  try {
    s.Validate();
    FAIL() << "expected an error naming " << field;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

// The ends of the grid follow the two conventions: non-periodic includes max, periodic stops
// one step short of it.
TEST(SearchSpaceTest, LevelEndsFollowPeriodicity) {
  const SearchSpace s = MixedSpace();
  s.Validate();
  EXPECT_EQ(s.Level(0, 0), 0.0);
  EXPECT_EQ(s.Level(0, 60), 60.0);
  EXPECT_DOUBLE_EQ(s.Level(0, 1), 1.0);
  EXPECT_EQ(s.Level(1, 0), -kPi);
  EXPECT_NEAR(s.Level(1, 5), -kPi + 5.0 * (2.0 * kPi) / 6.0, 1e-12);
  EXPECT_LT(s.Level(1, 5), kPi);
}

// NearestLevel(Level(k)) == k for every level of every dimension.
TEST(SearchSpaceTest, LevelRoundTrip) {
  const SearchSpace s = MixedSpace();
  for (std::size_t d = 0; d < s.size(); ++d) {
    for (long long k = 0; k < s.dims[d].levels; ++k) {
      EXPECT_EQ(s.NearestLevel(d, s.Level(d, k)), k) << s.dims[d].name << " level " << k;
    }
  }
}

// Values between levels go to the closer one; non-periodic values outside the range go to the
// end levels.
TEST(SearchSpaceTest, NearestLevelRoundsAndClamps) {
  const SearchSpace s = MixedSpace();
  EXPECT_EQ(s.NearestLevel(0, 10.4), 10);
  EXPECT_EQ(s.NearestLevel(0, 10.6), 11);
  EXPECT_EQ(s.NearestLevel(0, -7.0), 0);
  EXPECT_EQ(s.NearestLevel(0, 1000.0), 60);
}

// Periodic values wrap: just below max is level 0 (the same phase as min), and a value a whole
// period away has the same level.
TEST(SearchSpaceTest, NearestLevelWrapsPeriodic) {
  const SearchSpace s = MixedSpace();
  const double step = 2.0 * kPi / 6.0;
  EXPECT_EQ(s.NearestLevel(1, kPi - 0.1 * step), 0);
  EXPECT_EQ(s.NearestLevel(1, kPi), 0);
  EXPECT_EQ(s.NearestLevel(1, s.Level(1, 2) + 2.0 * kPi), 2);
  EXPECT_EQ(s.NearestLevel(1, s.Level(1, 4) - 4.0 * kPi), 4);
}

// Clamp clips non-periodic genes and wraps periodic ones into [min, max).
TEST(SearchSpaceTest, ClampClipsAndWraps) {
  const SearchSpace s = MixedSpace();
  const Point c = s.Clamp({75.0, kPi + 0.5, 3.0});
  EXPECT_EQ(c[0], 60.0);
  EXPECT_NEAR(c[1], -kPi + 0.5, 1e-12);
  EXPECT_EQ(c[2], 2.5);  // Clamp alone does not set fixed genes

  EXPECT_EQ(s.Clamp({-1.0, kPi, 1.0})[1], -kPi);  // max is min again
  EXPECT_NEAR(s.Clamp({0.0, -kPi - 0.5, 1.0})[1], kPi - 0.5, 1e-12);
  const Point far = s.Clamp({0.0, 7.0 * kPi + 0.25, 1.0});
  EXPECT_NEAR(far[1], -kPi + 0.25, 1e-9);
  EXPECT_GE(far[1], -kPi);
  EXPECT_LT(far[1], kPi);
}

// Snap puts every gene on a grid value and fixed genes on their value; Repair also sets fixed
// genes without snapping the others.
TEST(SearchSpaceTest, SnapAndRepair) {
  const SearchSpace s = MixedSpace();
  const Point x = {12.3, 0.4, 2.0};
  const Point snapped = s.Snap(x);
  EXPECT_EQ(snapped[0], s.Level(0, 12));
  EXPECT_EQ(snapped[1], s.Level(1, s.NearestLevel(1, 0.4)));
  EXPECT_EQ(snapped[2], 1.0);
  const Point repaired = s.Repair({12.3, 0.4, 2.0}, false);
  EXPECT_EQ(repaired[0], 12.3);
  EXPECT_EQ(repaired[1], 0.4);
  EXPECT_EQ(repaired[2], 1.0);
  EXPECT_EQ(s.Repair({12.3, 0.4, 2.0}, true), snapped);
}

// ToUnit maps the range onto [0, 1] and FromUnit inverts it.
TEST(SearchSpaceTest, UnitMappingRoundTrip) {
  const SearchSpace s = MixedSpace();
  const Point x = {45.0, 0.5 * kPi, 1.7};
  const std::vector<double> u = s.ToUnit(x);
  EXPECT_DOUBLE_EQ(u[0], 0.75);
  EXPECT_DOUBLE_EQ(u[1], 0.75);
  EXPECT_DOUBLE_EQ(u[2], (1.7 - 0.1) / 2.4);
  const Point back = s.FromUnit(u);
  for (std::size_t d = 0; d < x.size(); ++d) EXPECT_NEAR(back[d], x[d], 1e-12);
  EXPECT_EQ(s.FromUnit({0.0, 0.0, 0.0})[0], 0.0);
  EXPECT_EQ(s.FromUnit({1.0, 1.0, 1.0})[2], 2.5);
}

// FreeDims lists the dimensions without a fixed value, and the grid is counted over them.
TEST(SearchSpaceTest, FreeDimsAndGridCount) {
  const SearchSpace s = MixedSpace();
  EXPECT_EQ(s.FreeDims(), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(s.GridPointCount(), 61u * 6u);
}

// A grid of more than 2^63 points cannot be indexed; exactly 2^63 can.
TEST(SearchSpaceTest, GridCountOverflowThrows) {
  SearchSpace s;
  for (int i = 0; i < 63; ++i) {
    s.dims.push_back({testing::Numbered("b", i), 0.0, 1.0, 2, false, {}});
  }
  EXPECT_EQ(s.GridPointCount(), std::uint64_t{1} << 63);
  s.dims.push_back({"one_more", 0.0, 1.0, 2, false, {}});
  EXPECT_THROW(s.GridPointCount(), Error);
  s.dims.back().fixed = 0.5;  // fixed dimensions are not part of the grid
  EXPECT_EQ(s.GridPointCount(), std::uint64_t{1} << 63);
}

// Each kind of bad dimension is rejected with a message naming the dimension and field.
TEST(SearchSpaceTest, ValidationNamesTheDimension) {
  SearchSpace s = MixedSpace();
  s.dims[0].levels = 1;
  ExpectInvalid(s, "amplitude_deg.levels");

  s = MixedSpace();
  s.dims[1].max = s.dims[1].min;
  ExpectInvalid(s, "phase_rad.max");

  s = MixedSpace();
  s.dims[0].min = std::nan("");
  ExpectInvalid(s, "amplitude_deg.min");

  s = MixedSpace();
  s.dims[2].fixed = 3.0;
  ExpectInvalid(s, "frequency_hz.fixed");

  s = MixedSpace();
  s.dims[1].fixed = kPi + 2.0;  // a fixed phase is any angle, set as given...
  EXPECT_NO_THROW(s.Validate());
  s.dims[1].fixed = std::nan("");  // ...but a number
  ExpectInvalid(s, "phase_rad.fixed");

  s = MixedSpace();
  s.dims[2].name = "amplitude_deg";
  ExpectInvalid(s, "amplitude_deg");

  s = MixedSpace();
  s.dims[1].name = "";
  ExpectInvalid(s, "dims[1].name");

  ExpectInvalid(SearchSpace{}, "dims");
}

// Points of the wrong size or with non-finite values are rejected.
TEST(SearchSpaceTest, BadPointsThrow) {
  const SearchSpace s = MixedSpace();
  EXPECT_THROW(s.Clamp({1.0, 2.0}), Error);
  EXPECT_THROW(s.Snap({1.0, 2.0, 3.0, 4.0}), Error);
  EXPECT_THROW(s.ToUnit({1.0, std::nan(""), 1.0}), Error);
  EXPECT_THROW(s.NearestLevel(0, std::nan("")), Error);
  EXPECT_THROW(s.Level(0, 61), Error);
  EXPECT_THROW(s.Level(3, 0), Error);
}

}  // namespace
}  // namespace evogait::evolve
