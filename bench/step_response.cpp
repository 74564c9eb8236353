// The knee's response to a 5° step of its target, for each servo model in each engine: the
// robot held in the air (gravity 0, so the leg's own inertia is the load), the step given at a
// 100 Hz control tick, the angle sampled every physics step. Prints, per model and engine, the
// times from the command to 10 %, 50 % and 90 % of the step, the overshoot and the settled
// error, and with --csv FILE the angles over time (docs/concepts/actuators.md, "Step response";
// scripts/plot_step_response.py draws them).
//   step_response [--csv FILE] [--step-deg 5]
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "bench_util.h"
#include "evogait/common/error.h"

namespace {

using namespace evogait;

struct Case {
  std::string name;
  sim::ServoOptions servo;
};

struct Response {
  std::vector<double> t_s, angle_deg;
};

Response Run(sim::EngineKind engine, const sim::ServoOptions& servo, double step_deg) {
  sim::PhysicsOptions physics;
  physics.gravity_mps2 = 0.0;
  auto world = engines::MakeEngine(engine, bench::Nao(), physics, servo);
  const gait::LegTargets neutral = gait::NeutralPosture();
  world->Place(neutral);
  const auto knee = gait::Index(gait::LegJoint::kLKneePitch);
  const int per_tick = static_cast<int>(std::lround(1.0 / (servo.control_rate_hz * physics.time_step_s)));
  for (int k = 0; k < 50; ++k) {  // 0.5 s at the neutral posture: the play taken up, at rest
    world->SetTargets(neutral);
    for (int i = 0; i < per_tick; ++i) world->Step();
  }
  const double start = world->JointAngles()[knee];
  gait::LegTargets target = neutral;
  target[knee] = start + step_deg * std::numbers::pi / 180.0;
  Response r;
  for (int k = 0; k < 30; ++k) {  // 0.3 s after the command
    world->SetTargets(target);
    for (int i = 0; i < per_tick; ++i) {
      world->Step();
      r.t_s.push_back((k * per_tick + i + 1) * physics.time_step_s);
      r.angle_deg.push_back((world->JointAngles()[knee] - start) * 180.0 / std::numbers::pi);
    }
  }
  return r;
}

// The first time the response reaches `share` of the step (ms), or -1.
double TimeTo(const Response& r, double share, double step_deg) {
  for (std::size_t i = 0; i < r.t_s.size(); ++i)
    if (r.angle_deg[i] >= share * step_deg) return 1000.0 * r.t_s[i];
  return -1.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"step_response: the knee's response to a step of its target, per servo model and engine"};
  std::string csv;
  double step_deg = 5.0;
  app.add_option("--csv", csv, "write t_s and every case's angle to this CSV file");
  app.add_option("--step-deg", step_deg, "the step")->check(CLI::Range(0.1, 30.0))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<Case> cases;
    cases.push_back({"ideal", sim::ServoOptions{}});
    sim::ServoOptions dc;
    dc.model = sim::ServoModel::kNaoDc;
    cases.push_back({"nao-dc", dc});
    dc.transport_delay_s = 0.01;
    cases.push_back({"nao-dc + 10 ms delay", dc});
    std::printf("| servo | engine | t10 (ms) | t50 (ms) | t90 (ms) | overshoot | error at 0.3 s |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    std::vector<std::pair<std::string, Response>> all;
    for (const auto& c : cases)
      for (auto engine : {sim::EngineKind::kBullet, sim::EngineKind::kMujoco}) {
        const Response r = Run(engine, c.servo, step_deg);
        double peak = 0.0;
        for (double a : r.angle_deg) peak = std::max(peak, a);
        std::printf("| %s | %s | %.0f | %.0f | %.0f | %.1f %% | %.2f° |\n", c.name.c_str(),
                    std::string(sim::ToString(engine)).c_str(), TimeTo(r, 0.1, step_deg), TimeTo(r, 0.5, step_deg),
                    TimeTo(r, 0.9, step_deg), 100.0 * std::max(0.0, peak - step_deg) / step_deg,
                    step_deg - r.angle_deg.back());
        all.emplace_back(c.name + " (" + std::string(sim::ToString(engine)) + ")", r);
      }
    if (!csv.empty()) {
      std::ofstream out(csv);
      if (!out) throw Error(ErrorCode::kNotFound, "--csv " + csv + ": cannot write");
      out << "t_s";
      for (const auto& [name, r] : all) out << "," << name;
      out << "\n";
      for (std::size_t i = 0; i < all.front().second.t_s.size(); ++i) {
        out << all.front().second.t_s[i];
        for (const auto& [name, r] : all) out << "," << r.angle_deg[i];
        out << "\n";
      }
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "step_response: %s\n", e.what());
    return ExitCode(e.code());
  }
  return 0;
}
