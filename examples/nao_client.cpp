// A small client of a running evogait-robot, as the paper's external components were: it
// connects over DDS, starts a gait from a genome file, turns the head, prints the torso pose as
// the robot walks, and saves a top-camera frame as PNG. It speaks ROS 2's wire types only
// (idl/ros2.idl); a ROS 2 node could do the same with rclcpp.
//   evogait-nao-client --genome config/genomes/walking.json [--seconds 5] [--png top.png]
//                      [--head-yaw 0.4] [--domain N]
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>

#include <CLI/CLI.hpp>

#include "evogait/common/error.h"
#include "evogait/common/json_fields.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/gait/genome.h"
#include "evogait/render/renderer.h"
#include "ros2PubSubTypes.h"

namespace {

using namespace evogait;
namespace sm = std_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sn = sensor_msgs::msg::dds_;
namespace em = evogait_msgs::msg::dds_;
using evogait::dds::QosClass;
using evogait::dds::Ros2Topic;

double Seconds(const builtin_interfaces::msg::dds_::Time_& t) {
  return t.sec() + t.nanosec() * 1e-9;
}

template <class F>
bool WaitUntil(F done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"evogait-nao-client: walk a running evogait-robot from a genome file"};
  std::string genome_path, png_path = "top.png";
  double seconds = 5.0, head_yaw = 0.4;
  int domain = std::getenv("ROS_DOMAIN_ID") ? std::atoi(std::getenv("ROS_DOMAIN_ID")) : 0;
  cli.add_option("--genome", genome_path, "genome JSON file (Table I's ten genes, and the feedback gains of a feedback gait)")
      ->required()
      ->check(CLI::ExistingFile);
  cli.add_option("--seconds", seconds, "simulated seconds to walk")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cli.add_option("--png", png_path, "where to save the top camera's last frame")
      ->capture_default_str();
  cli.add_option("--head-yaw", head_yaw, "head yaw to turn to (rad)")->capture_default_str();
  cli.add_option("--domain", domain, "DDS domain (default: ROS_DOMAIN_ID, else 0)");
  CLI11_PARSE(cli, argc, argv);
  try {
    std::ifstream in(genome_path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const gait::Genome g = gait::GenomeFromJson(ParseJson(text, genome_path));
    gait::Validate(g);

    evogait::dds::Participant p("evogait-nao-client", domain);
    evogait::dds::Writer<em::GaitCommand_, em::GaitCommand_PubSubType> gait(
        p, Ros2Topic("/nao/gait/command"), QosClass::kRos2);
    evogait::dds::Writer<em::HeadCommand_, em::HeadCommand_PubSubType> head(
        p, Ros2Topic("/nao/head/command"), QosClass::kRos2);
    std::atomic<double> clock{-1.0};
    std::mutex mutex;
    gm::Pose_ pose;
    bool have_pose = false;
    sn::Image_ image;
    bool have_image = false;
    evogait::dds::Reader<rosgraph_msgs::msg::dds_::Clock_,
                         rosgraph_msgs::msg::dds_::Clock_PubSubType>
        clock_reader(p, Ros2Topic("/clock"), QosClass::kRos2,
                     [&](const auto& c, const auto&) { clock = Seconds(c.clock()); });
    evogait::dds::Reader<gm::PoseStamped_, gm::PoseStamped_PubSubType> pose_reader(
        p, Ros2Topic("/nao/pose"), QosClass::kRos2, [&](const gm::PoseStamped_& m, const auto&) {
          std::lock_guard<std::mutex> lock(mutex);
          pose = m.pose();
          have_pose = true;
        });
    evogait::dds::Reader<sn::Image_, sn::Image_PubSubType> image_reader(
        p, Ros2Topic("/nao/camera/top/image_raw"), QosClass::kRos2,
        [&](const sn::Image_& m, const auto&) {
          std::lock_guard<std::mutex> lock(mutex);
          image = m;
          have_image = true;
        });
    auto connected = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      return gait.MatchedReaders() > 0 && head.MatchedReaders() > 0 && clock >= 0 && have_pose;
    };
    if (!WaitUntil(connected, 15.0)) {
      std::fprintf(stderr,
                   "evogait-nao-client: no evogait-robot on DDS domain %d (is it running?)\n",
                   domain);
      return 3;
    }
    em::GaitCommand_ walk;
    walk.walk(true);
    evogait::dds::GenesToFields(g, walk);
    gait.Write(walk);
    gait.WaitForAcknowledgments(5.0);
    em::HeadCommand_ turn;
    turn.mode(0);
    turn.yaw(head_yaw);
    turn.pitch(0.0);
    head.Write(turn);
    const double start = clock;
    std::printf("walking from t = %.2f s for %.1f s (simulated)\n", start, seconds);
    for (double next = start; clock < start + seconds;) {
      if (clock >= next) {
        std::lock_guard<std::mutex> lock(mutex);
        const auto& q = pose.orientation();
        const double yaw = std::atan2(2 * (q.w() * q.z() + q.x() * q.y()),
                                      1 - 2 * (q.y() * q.y() + q.z() * q.z()));
        std::printf("t %7.2f s   torso x %+.3f m  y %+.3f m  z %.3f m  yaw %+.3f rad\n",
                    clock.load(), pose.position().x(), pose.position().y(), pose.position().z(),
                    yaw);
        std::fflush(stdout);
        next += 0.5;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    walk.walk(false);
    gait.Write(walk);
    gait.WaitForAcknowledgments(5.0);
    if (!WaitUntil(
            [&] {
              std::lock_guard<std::mutex> lock(mutex);
              return have_image;
            },
            5.0)) {
      std::fprintf(
          stderr,
          "evogait-nao-client: no camera image (was the robot started with --no-cameras?)\n");
      return 4;
    }
    std::lock_guard<std::mutex> lock(mutex);
    const auto png = render::EncodePng(image.data(), static_cast<int>(image.width()),
                                       static_cast<int>(image.height()));
    std::ofstream out(png_path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (!out) throw Error(ErrorCode::kInvalidArgument, "cannot write " + png_path);
    std::printf("saved the top camera's frame of t = %.2f s to %s\n",
                Seconds(image.header().stamp()), png_path.c_str());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "evogait-nao-client: %s\n", e.what());
    return ExitCode(e.code());
  }
}
