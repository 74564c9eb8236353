// evogait-robot: one live simulated Nao on the DDS domain, in ROS 2's wire conventions.
//   evogait-robot [--speed K | --lockstep] [--domain N] [--no-cameras] [--engine E]
//                 [--ball X,Y] [--model FILE.urdf] [--options FILE.json]
//                 [--snapshot FILE.png [--camera top|bottom]]
// Topics, types, rates, frames and pacing: docs/robot.md. DDS transports come from
// FASTRTPS_DEFAULT_PROFILES_FILE (config/dds/*.xml); the domain from --domain or ROS_DOMAIN_ID.
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "evogait/render/renderer.h"
#include "evogait/render/scene.h"
#include "evogait/service/cli.h"
#include "evogait/service/run_app.h"
#include "robot_app.h"

namespace {

// One frame of one camera, the robot standing at the origin, written as PNG.
int Snapshot(const evogait::robot_service::RobotConfig& config,
             const std::shared_ptr<const evogait::sim::SimModel>& model, const std::string& path,
             const std::string& camera) {
  using namespace evogait;
  try {
    live::LiveRobot robot(model, config.live);
    for (int k = 0; k < 50; ++k) robot.Tick();  // half a second: the servos settle
    const auto poses = robot.BodyPoses();
    const robot_service::HeadCameras head = robot_service::FindHeadCameras(*model);
    const render::Camera c =
        robot_service::CameraAt(config, poses[static_cast<std::size_t>(head.head_body)],
                                camera == "bottom" ? head.bottom_in_head : head.top_in_head);
    const render::Scene scene = robot_service::LiveScene(*model, poses, config);
    render::Renderer renderer;
    const auto png = render::EncodePng(renderer.Render(scene, c), c.width, c.height);
    std::ofstream out(path, std::ios::binary);
    if (!out) throw Error(ErrorCode::kInvalidArgument, "snapshot: cannot write " + path);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (!out) throw Error(ErrorCode::kInternal, "snapshot: writing " + path + " failed");
    spdlog::info("wrote the {} camera's frame ({}x{}, {}) to {}", camera, c.width, c.height,
                 renderer.device(), path);
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return ExitCode(e.code());
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace evogait;
  CLI::App cli{"evogait-robot: a live simulated Nao on the DDS domain (ROS 2 wire conventions)"};
  robot_service::RobotConfig config;
  if (const char* env = std::getenv("ROS_DOMAIN_ID")) config.domain_id = std::atoi(env);
  std::string model_path = sim::SimModel::DefaultUrdfPath();
  std::string log_level = "info", engine = "bullet", snapshot, camera = "top";
  std::vector<double> ball;
  cli.add_option("--speed", config.speed, "times real time")->capture_default_str();
  auto* lockstep = cli.add_flag("--lockstep", config.lockstep,
                                "advance only the control periods asked for on /nao/lockstep/step");
  cli.get_option("--speed")->excludes(lockstep);
  cli.add_option("--domain", config.domain_id, "DDS domain (default: ROS_DOMAIN_ID, else 0)");
  bool no_cameras = false;
  cli.add_flag("--no-cameras", no_cameras, "do not render or publish the head cameras");
  cli.add_option("--engine", engine, "physics engine: bullet or mujoco")->capture_default_str();
  cli.add_option("--ball", ball, "ball position on the field, X,Y in m")
      ->delimiter(',')
      ->expected(2);
  cli.add_option("--model", model_path, "robot URDF")->capture_default_str();
  std::string options_path;
  cli.add_option("--options", options_path,
                 "trial options JSON (evogait-sim evaluate's): its physics, servo, sensors and blend_s (e.g. "
                 "config/physics/nao-dc.json)");
  cli.add_option("--snapshot", snapshot, "write one camera frame as PNG and exit");
  cli.add_option("--camera", camera, "camera of --snapshot")
      ->check(CLI::IsMember({"top", "bottom"}))
      ->capture_default_str();
  service::AddLogLevelOption(cli, log_level);
  if (auto code = service::ParseCommandLine(cli, argc, argv)) return *code;
  service::SetupLogging("evogait-robot", log_level);
  config.cameras = !no_cameras;
  if (ball.size() == 2) config.ball_xy_m = {ball[0], ball[1]};
  std::shared_ptr<const sim::SimModel> model;
  try {
    config.live.engine = sim::EngineKindFromString(engine, "engine");
    if (!options_path.empty()) {
      std::ifstream in(options_path);
      if (!in) throw Error(ErrorCode::kNotFound, "--options: cannot read " + options_path);
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception& e) {
        throw Error(ErrorCode::kInvalidArgument, "--options: " + options_path + " is not JSON: " + e.what());
      }
      const sim::TrialOptions o = sim::TrialOptionsFromJson(j, "options");
      config.live.physics = o.physics;
      config.live.servo = o.servo;
      config.live.sensors = o.sensors;
      config.live.blend_s = o.blend_s;
      config.live.seed = o.seed;
    }
    robot_service::Validate(config);
    model = sim::SimModel::LoadFile(model_path, sim::Scope::kWholeBody);
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return ExitCode(e.code());
  }
  if (!snapshot.empty()) return Snapshot(config, model, snapshot, camera);
  return service::RunApp<robot_service::RobotApp>(
      "evogait-robot", [&] { return std::make_unique<robot_service::RobotApp>(config, model); });
}
