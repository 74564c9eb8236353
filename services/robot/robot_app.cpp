#include "robot_app.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "evogait/common/error.h"
#include "evogait/dds/convert.h"
#include "evogait/dds/participant.h"
#include "evogait/render/renderer.h"
#include "evogait/render/scene.h"
#include "ros2PubSubTypes.h"

namespace evogait::robot_service {
namespace {

namespace bi = builtin_interfaces::msg::dds_;
namespace sm = std_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;
namespace sn = sensor_msgs::msg::dds_;
namespace em = evogait_msgs::msg::dds_;
using dds::QosClass;

constexpr const char* kWorldFrame = "odom";

bi::Time_ Stamp(double t_s) {
  bi::Time_ t;
  const double sec = std::floor(t_s);
  t.sec(static_cast<int32_t>(sec));
  t.nanosec(static_cast<uint32_t>(std::llround((t_s - sec) * 1e9)) % 1000000000u);
  return t;
}

sm::Header_ Header(double t_s, const std::string& frame) {
  sm::Header_ h;
  h.stamp(Stamp(t_s));
  h.frame_id(frame);
  return h;
}

gm::Quaternion_ Quat(const Eigen::Quaterniond& q) {
  gm::Quaternion_ o;
  o.x(q.x());
  o.y(q.y());
  o.z(q.z());
  o.w(q.w());
  return o;
}

gm::Vector3_ Vec(const Eigen::Vector3d& v) {
  gm::Vector3_ o;
  o.x(v.x());
  o.y(v.y());
  o.z(v.z());
  return o;
}

gm::TransformStamped_ Transform(double t_s, const std::string& parent, const std::string& child,
                                const Eigen::Isometry3d& child_in_parent) {
  gm::TransformStamped_ t;
  t.header(Header(t_s, parent));
  t.child_frame_id(child);
  gm::Transform_ tr;
  tr.translation(Vec(child_in_parent.translation()));
  tr.rotation(Quat(Eigen::Quaterniond(child_in_parent.linear()).normalized()));
  t.transform(tr);
  return t;
}

template <class T, class P>
using Writer = dds::Writer<T, P>;
template <class T, class P>
using Reader = dds::Reader<T, P>;

}  // namespace

void Validate(const RobotConfig& c) {
  live::Validate(c.live);
  if (!(c.speed > 0.0 && c.speed <= 1000.0))
    ThrowInvalid("speed: must be in (0, 1000] times real time");
  if (c.domain_id < 0 || c.domain_id > 232) ThrowInvalid("domain: must be 0..232");
  if (!(c.camera_rate_hz > 0.0 && c.camera_rate_hz <= 100.0))
    ThrowInvalid("camera rate: must be in (0, 100] Hz");
  if (c.image_width < 16 || c.image_width > 4096 || c.image_height < 16 || c.image_height > 4096)
    ThrowInvalid("image size: each side must be 16..4096 pixels");
  if (!std::isfinite(c.ball_xy_m[0]) || !std::isfinite(c.ball_xy_m[1]))
    ThrowInvalid("ball: must be finite");
}

HeadCameras FindHeadCameras(const sim::SimModel& m) {
  HeadCameras h;
  h.head_body = m.tree().BodyOfLink("Head");
  if (h.head_body < 0) ThrowInvalid("robot model: no Head link for the cameras");
  h.top_in_head = robot::LinkInBody(m.robot(), m.tree(), m.held_angles_rad(), "CameraTop_frame");
  h.bottom_in_head =
      robot::LinkInBody(m.robot(), m.tree(), m.held_angles_rad(), "CameraBottom_frame");
  return h;
}

render::Scene LiveScene(const sim::SimModel& model,
                        const std::vector<Eigen::Isometry3d>& body_poses,
                        const RobotConfig& config) {
  render::Scene scene;
  render::AddSplField(scene);
  render::AddBall(config.ball_xy_m[0], config.ball_xy_m[1], scene);
  render::AddRobot(model.tree(), body_poses, scene);
  return scene;
}

render::Camera CameraAt(const RobotConfig& config, const Eigen::Isometry3d& head_pose,
                        const Eigen::Isometry3d& in_head) {
  render::Camera c;
  c.optical_in_world = render::OpticalFrame(head_pose * in_head);
  c.width = config.image_width;
  c.height = config.image_height;
  return c;
}

struct RobotApp::Dds {
  dds::Participant participant;
  Writer<rosgraph_msgs::msg::dds_::Clock_, rosgraph_msgs::msg::dds_::Clock_PubSubType> clock;
  Writer<sn::JointState_, sn::JointState_PubSubType> joints;
  Writer<gm::PoseStamped_, gm::PoseStamped_PubSubType> pose;
  Writer<tf2_msgs::msg::dds_::TFMessage_, tf2_msgs::msg::dds_::TFMessage_PubSubType> tf;
  Writer<sn::Imu_, sn::Imu_PubSubType> imu;
  Writer<em::FootPressure_, em::FootPressure_PubSubType> fsr;
  Writer<sm::String_, sm::String_PubSubType> status;
  Writer<sn::Image_, sn::Image_PubSubType> top_image, bottom_image;
  Writer<sn::CameraInfo_, sn::CameraInfo_PubSubType> top_info, bottom_info;
  std::unique_ptr<Reader<em::SetAngles_, em::SetAngles_PubSubType>> joint_commands;
  std::unique_ptr<Reader<em::HeadCommand_, em::HeadCommand_PubSubType>> head;
  std::unique_ptr<Reader<em::GaitCommand_, em::GaitCommand_PubSubType>> gait;
  std::unique_ptr<Reader<sm::Empty_, sm::Empty_PubSubType>> reset;
  std::unique_ptr<Reader<sm::UInt32_, sm::UInt32_PubSubType>> step;

  explicit Dds(int domain)
      : participant("evogait-robot", domain),
        clock(participant, dds::Ros2Topic(topics::kClock), QosClass::kRos2),
        joints(participant, dds::Ros2Topic(topics::kJointStates), QosClass::kRos2),
        pose(participant, dds::Ros2Topic(topics::kPose), QosClass::kRos2),
        tf(participant, dds::Ros2Topic(topics::kTf), QosClass::kRos2),
        imu(participant, dds::Ros2Topic(topics::kImu), QosClass::kRos2),
        fsr(participant, dds::Ros2Topic(topics::kFsr), QosClass::kRos2),
        status(participant, dds::Ros2Topic(topics::kStatus), QosClass::kRos2),
        top_image(participant, dds::Ros2Topic(topics::kTopImage), QosClass::kRos2),
        bottom_image(participant, dds::Ros2Topic(topics::kBottomImage), QosClass::kRos2),
        top_info(participant, dds::Ros2Topic(topics::kTopInfo), QosClass::kRos2),
        bottom_info(participant, dds::Ros2Topic(topics::kBottomInfo), QosClass::kRos2) {}
};

// The camera thread: renders the latest pending frame (body poses at a camera tick) and
// publishes both cameras. One pending slot: a frame due while another waits replaces it.
struct RobotApp::Cameras {
  struct Frame {
    double t_s;
    std::vector<Eigen::Isometry3d> body_poses;
  };
  RobotApp& app;
  std::mutex mutex;
  std::condition_variable cv;
  std::optional<Frame> pending;
  bool stop = false;
  unsigned long long rendered = 0, dropped = 0;
  std::thread thread;
  HeadCameras head;

  explicit Cameras(RobotApp& a) : app(a), head(FindHeadCameras(*app.model_)) {
    thread = std::thread([this] { Loop(); });
  }
  ~Cameras() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    cv.notify_all();
    if (thread.joinable()) thread.join();
  }
  void Offer(Frame f) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (pending) ++dropped;
      pending = std::move(f);
    }
    cv.notify_one();
  }
  void Loop() {
    std::unique_ptr<render::Renderer> renderer;
    try {
      renderer = std::make_unique<render::Renderer>();
      spdlog::info("cameras render on {}", renderer->device());
    } catch (const Error& e) {
      spdlog::error("cameras off: {}", e.what());
      return;
    }
    for (;;) {
      Frame f;
      {
        std::unique_lock<std::mutex> lock(mutex);
        cv.wait(lock, [&] { return stop || pending; });
        if (stop) return;
        f = std::move(*pending);
        pending.reset();
      }
      const render::Scene scene = LiveScene(*app.model_, f.body_poses, app.config_);
      const Eigen::Isometry3d head_pose = f.body_poses[static_cast<std::size_t>(head.head_body)];
      Publish(*renderer, scene, CameraAt(app.config_, head_pose, head.top_in_head),
              "CameraTop_optical_frame", f.t_s, app.dds_->top_image, app.dds_->top_info);
      Publish(*renderer, scene, CameraAt(app.config_, head_pose, head.bottom_in_head),
              "CameraBottom_optical_frame", f.t_s, app.dds_->bottom_image, app.dds_->bottom_info);
      ++rendered;
    }
  }
  template <class IW, class CW>
  void Publish(render::Renderer& r, const render::Scene& scene, const render::Camera& c,
               const std::string& frame, double t_s, IW& image_writer, CW& info_writer) {
    sn::Image_ img;
    img.header(Header(t_s, frame));
    img.height(static_cast<uint32_t>(c.height));
    img.width(static_cast<uint32_t>(c.width));
    img.encoding("rgb8");
    img.is_bigendian(0);
    img.step(static_cast<uint32_t>(c.width * 3));
    img.data(r.Render(scene, c));
    image_writer.Write(img);
    info_writer.Write(CameraInfo(c, frame, t_s));
  }
  static sn::CameraInfo_ CameraInfo(const render::Camera& c, const std::string& frame, double t_s) {
    const render::Intrinsics k = render::IntrinsicsOf(c);
    sn::CameraInfo_ info;
    info.header(Header(t_s, frame));
    info.height(static_cast<uint32_t>(c.height));
    info.width(static_cast<uint32_t>(c.width));
    info.distortion_model("plumb_bob");
    info.d(std::vector<double>(5, 0.0));
    info.k({k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1});
    info.r({1, 0, 0, 0, 1, 0, 0, 0, 1});
    info.p({k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0});
    return info;
  }
};

RobotApp::RobotApp(RobotConfig config, std::shared_ptr<const sim::SimModel> model)
    : config_(std::move(config)), model_(std::move(model)), robot_(model_, config_.live) {
  Validate(config_);
  dds_ = std::make_unique<Dds>(config_.domain_id);
  auto& p = dds_->participant;
  dds_->joint_commands = std::make_unique<Reader<em::SetAngles_, em::SetAngles_PubSubType>>(
      p, dds::Ros2Topic(topics::kJointCommands), QosClass::kRos2,
      [this](const em::SetAngles_& m, const auto&) {
        const auto names = m.names();
        const auto angles = m.angles();
        const double fraction = m.fraction_max_speed();
        Enqueue(topics::kJointCommands,
                [=](live::LiveRobot& r) { r.SetAngles(names, angles, fraction); });
      });
  dds_->head = std::make_unique<Reader<em::HeadCommand_, em::HeadCommand_PubSubType>>(
      p, dds::Ros2Topic(topics::kHeadCommand), QosClass::kRos2,
      [this](const em::HeadCommand_& m, const auto&) {
        const unsigned mode = m.mode();
        const double yaw = m.yaw(), pitch = m.pitch();
        Enqueue(topics::kHeadCommand,
                [=](live::LiveRobot& r) { r.CommandHead(live::HeadModeFromCode(mode), yaw, pitch); });
      });
  dds_->gait = std::make_unique<Reader<em::GaitCommand_, em::GaitCommand_PubSubType>>(
      p, dds::Ros2Topic(topics::kGaitCommand), QosClass::kRos2,
      [this](const em::GaitCommand_& m, const auto&) {
        const gait::Genome g = dds::GenesFromFields(m);
        const bool walk = m.walk();
        Enqueue(topics::kGaitCommand, [=](live::LiveRobot& r) {
          if (walk)
            r.StartGait(g);
          else
            r.StopGait();
        });
      });
  dds_->reset = std::make_unique<Reader<sm::Empty_, sm::Empty_PubSubType>>(
      p, dds::Ros2Topic(topics::kReset), QosClass::kRos2, [this](const sm::Empty_&, const auto&) {
        Enqueue(topics::kReset, [](live::LiveRobot& r) { r.Reset(); });
      });
  dds_->step = std::make_unique<Reader<sm::UInt32_, sm::UInt32_PubSubType>>(
      p, dds::Ros2Topic(topics::kLockstepStep), QosClass::kRos2,
      [this](const sm::UInt32_& m, const auto&) {
        if (!config_.lockstep) {
          Refuse(topics::kLockstepStep, "the robot is not in lockstep (start it with --lockstep)");
          return;
        }
        if (m.data() > kMaxLockstepSteps) {
          Refuse(topics::kLockstepStep, fmt::format("{} periods asked for at once; at most {} ({} s of control)",
                                                    m.data(), kMaxLockstepSteps, kMaxLockstepSteps / 100));
          return;
        }
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (steps_granted_ + m.data() > kMaxLockstepSteps) {
            Refuse(topics::kLockstepStep,
                   fmt::format("{} periods asked for with {} still to run; at most {} outstanding",
                               m.data(), steps_granted_, kMaxLockstepSteps));
            return;
          }
          steps_granted_ += std::max<uint32_t>(1u, m.data());
        }
        cv_.notify_all();
      });
  if (config_.cameras) cameras_ = std::make_unique<Cameras>(*this);
  // The URDF links welded into a body (soles, camera frames): fixed in their body's frame.
  for (const auto& b : model_->tree().bodies)
    for (std::size_t k = 1; k < b.merged_links.size(); ++k)
      fixed_links_.push_back({b.name, b.merged_links[k],
                              robot::LinkInBody(model_->robot(), model_->tree(),
                                                model_->held_angles_rad(), b.merged_links[k])});
  const Eigen::Isometry3d optical = render::OpticalFrame(Eigen::Isometry3d::Identity());
  fixed_links_.push_back({"CameraTop_frame", "CameraTop_optical_frame", optical});
  fixed_links_.push_back({"CameraBottom_frame", "CameraBottom_optical_frame", optical});
}

RobotApp::~RobotApp() {
  cameras_.reset();  // its thread publishes through dds_
  dds_.reset();
}

void RobotApp::Enqueue(std::string topic, Command c) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.emplace_back(std::move(topic), std::move(c));
  }
  cv_.notify_all();
}

void RobotApp::Refuse(const std::string& topic, const std::string& why) {
  spdlog::warn("refused {}: {}", topic, why);
  sm::String_ s;
  s.data("refused " + topic + ": " + why);
  dds_->status.Write(s);
}

void RobotApp::ApplyCommands() {
  std::deque<std::pair<std::string, Command>> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(commands_);
  }
  for (auto& [topic, command] : batch) {
    try {
      command(robot_);
    } catch (const Error& e) {
      Refuse(topic, e.what());
    } catch (const std::exception& e) {
      Refuse(topic, std::string("unexpected error: ") + e.what());
    }
  }
}

void RobotApp::Publish(bool new_tick) {
  const double t = robot_.time_s();
  rosgraph_msgs::msg::dds_::Clock_ clock;
  clock.clock(Stamp(t));
  dds_->clock.Write(clock);

  const live::JointStates j = robot_.Joints();
  sn::JointState_ js;
  js.header(Header(t, ""));
  js.name(j.names);
  js.position(j.position_rad);
  js.velocity(j.velocity_rad_per_s);
  js.effort(j.effort_n_m);
  dds_->joints.Write(js);

  const Eigen::Isometry3d torso = robot_.TorsoPose();
  gm::PoseStamped_ pose;
  pose.header(Header(t, kWorldFrame));
  gm::Pose_ p;
  gm::Point_ position;
  position.x(torso.translation().x());
  position.y(torso.translation().y());
  position.z(torso.translation().z());
  p.position(position);
  p.orientation(Quat(Eigen::Quaterniond(torso.linear()).normalized()));
  pose.pose(p);
  dds_->pose.Write(pose);

  const live::ImuReading imu = robot_.Imu();
  sn::Imu_ m;
  m.header(Header(t, "torso"));
  m.orientation(Quat(imu.orientation));
  m.angular_velocity(Vec(imu.angular_velocity_rad_per_s));
  m.linear_acceleration(Vec(imu.linear_acceleration_mps2));
  const auto& noise = config_.live.sensors;  // the readings' variances (REP-145: diagonal)
  const double gv = noise.gyro_noise_rad_per_s * noise.gyro_noise_rad_per_s;
  const double av = noise.accel_noise_mps2 * noise.accel_noise_mps2;
  m.angular_velocity_covariance({gv, 0, 0, 0, gv, 0, 0, 0, gv});
  m.linear_acceleration_covariance({av, 0, 0, 0, av, 0, 0, 0, av});
  dds_->imu.Write(m);

  const sim::FsrReading& feet = robot_.Fsr();
  em::FootPressure_ fp;
  fp.header(Header(t, "torso"));
  fp.left_n(feet.left_n);
  fp.right_n(feet.right_n);
  dds_->fsr.Write(fp);

  // /tf: the torso in the world, then each body in its parent body (frames named after the
  // bodies' root URDF links), then the cameras' frames in the head.
  const auto poses = robot_.BodyPoses();
  const auto& bodies = model_->tree().bodies;
  tf2_msgs::msg::dds_::TFMessage_ tf;
  tf.transforms().push_back(Transform(t, kWorldFrame, bodies[0].name, poses[0]));
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const auto parent = static_cast<std::size_t>(bodies[b].parent);
    tf.transforms().push_back(
        Transform(t, bodies[parent].name, bodies[b].name, poses[parent].inverse() * poses[b]));
  }
  for (const auto& [body, link, in_body] : fixed_links_)
    tf.transforms().push_back(Transform(t, body, link, in_body));
  dds_->tf.Write(tf);

  if (cameras_ && new_tick) {
    const auto per_frame =
        std::max(1LL, std::llround(1.0 / config_.camera_rate_hz / robot_.control_period_s()));
    if (robot_.ticks() % per_frame == 0) cameras_->Offer({t, poses});
  }
}

void RobotApp::Run() {
  spdlog::info(
      "evogait-robot on DDS domain {}: {} joints, {:g} Hz control, {}", config_.domain_id,
      robot_.Joints().names.size(), 1.0 / robot_.control_period_s(),
      config_.lockstep ? std::string("lockstep") : fmt::format("{:g}x real time", config_.speed));
  Publish();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const long long start_tick = robot_.ticks();
  while (!stop_) {
    if (config_.lockstep) {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::milliseconds(100),
                   [&] { return stop_ || steps_granted_ > 0 || !commands_.empty(); });
      if (stop_) break;
      if (steps_granted_ == 0) {
        lock.unlock();
        ApplyCommands();  // a reset or a refusal needs no step
        Publish(false);   // and clients that joined late see the state while it waits
        continue;
      }
      --steps_granted_;
    } else {
      const double due_s = static_cast<double>(robot_.ticks() - start_tick + 1) *
                           robot_.control_period_s() / config_.speed;
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_until(
          lock,
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(due_s)),
          [&] { return stop_.load(); });
      if (stop_) break;
    }
    ApplyCommands();
    robot_.Tick();
    Publish();
  }
  if (cameras_)
    spdlog::info("cameras: {} frames rendered, {} dropped", cameras_->rendered, cameras_->dropped);
}

void RobotApp::Stop() {
  stop_ = true;
  cv_.notify_all();
}

}  // namespace evogait::robot_service
