// evogait-sim as a user runs it: a real process, its stdout JSON, its errors and exit codes.
#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <set>
#include <nlohmann/json.hpp>

#include "process_util.h"

namespace {

const std::string kGenomes = std::string(EVOGAIT_CONFIG_DIR) + "/genomes/";

std::string Sim() { return BinDir() + "/evogait-sim"; }

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

// Checks a bad input: exit code 2 (as the README promises), one line on stderr that mentions
// `needle`, nothing on stdout.
void ExpectOneLineError(const RunResult& r, const std::string& needle) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace

// evaluate prints one JSON object with every indicator the README promises, and no other.
TEST(SimCli, EvaluatePrintsIndicators) {
  const RunResult r = RunCommand(Sim() + " evaluate --genome " + kGenomes + "walking.json --duration 2 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const std::set<std::string> promised = {
      "distance_m",   "speed_mps",    "lateral_deviation_m", "accumulated_deviation_m", "fell",
      "fall_time_s",  "gait_time_s",  "sim_time_s",          "max_tilt_deg",            "min_torso_height_m",
      "physics_steps", "foot_slip_mps", "flight_share",      "step_frequency_hz",       "step_length_m",
      "swing_clearance_m", "cop_margin_min_m", "cop_within_share", "mechanical_work_j", "cost_of_transport", "fitness"};
  std::set<std::string> printed;
  for (const auto& item : j.items()) printed.insert(item.key());
  EXPECT_EQ(printed, promised);
  EXPECT_EQ(j["physics_steps"].get<long long>(), 1500);  // 3 s at 2 ms
  EXPECT_NEAR(j["sim_time_s"].get<double>(), 3.0, 1e-6);
  EXPECT_FALSE(j["fell"].get<bool>());
}

// The same command twice succeeds and prints byte-identical output.
TEST(SimCli, EvaluateIsDeterministic) {
  const std::string cmd = Sim() + " evaluate --genome " + kGenomes + "walking.json --duration 2";
  const RunResult a = RunCommand(cmd), b = RunCommand(cmd);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  ASSERT_TRUE(nlohmann::json::parse(a.out).contains("distance_m")) << a.out;
  EXPECT_EQ(a.out, b.out);
}

// --record writes a replayable trajectory file.
TEST(SimCli, RecordWritesTrajectory) {
  const std::string path = (std::filesystem::temp_directory_path() / "evogait-cli-record.json").string();
  const RunResult r = RunCommand(Sim() + " evaluate --genome " + kGenomes + "walking.json --duration 1 --record " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = nlohmann::json::parse(ReadAll(path));
  EXPECT_EQ(t["joint_names"].size(), 12u);
  EXPECT_EQ(t["frames"].size(), 101u);  // 2 s at 50 Hz plus the initial frame
  std::filesystem::remove(path);
}

// Bad input: a one-line error naming the problem and a non-zero exit, never a crash.
TEST(SimCli, BadInputGivesOneLineErrors) {
  ExpectOneLineError(RunCommand(Sim() + " evaluate --genome /nonexistent/genome.json"), "cannot open");
  ExpectOneLineError(RunCommand(Sim() + " evaluate --genome " + WriteTemp("evogait-bad1.json", "{\"frequency_hz\": ")),
                     "malformed JSON");
  std::string g = ReadAll(kGenomes + "walking.json");
  ExpectOneLineError(RunCommand(Sim() + " evaluate --genome " +
                         WriteTemp("evogait-bad2.json", g.replace(g.find('{'), 1, "{\"toe_deg\": 1, "))),
                     "toe_deg: unknown field");
  g = ReadAll(kGenomes + "walking.json");
  const auto pos = g.find("\"swing_amplitude\": 50.0");
  ASSERT_NE(pos, std::string::npos);
  ExpectOneLineError(
      RunCommand(Sim() + " evaluate --genome " +
          WriteTemp("evogait-bad3.json", g.replace(pos, 23, "\"swing_amplitude\": 500"))),
      "swing_amplitude");
  ExpectOneLineError(RunCommand(Sim() + " evaluate --genome " + kGenomes + "walking.json --duration -4"),
                     "duration_s");
  ExpectOneLineError(RunCommand(Sim() + " evaluate --db /nonexistent.sqlite --evaluation 1"), "no such file");
  ExpectOneLineError(RunCommand(Sim() + " validate --genome /nonexistent/genome.json"), "cannot open");
  ExpectOneLineError(RunCommand(Sim() + " bench --genome /nonexistent/genome.json"), "cannot open");
  ExpectOneLineError(RunCommand(Sim() + " evaluate --genome " + kGenomes + "walking.json --options /nonexistent.json"),
                     "cannot open");
}

// validate --ranges sets the physics every condition runs at. An --options setting that the
// conditions replace decides the nominal trial only, and a note on stderr says so; a bad ranges
// file is a one-line error that names the file and the field.
// --fall-tilt-deg, a stricter tilt limit: below the largest tilt the gait reaches every
// condition counts as a fall; above it the same trials survive, their tilt margins measured
// from the new limit.
TEST(SimCli, ValidateTakesAStricterTiltLimit) {
  const std::string base = Sim() + " validate --genome " + kGenomes + "walking.json --conditions 2 --seed 3";
  const RunResult plain = RunCommand(base);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto p = nlohmann::json::parse(plain.out);
  ASSERT_EQ(p["survival_rate"].get<double>(), 1.0);
  const double max_tilt = 50.0 - p["tilt_margin_deg"]["p90"].get<double>();  // the larger of the two
  ASSERT_GT(max_tilt, 1.0);
  const auto below = nlohmann::json::parse(RunCommand(base + " --fall-tilt-deg 1").out);
  EXPECT_EQ(below["survival_rate"].get<double>(), 0.0);
  const double above_deg = std::ceil(max_tilt) + 1.0;
  const auto above = nlohmann::json::parse(RunCommand(base + " --fall-tilt-deg " + std::to_string(above_deg)).out);
  EXPECT_EQ(above["survival_rate"].get<double>(), 1.0);
  EXPECT_NEAR(above["tilt_margin_deg"]["median"].get<double>(),
              p["tilt_margin_deg"]["median"].get<double>() - (50.0 - above_deg), 1e-9);
  const RunResult refused = RunCommand(base + " --fall-tilt-deg 0.5");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--fall-tilt-deg"), std::string::npos) << refused.err;
}

TEST(SimCli, ValidateTakesRangesAndNotesReplacedOptions) {
  const std::string ranges =
      WriteTemp("evogait-ranges.json", R"({"time_steps_s": [0.001], "solver_iterations": [20]})");
  const std::string options =
      WriteTemp("evogait-drawn.json", R"({"physics": {"solver_iterations": 50}})");
  const RunResult r = RunCommand(Sim() + " validate --genome " + kGenomes +
                                 "walking.json --conditions 2 --per-condition --ranges " + ranges +
                                 " --options " + options);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: every condition sets trial.physics.solver_iterations"),
            std::string::npos)
      << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["per_condition"].size(), 2u);
  for (const auto& c : j["per_condition"]) {
    EXPECT_EQ(c["condition"]["time_step_s"].get<double>(), 0.001);
    EXPECT_EQ(c["condition"]["solver_iterations"].get<int>(), 20);
  }
  const RunResult plain =
      RunCommand(Sim() + " validate --genome " + kGenomes + "walking.json --conditions 1");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(plain.err.empty()) << plain.err;
  const std::string bad = WriteTemp("evogait-bad-ranges.json", R"({"mass_spread": 0.9})");
  ExpectOneLineError(
      RunCommand(Sim() + " validate --genome " + kGenomes + "walking.json --ranges " + bad),
      bad + ": ranges.mass_spread");
  ExpectOneLineError(RunCommand(Sim() + " validate --genome " + kGenomes +
                                "walking.json --ranges /nonexistent.json"),
                     "cannot open");
}

// Bad usage (an unknown flag or subcommand, a missing one, a bad value) exits 2 as well; --help 0.
TEST(SimCli, BadUsageExitsTwo) {
  EXPECT_EQ(RunCommand(Sim() + " evaluate --genome " + kGenomes + "walking.json --frobnicate").exit_code, 2);
  EXPECT_EQ(RunCommand(Sim() + " fly").exit_code, 2);
  EXPECT_EQ(RunCommand(Sim()).exit_code, 2);
  EXPECT_EQ(RunCommand(Sim() + " validate --genome " + kGenomes + "walking.json --conditions 0").exit_code, 2);
  EXPECT_EQ(RunCommand(Sim() + " --help").exit_code, 0);
}

// bench prints its figures as JSON.
TEST(SimCli, BenchPrintsThroughput) {
  const RunResult r = RunCommand(Sim() + " bench --trials 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["steps_per_second"].get<double>(), 0.0);
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
  EXPECT_EQ(j["physics_steps"].get<int>(), 5500);
}

// export writes a NAOqi script that Python compiles, and refuses a gait the robot cannot follow
// with exit code 2 and the joint's name.
TEST(SimCli, ExportWritesAScriptAndRefusesOverLimitGaits) {
  const std::string path = (std::filesystem::temp_directory_path() / ("evogait-cli-export-" + std::to_string(getpid()) + ".py")).string();
  const RunResult r = RunCommand(Sim() + " export --genome " + kGenomes + "robust.json --format naoqi-python --output " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(ReadAll(path).find("angleInterpolation(NAMES, ANGLES, TIMES, True)"), std::string::npos);
  EXPECT_EQ(RunCommand("python3 -m py_compile " + path).exit_code, 0);
  std::filesystem::remove(path);
  const RunResult csv = RunCommand(Sim() + " export --genome " + kGenomes + "walking.json --format csv --duration 1");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("time_s,LHipYawPitch"), std::string::npos);
  auto bad = nlohmann::json::parse(ReadAll(kGenomes + "walking.json"));
  bad["knee_pitch_offset_deg"] = 0.0;
  bad["knee_pitch_amplitude_deg"] = 30.0;
  ExpectOneLineError(RunCommand(Sim() + " export --genome " + WriteTemp("evogait-export-bad.json", bad.dump())), "KneePitch at ");
}

// The indicators of every committed genome, exactly: the nominal trial in Bullet and in MuJoCo
// and three robust conditions in Bullet, against tests/sim/golden/committed_genomes.json, which
// the code of the time wrote (scripts/update-golden.sh, never this test). JSON numbers carry 17
// digits, so equal text is equal bits: a change meant to change no result proves it here.
TEST(SimCli, CommittedGenomesGiveTheGoldenIndicators) {
  nlohmann::json actual = nlohmann::json::object();
  for (const auto& entry : std::filesystem::directory_iterator(kGenomes)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    const std::string g = entry.path().string();
    for (const auto& [key, args] : std::vector<std::pair<std::string, std::string>>{
             {"bullet", "evaluate --genome " + g},
             {"mujoco", "evaluate --engine mujoco --genome " + g},
             {"robust", "validate --conditions 3 --seed 5 --per-condition --genome " + g}}) {
      const RunResult r = RunCommand(Sim() + " " + args);
      ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
      actual[name][key] = nlohmann::json::parse(r.out);
    }
  }
  ASSERT_GE(actual.size(), 10u);
  const std::string actual_path = std::filesystem::absolute("committed_genomes.actual.json").string();
  std::ofstream(actual_path) << actual.dump(1) << "\n";
  const std::string golden = std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/tests/sim/golden/committed_genomes.json";
  const auto expected = nlohmann::json::parse(ReadAll(golden), nullptr, false);
  ASSERT_FALSE(expected.is_discarded()) << "cannot read " << golden;
  for (const auto& [name, runs] : expected.items())
    for (const auto& [key, result] : runs.items())
      EXPECT_EQ(actual[name][key], result) << name << " " << key << " differs from " << golden << " (now: " << actual_path << ")";
  EXPECT_EQ(actual.size(), expected.size()) << "genomes added or removed: scripts/update-golden.sh";
}
