// evogait-robot as a real process on the loopback DDS profile, driven by a plain DDS client in
// the test process speaking ROS 2's wire types (idl/ros2.idl): cameras, head, joint states, the
// gait, lockstep determinism, refusals, and the topic and type names ROS 2 tools look for.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "evogait/common/json_fields.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/sim_model.h"
#include "evogait/engines/trial.h"
#include "ros2PubSubTypes.h"
#include "service_process.h"

namespace {

using namespace evogait;
namespace bi = builtin_interfaces::msg::dds_;
namespace sm = std_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sn = sensor_msgs::msg::dds_;
namespace em = evogait_msgs::msg::dds_;
using evogait::dds::QosClass;
using evogait::dds::Ros2Topic;

double Seconds(const bi::Time_& t) {
  return t.sec() + t.nanosec() * 1e-9;
}

gait::Genome GenomeFile(const std::string& name) {
  return gait::GenomeFromJson(ParseJson(
      ReadAll(std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/config/genomes/" + name), name));
}

// What the client last received, under a lock.
template <class T>
struct Latest {
  std::mutex mutex;
  std::vector<T> all;
  void Add(const T& t) {
    std::lock_guard<std::mutex> lock(mutex);
    all.push_back(t);
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return all.size();
  }
  T last() {
    std::lock_guard<std::mutex> lock(mutex);
    return all.back();
  }
  std::vector<T> copy() {
    std::lock_guard<std::mutex> lock(mutex);
    return all;
  }
};

// A ROS-2-style client of the robot in this process.
class Client {
 public:
  Client()
      : p_("evogait-test-robot-client", TestDomain()),
        commands_(p_, Ros2Topic("/joint_commands"), QosClass::kRos2),
        head_(p_, Ros2Topic("/nao/head/command"), QosClass::kRos2),
        gait_(p_, Ros2Topic("/nao/gait/command"), QosClass::kRos2),
        step_(p_, Ros2Topic("/nao/lockstep/step"), QosClass::kRos2),
        reset_(p_, Ros2Topic("/nao/reset"), QosClass::kRos2),
        clock_reader_(p_, Ros2Topic("/clock"), QosClass::kRos2,
                      [this](const rosgraph_msgs::msg::dds_::Clock_& c, const auto&) {
                        clock_ = Seconds(c.clock());
                      }),
        joints_reader_(p_, Ros2Topic("/joint_states"), QosClass::kRos2,
                       [this](const sn::JointState_& j, const auto&) { joints.Add(j); }),
        pose_reader_(p_, Ros2Topic("/nao/pose"), QosClass::kRos2,
                     [this](const gm::PoseStamped_& m, const auto&) { poses.Add(m); }),
        tf_reader_(p_, Ros2Topic("/tf"), QosClass::kRos2,
                   [this](const tf2_msgs::msg::dds_::TFMessage_& m, const auto&) { tfs.Add(m); }),
        status_reader_(p_, Ros2Topic("/nao/status"), QosClass::kRos2,
                       [this](const sm::String_& m, const auto&) { status.Add(m.data()); }),
        image_reader_(p_, Ros2Topic("/nao/camera/top/image_raw"), QosClass::kRos2,
                      [this](const sn::Image_& m, const auto&) { images.Add(m); }),
        info_reader_(p_, Ros2Topic("/nao/camera/top/camera_info"), QosClass::kRos2,
                     [this](const sn::CameraInfo_& m, const auto&) { infos.Add(m); }),
        fsr_reader_(p_, Ros2Topic("/nao/fsr"), QosClass::kRos2,
                    [this](const em::FootPressure_& m, const auto&) { fsr.Add(m); }) {}

  bool Connected(double timeout_s = 15.0) {
    return WaitFor(
        [&] {
          return commands_.MatchedReaders() > 0 && head_.MatchedReaders() > 0 &&
                 gait_.MatchedReaders() > 0 && step_.MatchedReaders() > 0 &&
                 joints_reader_.MatchedWriters() > 0 && image_reader_.MatchedWriters() > 0 &&
                 clock_ >= 0;
        },
        timeout_s);
  }
  double clock() const { return clock_; }

  void SetAngles(std::vector<std::string> names, std::vector<double> angles, double fraction) {
    em::SetAngles_ m;
    m.names(std::move(names));
    m.angles(std::move(angles));
    m.fraction_max_speed(fraction);
    commands_.Write(m);
    commands_.WaitForAcknowledgments(5.0);
  }
  void Head(unsigned mode, double yaw, double pitch) {
    em::HeadCommand_ m;
    m.mode(static_cast<uint8_t>(mode));
    m.yaw(yaw);
    m.pitch(pitch);
    head_.Write(m);
    head_.WaitForAcknowledgments(5.0);
  }
  void Walk(const gait::Genome& g) {
    em::GaitCommand_ m;
    m.walk(true);
    evogait::dds::GenesToFields(g, m);
    gait_.Write(m);
    gait_.WaitForAcknowledgments(5.0);
  }
  void Reset() {
    reset_.Write(sm::Empty_{});
    reset_.WaitForAcknowledgments(5.0);
  }
  // Lockstep: asks for `periods` control periods without waiting for them.
  void AskSteps(unsigned periods) {
    sm::UInt32_ m;
    m.data(periods);
    step_.Write(m);
    step_.WaitForAcknowledgments(5.0);
  }
  // Lockstep: asks for `periods` control periods and waits until /clock shows them run.
  bool Step(unsigned periods, double period_s = 0.01) {
    const double target = clock_ + periods * period_s;
    sm::UInt32_ m;
    m.data(periods);
    step_.Write(m);
    return WaitFor([&] { return clock_ >= target - 1e-6; }, 60.0);
  }

  Latest<sn::JointState_> joints;
  Latest<gm::PoseStamped_> poses;
  Latest<tf2_msgs::msg::dds_::TFMessage_> tfs;
  Latest<std::string> status;
  Latest<sn::Image_> images;
  Latest<sn::CameraInfo_> infos;
  Latest<em::FootPressure_> fsr;

 private:
  evogait::dds::Participant p_;
  evogait::dds::Writer<em::SetAngles_, em::SetAngles_PubSubType> commands_;
  evogait::dds::Writer<em::HeadCommand_, em::HeadCommand_PubSubType> head_;
  evogait::dds::Writer<em::GaitCommand_, em::GaitCommand_PubSubType> gait_;
  evogait::dds::Writer<sm::UInt32_, sm::UInt32_PubSubType> step_;
  evogait::dds::Writer<sm::Empty_, sm::Empty_PubSubType> reset_;
  std::atomic<double> clock_{-1.0};
  evogait::dds::Reader<rosgraph_msgs::msg::dds_::Clock_, rosgraph_msgs::msg::dds_::Clock_PubSubType>
      clock_reader_;
  evogait::dds::Reader<sn::JointState_, sn::JointState_PubSubType> joints_reader_;
  evogait::dds::Reader<gm::PoseStamped_, gm::PoseStamped_PubSubType> pose_reader_;
  evogait::dds::Reader<tf2_msgs::msg::dds_::TFMessage_, tf2_msgs::msg::dds_::TFMessage_PubSubType>
      tf_reader_;
  evogait::dds::Reader<sm::String_, sm::String_PubSubType> status_reader_;
  evogait::dds::Reader<sn::Image_, sn::Image_PubSubType> image_reader_;
  evogait::dds::Reader<sn::CameraInfo_, sn::CameraInfo_PubSubType> info_reader_;
  evogait::dds::Reader<em::FootPressure_, em::FootPressure_PubSubType> fsr_reader_;
};

class RobotTest : public ServiceTest {
 protected:
  RobotTest() : ServiceTest("evogait-robot-test") {}
  void SetUp() override {
    ServiceTest::SetUp();
    setenv("FASTRTPS_DEFAULT_PROFILES_FILE",
           (std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/config/dds/loopback.xml").c_str(), 1);
  }
  void StartRobot(std::vector<std::string> args, const std::string& log = "robot") {
    args.push_back("--domain");
    args.push_back(std::to_string(TestDomain()));
    robot_.Start("evogait-robot", args, Log(log));
  }
  static double JointAngle(const sn::JointState_& j, const std::string& name) {
    for (std::size_t i = 0; i < j.name().size(); ++i)
      if (j.name()[i] == name) return j.position()[i];
    ADD_FAILURE() << "no joint " << name;
    return NAN;
  }
  // Mean column of the ball's orange pixels (R high, G middling, B low); -1 if none.
  static double BallColumn(const sn::Image_& img) {
    double sum = 0;
    int n = 0;
    for (std::size_t row = 0; row < img.height(); ++row)
      for (std::size_t col = 0; col < img.width(); ++col) {
        const std::size_t i = row * img.step() + col * 3;
        const int r = img.data()[i], g = img.data()[i + 1], b = img.data()[i + 2];
        if (r > 120 && g > 25 && g < 140 && b < 40 && r > 2 * g) {
          sum += static_cast<double>(col);
          ++n;
        }
      }
    return n > 20 ? sum / n : -1.0;
  }
  ServiceProcess robot_;
};

// Both cameras' images arrive as 320 x 240 rgb8 at 10 Hz of simulated time, each with a
// camera_info of the same stamp whose fx gives a 60.97 deg horizontal field of view.
TEST_F(RobotTest, CamerasPublishRgb8At10HzWithCameraInfo) {
  StartRobot({"--speed", "0.5"});  // half real time: a loaded machine still renders every frame
  Client c;
  ASSERT_TRUE(c.Connected()) << ReadAll(Log("robot"));
  const double t0 = c.clock();
  ASSERT_TRUE(WaitFor([&] { return c.clock() > t0 + 3.2; }, 30.0));
  const auto images = c.images.copy();
  ASSERT_GT(images.size(), 5u);
  int in_window = 0;
  for (const auto& img : images) {
    EXPECT_EQ(img.width(), 320u);
    EXPECT_EQ(img.height(), 240u);
    EXPECT_EQ(img.encoding(), "rgb8");
    EXPECT_EQ(img.step(), 320u * 3u);
    EXPECT_EQ(img.data().size(), 320u * 240u * 3u);
    EXPECT_EQ(img.header().frame_id(), "CameraTop_optical_frame");
    const double t = Seconds(img.header().stamp());
    if (t > t0 + 0.5 && t <= t0 + 2.5) ++in_window;
  }
  EXPECT_NEAR(in_window, 20, 2);  // 10 Hz over 2 s of simulated time, +-1 frame per second
  const auto infos = c.infos.copy();
  ASSERT_FALSE(infos.empty());
  const auto& info = infos.back();
  EXPECT_EQ(info.width(), 320u);
  EXPECT_EQ(info.height(), 240u);
  EXPECT_NEAR(info.k()[0], 160.0 / std::tan(1.0641 / 2), 1e-6);
  EXPECT_NEAR(info.k()[2], 160.0, 1e-9);
  EXPECT_NEAR(info.k()[5], 120.0, 1e-9);
  // Each camera_info has the stamp of an image (topics are not ordered with each other: wait).
  const double stamp = Seconds(infos.front().header().stamp());
  EXPECT_TRUE(WaitFor(
      [&] {
        for (const auto& img : c.images.copy())
          if (Seconds(img.header().stamp()) == stamp) return true;
        return false;
      },
      5.0));
}

// /joint_states names every revolute joint of the URDF (read here from its text), with
// positions, velocities and efforts for each.
TEST_F(RobotTest, JointStatesCarryEveryJointByName) {
  StartRobot({"--no-cameras"});
  Client c;
  ASSERT_TRUE(WaitFor([&] { return c.joints.size() > 3; }, 15.0)) << ReadAll(Log("robot"));
  const std::string urdf =
      ReadAll(std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/models/nao/nao_h25_v5.urdf");
  std::set<std::string> expected;
  const std::regex revolute("<joint name=\"([A-Za-z]+)\" type=\"revolute\"");
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), revolute);
       it != std::sregex_iterator(); ++it)
    expected.insert((*it)[1]);
  ASSERT_EQ(expected.size(), 24u);
  const auto j = c.joints.last();
  EXPECT_EQ(std::set<std::string>(j.name().begin(), j.name().end()), expected);
  EXPECT_EQ(j.position().size(), j.name().size());
  EXPECT_EQ(j.velocity().size(), j.name().size());
  EXPECT_EQ(j.effort().size(), j.name().size());
}

// /tf holds every URDF link (read here from its text) and the cameras' optical frames, each
// once, in one tree rooted at odom, whose torso transform is /nao/pose.
TEST_F(RobotTest, TfCarriesEveryLinkInOneTree) {
  StartRobot({"--lockstep", "--no-cameras"});
  Client c;
  ASSERT_TRUE(WaitFor([&] { return c.tfs.size() > 0 && c.poses.size() > 0; }, 15.0))
      << ReadAll(Log("robot"));
  const std::string urdf =
      ReadAll(std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/models/nao/nao_h25_v5.urdf");
  std::set<std::string> expected = {"CameraTop_optical_frame", "CameraBottom_optical_frame"};
  const std::regex link("<link name=\"([A-Za-z_]+)\"");
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), link); it != std::sregex_iterator();
       ++it)
    expected.insert((*it)[1]);
  const auto tf = c.tfs.last();
  std::map<std::string, std::string> parent;
  for (const auto& t : tf.transforms()) {
    EXPECT_TRUE(parent.emplace(t.child_frame_id(), t.header().frame_id()).second)
        << t.child_frame_id();
    if (t.child_frame_id() == "torso") {
      EXPECT_EQ(t.header().frame_id(), "odom");
      EXPECT_NEAR(t.transform().translation().z(), c.poses.last().pose().position().z(), 1e-3);
    }
  }
  std::set<std::string> children;
  for (const auto& [child, p] : parent) children.insert(child);
  EXPECT_EQ(children, expected);
  for (const auto& [child, p] : parent) {  // every chain ends at odom
    std::string f = child;
    for (int depth = 0; depth < 20 && f != "odom"; ++depth) f = parent.count(f) ? parent[f] : "?";
    EXPECT_EQ(f, "odom") << child;
  }
}

// In lockstep, a head yaw of +0.5 rad is reached no faster than the joint's speed allows (its
// encoder shows it), and the ball in front of the robot moves right across the top image.
TEST_F(RobotTest, HeadYawTurnsTheViewAtTheJointsSpeed) {
  StartRobot({"--lockstep", "--ball", "2.0,0.0"});
  Client c;
  ASSERT_TRUE(c.Connected()) << ReadAll(Log("robot"));
  ASSERT_TRUE(c.Step(50));
  ASSERT_TRUE(WaitFor(
      [&] {
        return c.images.size() > 0 && Seconds(c.images.last().header().stamp()) >= 0.5 - 1e-6;
      },
      30.0));
  const double before = BallColumn(c.images.last());
  ASSERT_GT(before, 100.0);
  ASSERT_LT(before, 220.0);
  c.Head(0, 0.5, 0.0);
  const double vmax = 8.26797;  // HeadYaw's URDF velocity limit
  ASSERT_TRUE(c.Step(3));
  EXPECT_LT(JointAngle(c.joints.last(), "HeadYaw"), vmax * 0.03 + 0.01);
  ASSERT_TRUE(c.Step(47));
  EXPECT_NEAR(JointAngle(c.joints.last(), "HeadYaw"), 0.5, 0.01);
  ASSERT_TRUE(
      WaitFor([&] { return Seconds(c.images.last().header().stamp()) >= 1.0 - 1e-6; }, 30.0));
  const double after = BallColumn(c.images.last());
  // Turning left (+yaw) moves what is ahead to the right of the image, by about fx * tan(0.5).
  EXPECT_GT(after, before + 60.0) << before << " -> " << after;
}

// A gait command moves /nao/pose forward as the same genome walks in a trial.
TEST_F(RobotTest, GaitCommandWalksAsInATrial) {
  const gait::Genome g = GenomeFile("walking.json");
  sim::TrialOptions t;
  t.duration_s = 4.0;
  const auto model = sim::SimModel::LoadFile(sim::SimModel::DefaultUrdfPath());
  const sim::TrialResult trial = sim::EvaluateGait(*model, g, t);
  ASSERT_GT(trial.indicators.distance_m, 0.1);

  StartRobot({"--lockstep", "--no-cameras"});
  Client c;
  ASSERT_TRUE(WaitFor([&] { return c.joints.size() > 0; }, 15.0));
  ASSERT_TRUE(c.Connected()) << ReadAll(Log("robot"));
  ASSERT_TRUE(c.Step(100));  // the trial's settle second
  const double x0 = c.poses.last().pose().position().x();
  c.Walk(g);
  ASSERT_TRUE(c.Step(400));
  const double forward = c.poses.last().pose().position().x() - x0;
  EXPECT_NEAR(forward, trial.indicators.distance_m, 0.15 * trial.indicators.distance_m);
  // /nao/reset: standing at the origin again, the clock going on.
  const double before_reset = c.clock();
  c.Reset();
  ASSERT_TRUE(c.Step(1));
  EXPECT_GT(c.clock(), before_reset);
  const auto p = c.poses.last().pose().position();
  EXPECT_LT(std::hypot(p.x(), p.y()), 0.01);
  EXPECT_GT(p.z(), 0.28);
}

// On the Nao's motors (--options config/physics/nao-dc.json) the committed feedback gait, sent
// with its gains on /nao/gait/command, walks the robot forwards (its pose on /nao/pose); standing,
// the foot pressure sensors on /nao/fsr carry its weight, each within 0-25 N.
TEST_F(RobotTest, FeedbackGaitWalksOnTheNaosMotorsAndTheFeetFeelTheWeight) {
  const gait::Genome g = GenomeFile("champion.json");
  ASSERT_TRUE(gait::ClosedLoop(g));
  StartRobot({"--lockstep", "--no-cameras", "--options",
              std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/config/physics/nao-dc.json"});
  Client c;
  ASSERT_TRUE(WaitFor([&] { return c.joints.size() > 0; }, 15.0));
  ASSERT_TRUE(c.Connected()) << ReadAll(Log("robot"));
  ASSERT_TRUE(c.Step(100));
  ASSERT_TRUE(WaitFor([&] { return c.fsr.size() > 0; }, 15.0));
  const auto feet = c.fsr.last();
  double total = 0.0, left = 0.0;
  for (int k = 0; k < 4; ++k) {
    for (double f : {feet.left_n()[k], feet.right_n()[k]}) {
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, 25.0);
      total += f;
    }
    left += feet.left_n()[k];
  }
  EXPECT_NEAR(total, 5.305 * 9.81, 0.1 * 5.305 * 9.81);
  EXPECT_NEAR(left / total, 0.5, 0.15);
  const double x0 = c.poses.last().pose().position().x();
  c.Walk(g);
  ASSERT_TRUE(c.Step(400));
  const auto p = c.poses.last().pose().position();
  EXPECT_GT(p.x() - x0, 0.3);  // the gait's trials walk about 0.17 m/s
  EXPECT_GT(p.z(), 0.25);
}

// In lockstep the same command sequence gives bit-identical joint states, run after run.
TEST_F(RobotTest, LockstepIsDeterministic) {
  auto session = [&](const std::string& log) {
    StartRobot({"--lockstep", "--no-cameras"}, log);
    Client c;
    EXPECT_TRUE(WaitFor([&] { return c.joints.size() > 0; }, 15.0));
    EXPECT_TRUE(c.Connected()) << ReadAll(Log(log));
    c.Head(1, 0.3, -0.1);
    c.Step(30);
    c.Walk(GenomeFile("walking.json"));
    c.Step(120);
    c.SetAngles({"LShoulderPitch", "RElbowRoll"}, {0.5, 1.0}, 0.3);
    c.Step(50);
    const auto j = c.joints.last();
    EXPECT_NEAR(Seconds(j.header().stamp()), 2.0, 1e-9);
    robot_.Terminate();
    return j;
  };
  const auto a = session("robot-a");
  const auto b = session("robot-b");
  EXPECT_EQ(a.position(), b.position());
  EXPECT_EQ(a.velocity(), b.velocity());
  EXPECT_NE(JointAngle(a, "HeadYaw"), 0.0);
}

// Bad commands are refused on /nao/status with the reason, and the robot keeps running.
TEST_F(RobotTest, BadCommandsAreRefusedAndTheRobotKeepsRunning) {
  StartRobot({"--no-cameras"});
  Client c;
  ASSERT_TRUE(c.Connected()) << ReadAll(Log("robot"));
  c.SetAngles({"NoSuchJoint"}, {0.0}, 1.0);
  c.SetAngles({"HeadYaw"}, {NAN}, 1.0);
  c.SetAngles({"HeadYaw", "HeadPitch"}, {0.1}, 1.0);
  c.SetAngles({"HeadYaw"}, {5.0}, 1.0);
  c.Head(7, 0.0, 0.0);
  ASSERT_TRUE(WaitFor([&] { return c.status.size() >= 5; }, 10.0));
  const auto s = c.status.copy();
  auto any = [&](const std::string& words) {
    for (const auto& m : s)
      if (m.find(words) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(any("unknown joint \"NoSuchJoint\""));
  EXPECT_TRUE(any("not a finite number"));
  EXPECT_TRUE(any("2 names but 1 angles"));
  EXPECT_TRUE(any("outside its limits"));
  EXPECT_TRUE(any("mode 7"));
  const double t = c.clock();
  ASSERT_TRUE(WaitFor([&] { return c.clock() > t + 0.3; }, 10.0));
  EXPECT_TRUE(robot_.running());
  c.SetAngles({"HeadYaw"}, {0.3}, 1.0);  // a valid command still works
  ASSERT_TRUE(
      WaitFor([&] { return std::abs(JointAngle(c.joints.last(), "HeadYaw") - 0.3) < 0.01; }, 10.0));
  EXPECT_EQ(robot_.Terminate(), 0);
}

// A lockstep request for more periods than the bound (2^32 - 1, or more outstanding than the
// bound) is refused on /nao/status over DDS and runs nothing; the robot then steps as asked.
TEST_F(RobotTest, AnOversizedLockstepStepIsRefused) {
  StartRobot({"--lockstep", "--no-cameras"});
  Client c;
  ASSERT_TRUE(WaitFor([&] { return c.joints.size() > 0; }, 15.0));
  ASSERT_TRUE(c.Connected()) << ReadAll(Log("robot"));
  const double t0 = c.clock();
  c.AskSteps(4294967295u);
  ASSERT_TRUE(WaitFor([&] { return c.status.size() >= 1; }, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // time for steps that must not run
  bool refused = false;
  for (const auto& m : c.status.copy())
    refused |= m.find("4294967295 periods asked for at once; at most 60000") != std::string::npos;
  EXPECT_TRUE(refused);
  EXPECT_NEAR(c.clock(), t0, 1e-9);
  ASSERT_TRUE(c.Step(10));
  EXPECT_NEAR(c.clock(), t0 + 0.1, 1e-6);
  EXPECT_EQ(robot_.Terminate(), 0);
}

// The example client walks a running robot from a genome file, prints the torso pose as it
// goes and saves a top-camera frame as PNG.
TEST_F(RobotTest, ExampleClientWalksTheRobotAndSavesAFrame) {
  StartRobot({"--speed", "2"});
  const std::string png = (dir_ / "top.png").string();
  const RunResult r =
      RunCommand("FASTRTPS_DEFAULT_PROFILES_FILE=" + std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) +
                 "/config/dds/loopback.xml " + BinDir() + "/evogait-nao-client --domain " +
                 std::to_string(TestDomain()) + " --genome " + EVOGAIT_SOURCE_DIR_FOR_TESTS +
                 "/config/genomes/walking.json --seconds 3 --png " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out << ReadAll(Log("robot"));
  std::vector<double> xs;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find("torso x ");
    if (at != std::string::npos) xs.push_back(std::stod(line.substr(at + 8)));
  }
  ASSERT_GE(xs.size(), 5u) << r.out;
  EXPECT_GT(xs.back() - xs.front(), 0.05) << r.out;
  const std::string bytes = ReadAll(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

// What ROS 2 tools look for, read through the DDS API's discovery: topic names "rt/...", and
// type names "pkg::msg::dds_::Name_".
class Discovered : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex);
    writers[info.info.topicName().to_string()] = info.info.typeName().to_string();
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex);
    readers[info.info.topicName().to_string()] = info.info.typeName().to_string();
  }
  std::mutex mutex;
  std::map<std::string, std::string> writers, readers;
};

TEST_F(RobotTest, TopicAndTypeNamesFollowRos2) {
  StartRobot({});
  using namespace eprosima::fastdds::dds;
  auto* factory = DomainParticipantFactory::get_instance();
  factory->load_profiles();
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("evogait.participant", qos) !=
      ReturnCode_t::RETCODE_OK)
    qos = PARTICIPANT_QOS_DEFAULT;
  Discovered seen;
  DomainParticipant* p =
      factory->create_participant(static_cast<DomainId_t>(TestDomain()), qos, &seen);
  ASSERT_NE(p, nullptr);
  const std::map<std::string, std::string> writers = {
      {"rt/joint_states", "sensor_msgs::msg::dds_::JointState_"},
      {"rt/nao/pose", "geometry_msgs::msg::dds_::PoseStamped_"},
      {"rt/tf", "tf2_msgs::msg::dds_::TFMessage_"},
      {"rt/imu", "sensor_msgs::msg::dds_::Imu_"},
      {"rt/nao/fsr", "evogait_msgs::msg::dds_::FootPressure_"},
      {"rt/clock", "rosgraph_msgs::msg::dds_::Clock_"},
      {"rt/nao/camera/top/image_raw", "sensor_msgs::msg::dds_::Image_"},
      {"rt/nao/camera/bottom/image_raw", "sensor_msgs::msg::dds_::Image_"},
      {"rt/nao/camera/top/camera_info", "sensor_msgs::msg::dds_::CameraInfo_"},
      {"rt/nao/camera/bottom/camera_info", "sensor_msgs::msg::dds_::CameraInfo_"},
      {"rt/nao/status", "std_msgs::msg::dds_::String_"},
  };
  const std::map<std::string, std::string> readers = {
      {"rt/joint_commands", "evogait_msgs::msg::dds_::SetAngles_"},
      {"rt/nao/head/command", "evogait_msgs::msg::dds_::HeadCommand_"},
      {"rt/nao/gait/command", "evogait_msgs::msg::dds_::GaitCommand_"},
      {"rt/nao/reset", "std_msgs::msg::dds_::Empty_"},
      {"rt/nao/lockstep/step", "std_msgs::msg::dds_::UInt32_"},
  };
  const bool all = WaitFor(
      [&] {
        std::lock_guard<std::mutex> lock(seen.mutex);
        return seen.writers.size() >= writers.size() && seen.readers.size() >= readers.size();
      },
      20.0);
  EXPECT_TRUE(all) << ReadAll(Log("robot"));
  {
    std::lock_guard<std::mutex> lock(seen.mutex);
    for (const auto& [topic, type] : writers) EXPECT_EQ(seen.writers[topic], type) << topic;
    for (const auto& [topic, type] : readers) EXPECT_EQ(seen.readers[topic], type) << topic;
  }
  factory->delete_participant(p);
}

}  // namespace
