// The NAOqi export: its timeline against the CPG, the real joint limits, and the generated
// script run by a real Python interpreter against a recording stand-in for the NAOqi SDK.
#include "evogait/export/naoqi_export.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/gait/controller.h"

namespace evogait::exporter {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const robot::RobotModel& Nao() {
  static const auto model = robot::RobotModel::FromUrdf(ReadText(std::string(EVOGAIT_MODELS_DIR) + "/nao/nao_h25_v5.urdf"));
  return model;
}

gait::Genome Genome(const std::string& name) {
  return gait::GenomeFromJson(ParseJson(ReadText(std::string(EVOGAIT_CONFIG_DIR) + "/genomes/" + name), name));
}

int Shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A fresh directory for one test, removed at the end.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("evogait-export-" + std::to_string(getpid()) + "-" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// A stand-in for the NAOqi SDK in `dir`: every proxy call is recorded in calls.json, and an
// ALMemory.getListData reads 0.01 for every key.
void WriteStandInNaoqi(const fs::path& dir) {
  std::ofstream((dir / "naoqi.py").string()) << R"(import json, os
CALLS = []
class _Proxy(object):
    def __init__(self, name, ip, port):
        self.name = name
    def __getattr__(self, method):
        def call(*args):
            CALLS.append([self.name, method, list(args)])
            with open(os.path.join(os.path.dirname(__file__), "calls.json"), "w") as f:
                json.dump(CALLS, f)
            if method == "getListData":
                return [0.01] * len(args[0])
        return call
def ALProxy(name, ip, port):
    return _Proxy(name, ip, port)
)";
}

}  // namespace

// During the gait every exported angle is the CPG's blended target at the sample time; after
// it, the blend back ends exactly at the standing posture; times start after 0 and increase.
TEST(NaoqiExport, TimelineFollowsTheCpg) {
  ExportOptions o;
  o.duration_s = 3.0;
  o.rate_hz = 50.0;
  const auto genome = Genome("robust.json");
  const auto t = ExportTimeline(Nao(), genome, o);
  ASSERT_EQ(t.times_s.size(), 150u + 50u);
  EXPECT_EQ(t.names[0], "LHipYawPitch");
  EXPECT_EQ(t.names[11], "RAnkleRoll");
  EXPECT_DOUBLE_EQ(t.gait_end_s, 3.0);
  const auto pattern = gait::MakePattern(genome);
  for (std::size_t i = 0; i < 150; ++i) {
    const auto want = gait::BlendedTargets(pattern, t.times_s[i], o.blend_s);
    for (std::size_t j = 0; j < 12; ++j) EXPECT_NEAR(t.angles_rad[i][j], want[j], 1e-9) << i << " " << j;
  }
  const auto standing = gait::NeutralPosture();
  for (std::size_t j = 0; j < 12; ++j) EXPECT_NEAR(t.angles_rad.back()[j], standing[j], 1e-12);
  EXPECT_GT(t.times_s.front(), 0.0);
  for (std::size_t i = 1; i < t.times_s.size(); ++i) EXPECT_GT(t.times_s[i], t.times_s[i - 1]);
  EXPECT_NEAR(t.times_s.back(), 4.0, 1e-12);
}

// A gait that bends the knee backwards past its stop is refused, naming the joint and the time.
TEST(NaoqiExport, AngleOutsideTheJointIsRefused) {
  auto g = Genome("walking.json");
  g.knee_pitch_offset_deg = 0.0;
  g.knee_pitch_amplitude_deg = 30.0;  // the knee swings to -30 deg; its stop is near -5 deg
  try {
    ExportTimeline(Nao(), g, ExportOptions{});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    const std::string m = e.what();
    EXPECT_NE(m.find("KneePitch at "), std::string::npos) << m;
    EXPECT_NE(m.find("outside the joint's range"), std::string::npos) << m;
  }
}

// A gait faster than a joint's motor can turn is refused.
TEST(NaoqiExport, SpeedAboveTheJointsMaximumIsRefused) {
  auto g = Genome("walking.json");
  g.frequency_hz = 2.5;
  g.hip_pitch_amplitude_deg = 40.0;  // 0.70 rad x 15.7 rad/s = 11 rad/s, above 6.4 rad/s
  try {
    ExportTimeline(Nao(), g, ExportOptions{});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("HipPitch at "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("maximum speed"), std::string::npos) << e.what();
  }
}

// Bad options are refused by name.
TEST(NaoqiExport, BadOptionsAreRefused) {
  ExportOptions o;
  o.rate_hz = 0;
  EXPECT_THROW(ExportTimeline(Nao(), Genome("walking.json"), o), Error);
}

// The JSON and CSV forms carry the same samples and the provenance.
TEST(NaoqiExport, JsonAndCsvForms) {
  ExportOptions o;
  o.duration_s = 1.0;
  const auto t = ExportTimeline(Nao(), Genome("walking.json"), o);
  Provenance p{ParseJson(ReadText(std::string(EVOGAIT_CONFIG_DIR) + "/genomes/walking.json"), "g"), "walking.json", 7, "abc123"};
  const auto j = ToJson(t, p);
  EXPECT_EQ(j["names"].size(), 12u);
  EXPECT_EQ(j["times_s"].size(), t.times_s.size());
  EXPECT_EQ(j["angles_rad"][3][2].get<double>(), t.angles_rad[3][2]);
  EXPECT_EQ(j["provenance"]["seed"], 7);
  const std::string csv = ToCsv(t, p);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_NE(line.find("abc123"), std::string::npos);
  std::getline(lines, line);
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("time_s,LHipYawPitch,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, static_cast<int>(t.times_s.size()));
}

// The script compiles, and run against a stand-in NAOqi that records every call it wakes the
// robot, moves to the start posture, calls angleInterpolation with the 12 names, equal-length
// lists and strictly increasing times equal to the timeline, and rests at the end.
TEST(NaoqiExport, ScriptCompilesAndPlaysTheTimeline) {
  TempDir dir;
  ExportOptions o;
  o.duration_s = 2.0;
  const auto t = ExportTimeline(Nao(), Genome("robust.json"), o);
  Provenance p{nlohmann::json::object(), "robust.json", 3, "abc123"};
  const std::string script = ToNaoqiPython(t, p);
  EXPECT_NE(script.find("Commit: abc123"), std::string::npos);
  EXPECT_NE(script.find("Trial seed: 3"), std::string::npos);
  std::ofstream((dir.path / "gait.py").string()) << script;
  ASSERT_EQ(Shell("python3 -m py_compile " + (dir.path / "gait.py").string()), 0);

  WriteStandInNaoqi(dir.path);
  ASSERT_EQ(Shell("cd " + dir.path.string() + " && python3 gait.py --ip 10.0.0.2 > out.txt"), 0);
  const auto calls = nlohmann::json::parse(ReadText((dir.path / "calls.json").string()));
  std::vector<std::string> methods;
  for (const auto& c : calls) methods.push_back(c[1].get<std::string>());
  EXPECT_EQ(methods.front(), "wakeUp");
  EXPECT_EQ(methods.back(), "rest");
  nlohmann::json play;
  int interpolations = 0;
  for (const auto& c : calls)
    if (c[1] == "angleInterpolation") {
      ++interpolations;
      play = c[2];
    }
  ASSERT_EQ(interpolations, 2);  // the start posture, then the gait
  ASSERT_EQ(play.size(), 4u);
  const auto& names = play[0];
  const auto& angles = play[1];
  const auto& times = play[2];
  EXPECT_EQ(play[3], true);
  ASSERT_EQ(names.size(), 12u);
  ASSERT_EQ(angles.size(), 12u);
  ASSERT_EQ(times.size(), 12u);
  for (std::size_t j = 0; j < 12; ++j) {
    EXPECT_EQ(names[j], t.names[j]);
    ASSERT_EQ(angles[j].size(), t.times_s.size());
    ASSERT_EQ(times[j].size(), t.times_s.size());
    for (std::size_t i = 1; i < times[j].size(); ++i) EXPECT_GT(times[j][i].get<double>(), times[j][i - 1].get<double>());
    EXPECT_EQ(angles[j][17].get<double>(), t.angles_rad[17][j]);  // printed at full precision
  }
}

namespace {

gait::Genome FeedbackGait() {
  gait::Genome g = Genome("transfer-response.json");
  g.frequency_hz = 2.0;
  g.ankle_pitch_gyro_gain_s = 0.05;
  g.ankle_roll_gyro_gain_s = -0.04;
  g.hip_roll_gyro_gain_s = 0.03;
  g.heading_gain_per_rad = 1.5;
  return g;
}

}  // namespace

// A feedback gait's script runs the controller of gait/controller.h: its Controller, fed the
// same gyro readings at the same times as the C++ one, gives the same targets; it compiles; and
// against a stand-in NAOqi it reads the gyrometer, commands the 12 leg joints with setAngles
// every period, and rests at the end. It states the latency it assumes.
TEST(NaoqiExport, FeedbackScriptRunsTheSameController) {
  TempDir dir;
  const gait::Genome g = FeedbackGait();
  ExportOptions o;
  o.duration_s = 0.3;
  const auto t = ExportTimeline(Nao(), g, o);
  Provenance p{gait::ToJson(g), "feedback", 5, "abc123"};
  const std::string script = ToNaoqiScript(g, t, o, p);
  EXPECT_NE(script.find("ALMotion.setAngles"), std::string::npos);
  EXPECT_NE(script.find("Assumed latency from the robot's motion to the joints acting: 40 ms"), std::string::npos);
  std::ofstream((dir.path / "gait.py").string()) << script;
  ASSERT_EQ(Shell("python3 -m py_compile " + (dir.path / "gait.py").string()), 0);

  // The same readings into both controllers: a gyro that turns and rocks.
  std::ofstream((dir.path / "same.py").string()) << R"(import json, math, sys
sys.path.insert(0, ".")
import gait
c = gait.Controller()
out = []
for k in range(300):
    t = 0.01 * k
    gyro = [0.3 * math.sin(5.0 * t), -0.4 * math.cos(3.0 * t), 0.2]
    out.append(c.targets(t, 0.0 if k == 0 else 0.01, gyro))
json.dump(out, open("same.json", "w"))
)";
  ASSERT_EQ(Shell("cd " + dir.path.string() + " && python3 same.py"), 0);
  const auto py = nlohmann::json::parse(ReadText((dir.path / "same.json").string()));
  gait::GaitController c(g, o.blend_s);
  ASSERT_EQ(py.size(), 300u);
  for (int k = 0; k < 300; ++k) {
    const double time = 0.01 * k;
    const gait::GyroReading gyro{{0.3 * std::sin(5.0 * time), -0.4 * std::cos(3.0 * time), 0.2}};
    const gait::LegTargets q = c.Targets(time, k == 0 ? 0.0 : 0.01, gyro);
    for (std::size_t j = 0; j < gait::kLegJointCount; ++j)
      ASSERT_NEAR(py[static_cast<std::size_t>(k)][j].get<double>(), q[j], 1e-12) << "tick " << k << " joint " << j;
  }
  EXPECT_NE(c.heading_rad(), 0.0);

  WriteStandInNaoqi(dir.path);
  ASSERT_EQ(Shell("cd " + dir.path.string() + " && python3 gait.py --ip 10.0.0.2 > out.txt"), 0);
  const auto calls = nlohmann::json::parse(ReadText((dir.path / "calls.json").string()));
  int set_angles = 0, gyro_reads = 0;
  for (const auto& call : calls) {
    if (call[1] == "setAngles") {
      ++set_angles;
      EXPECT_EQ(call[2][0].size(), 12u);
      EXPECT_EQ(call[2][1].size(), 12u);
    }
    if (call[1] == "getListData" && call[2][0][0].get<std::string>().find("Gyroscope") != std::string::npos) ++gyro_reads;
  }
  EXPECT_GE(set_angles, 3);  // 0.3 s at 50 Hz; a slow machine keeps fewer periods
  EXPECT_EQ(gyro_reads, set_angles);
  EXPECT_EQ(calls.back()[1], "rest");
}

// A gait faster than the loop can sample (20 per cycle at 50 Hz: 2.5 Hz) is refused, naming both
// rates; so is a loop faster than the robot holds. The open-loop gait keeps its timeline script.
TEST(NaoqiExport, FeedbackScriptRefusesALoopTheRobotCannotHold) {
  gait::Genome g = FeedbackGait();
  ExportOptions o;
  o.duration_s = 0.5;
  const auto t = ExportTimeline(Nao(), g, o);
  Provenance p{gait::ToJson(g), "feedback", 5, "abc123"};
  FeedbackLoop slow;
  slow.loop_rate_hz = 30.0;  // 2 Hz needs 40 Hz
  try {
    ToNaoqiFeedbackPython(g, t, o, slow, p);
    FAIL() << "a 30 Hz loop for a 2 Hz gait was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs a loop of 40 Hz"), std::string::npos) << e.what();
  }
  FeedbackLoop fast;
  fast.loop_rate_hz = 100.0;
  EXPECT_THROW(ToNaoqiFeedbackPython(g, t, o, fast, p), Error);
  gait::Genome open = g;
  open.ankle_pitch_gyro_gain_s = open.ankle_roll_gyro_gain_s = open.hip_roll_gyro_gain_s = open.heading_gain_per_rad = 0.0;
  EXPECT_NE(ToNaoqiScript(open, ExportTimeline(Nao(), open, o), o, p).find("angleInterpolation(NAMES, ANGLES, TIMES"),
            std::string::npos);
}

}  // namespace evogait::exporter
