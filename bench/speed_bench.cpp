// Trial speed side by side, in one run, as ratios (docs/benchmarks.md, "Trial speed"):
//  1. ours against MuJoCo: the same default trial (robot, step, gait, timeline) in Bullet and in
//     MuJoCo, interleaved round by round, physics steps per second and the outcome in each, and
//     Bullet with the servo as constraint rows (the physics before the explicit servo);
//  2. ours against the reference: every committed gait at the default step and solver and at a
//     0.5 ms step with 50 solver iterations, the nominal trial and the mean over start postures
//     perturbed by --noise-deg (trials are chaotic, so one trial's distance is a sample, not a
//     value); the same for other steps and iteration counts, with their speed;
//  3. the trial's own cost: stepping the same world with the same controller and nothing else,
//     against the default trial, the trial recording its trajectory and the trial with a push.
//   speed_bench [--rounds 5] [--seeds 4] [--noise-deg 0.2] [--threads 2] [--sections
//   speed,accuracy,overhead]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "bench_util.h"
#include "evogait/gait/cpg.h"
#include "evogait/gait/genome.h"
#include "evogait/sim/engine.h"
#include "evogait/engines/trial.h"

using namespace evogait;

namespace {

using bench::CommittedGenome;
using bench::CommittedOptions;
using bench::Nao;

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

std::string Kilo(double steps_per_s) {
  return Fixed(steps_per_s / 1000.0, 1) + "k";
}

// Steps per second of one trial (recording its trajectory into `record` if given).
struct Timed {
  sim::TrialResult result;
  double steps_per_s;
};
Timed TimeTrial(const gait::Genome& g, const sim::TrialOptions& o,
                sim::Trajectory* record = nullptr) {
  const double t0 = Now();
  auto r = sim::EvaluateGait(Nao(), g, o, record);
  const double s = Now() - t0;
  return {r, static_cast<double>(r.physics_steps) / s};
}

sim::TrialOptions Options(double step_s, int iterations,
                          sim::EngineKind engine = sim::EngineKind::kBullet) {
  sim::TrialOptions o;
  o.engine = engine;
  o.physics.time_step_s = step_s;
  o.physics.solver_iterations = iterations;
  return o;
}

std::string Outcome(const sim::TrialResult& r) {
  return r.indicators.fell ? "fell at " + Fixed(r.indicators.fall_time_s, 1) + " s"
                           : Fixed(r.indicators.distance_m, 2) + " m, no fall";
}

// Runs jobs on `threads` threads (trials are deterministic, so the order does not matter).
void Parallel(std::vector<std::function<void()>>& jobs, int threads) {
  std::mutex m;
  std::size_t next = 0;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard<std::mutex> lock(m);
          if (next >= jobs.size()) return;
          i = next++;
        }
        jobs[i]();
      }
    });
  for (auto& th : pool) th.join();
}

void SpeedSection(const std::vector<std::string>& gaits, int rounds) {
  std::cout << "### Ours against MuJoCo\n\n"
            << "The default trial (1 s settle + 10 s gait at a 2 ms step, 10 solver iterations) in "
               "each engine, "
            << rounds
            << " interleaved rounds, medians. Bullet runs the default explicit servo and, for "
               "comparison, the servo as constraint rows without armature (the physics before "
               "it, config/physics/collisions.json).\n\n"
            << "| gait | Bullet: steps/s | MuJoCo: steps/s | **Bullet / MuJoCo** | Bullet outcome "
               "| MuJoCo outcome | constraint servo: steps/s | constraint servo / MuJoCo | nao-dc servo: Bullet "
               "steps/s | nao-dc: MuJoCo steps/s | **nao-dc: Bullet / MuJoCo** |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> ratios, old_ratios, dc_ratios;
  auto nao_dc = [](sim::EngineKind engine) {  // config/physics/nao-dc.json
    sim::TrialOptions o = Options(0.002, 10, engine);
    o.servo.model = sim::ServoModel::kNaoDc;
    o.servo.transport_delay_s = 0.01;
    return o;
  };
  for (const auto& name : gaits) {
    const auto g = CommittedGenome(name);
    std::vector<double> b, m, c, db, dm;
    sim::TrialResult rb, rm;
    for (int r = 0; r < rounds; ++r) {
      auto x = TimeTrial(g, Options(0.002, 10));
      auto y = TimeTrial(g, Options(0.002, 10, sim::EngineKind::kMujoco));
      auto z = TimeTrial(g, CommittedOptions("collisions"));
      db.push_back(TimeTrial(g, nao_dc(sim::EngineKind::kBullet)).steps_per_s);
      dm.push_back(TimeTrial(g, nao_dc(sim::EngineKind::kMujoco)).steps_per_s);
      b.push_back(x.steps_per_s);
      m.push_back(y.steps_per_s);
      c.push_back(z.steps_per_s);
      rb = x.result;
      rm = y.result;
    }
    const double ratio = Median(b) / Median(m);
    ratios.push_back(ratio);
    old_ratios.push_back(Median(c) / Median(m));
    std::cout << "| " << name << " | " << Kilo(Median(b)) << " | " << Kilo(Median(m)) << " | **"
              << Fixed(ratio, 2) << "** | " << Outcome(rb) << " | " << Outcome(rm) << " | "
              << Kilo(Median(c)) << " | " << Fixed(old_ratios.back(), 2) << " | " << Kilo(Median(db)) << " | "
              << Kilo(Median(dm)) << " | **" << Fixed(Median(db) / Median(dm), 2) << "** |\n";
    dc_ratios.push_back(Median(db) / Median(dm));
  }
  std::cout << "\nMedian over the gaits: Bullet steps " << Fixed(Median(ratios), 2)
            << "× as many physics steps per second as MuJoCo (" << Fixed(Median(old_ratios), 2)
            << "× with the constraint servo, " << Fixed(Median(dc_ratios), 2)
            << "× with the nao-dc servo of config/physics/nao-dc.json, whose trials of open-loop gaits end at "
               "their falls).\n\n";
}

struct Setting {
  double step_s;
  int iterations;
};

void AccuracySection(const std::vector<std::string>& gaits, int seeds, double noise_deg,
                     int threads, int rounds) {
  const Setting reference{0.0005, 50};
  // The first setting is the default.
  const std::vector<Setting> settings = {{0.002, 10}, {0.002, 5},  {0.002, 20}, {0.002, 50},
                                         {0.004, 10}, {0.001, 10}, {0.001, 20}};
  std::vector<gait::Genome> genomes;  // read once, not once per trial
  for (const auto& name : gaits) genomes.push_back(CommittedGenome(name));
  // results[setting][gait][seed]: seed 0 is the nominal trial (no noise).
  const int per_gait = seeds + 1;
  std::vector<std::vector<std::vector<sim::TrialResult>>> res(
      settings.size() + 1, std::vector<std::vector<sim::TrialResult>>(
                               gaits.size(), std::vector<sim::TrialResult>(per_gait)));
  std::vector<std::function<void()>> jobs;
  for (std::size_t s = 0; s <= settings.size(); ++s) {
    const Setting& st = s == 0 ? reference : settings[s - 1];
    for (std::size_t gi = 0; gi < gaits.size(); ++gi) {
      for (int k = 0; k < per_gait; ++k) {
        jobs.push_back([&, s, gi, k, st] {
          auto o = Options(st.step_s, st.iterations);
          if (k > 0) {
            o.start_noise_deg = noise_deg;
            o.seed = static_cast<std::uint64_t>(1000 + k);
          }
          res[s][gi][static_cast<std::size_t>(k)] = sim::EvaluateGait(Nao(), genomes[gi], o);
        });
      }
    }
  }
  const double t0 = Now();
  Parallel(jobs, threads);
  std::cerr << "accuracy: " << jobs.size() << " trials in " << Fixed(Now() - t0, 0) << " s\n";

  auto mean_distance = [&](std::size_t s, std::size_t gi) {
    double d = 0.0;
    for (int k = 1; k < per_gait; ++k)
      d += res[s][gi][static_cast<std::size_t>(k)].indicators.distance_m;
    return d / seeds;
  };
  auto falls = [&](std::size_t s, std::size_t gi) {
    int n = 0;
    for (int k = 1; k < per_gait; ++k)
      n += res[s][gi][static_cast<std::size_t>(k)].indicators.fell ? 1 : 0;
    return n;
  };
  std::cout << "### Ours against the reference (0.5 ms step, 50 solver iterations)\n\n"
            << "Distance of the nominal trial, and the mean distance and falls over " << seeds
            << " start postures with uniform noise of ±" << Fixed(noise_deg, 1)
            << "° on every joint (seeds 1001–" << 1000 + seeds
            << "), at the default setting and at the reference.\n\n"
            << "| gait | default: nominal | reference: nominal | default: mean (falls) | "
               "reference: mean (falls) | **mean: default / reference** |\n"
            << "|---|---|---|---|---|---|\n";
  for (std::size_t gi = 0; gi < gaits.size(); ++gi) {
    const auto& d = res[1][gi][0].indicators;
    const auto& r = res[0][gi][0].indicators;
    auto cell = [](const sim::Indicators& i) {
      return Fixed(i.distance_m, 3) + (i.fell ? " m, fell" : " m");
    };
    const double md = mean_distance(1, gi), mr = mean_distance(0, gi);
    std::cout << "| " << gaits[gi] << " | " << cell(d) << " | " << cell(r) << " | " << Fixed(md, 3)
              << " m (" << falls(1, gi) << ") | " << Fixed(mr, 3) << " m (" << falls(0, gi)
              << ") | **" << (std::fabs(mr) > 0.05 ? Fixed(md / mr, 3) : std::string("—"))
              << "** |\n";
  }

  // Speed of each setting against MuJoCo's default trial, interleaved, on the first gait.
  const auto& g = genomes.front();
  std::vector<std::vector<double>> sps(settings.size());
  std::vector<double> mj;
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t s = 0; s < settings.size(); ++s)
      sps[s].push_back(
          TimeTrial(g, Options(settings[s].step_s, settings[s].iterations)).steps_per_s);
    mj.push_back(TimeTrial(g, Options(0.002, 10, sim::EngineKind::kMujoco)).steps_per_s);
  }
  std::cout << "\n### Step and solver settings\n\n"
            << "Each setting's mean distance over the noisy starts over the reference's, per gait; "
               "the worst gap over "
            << "the gaits that never fall at the reference; its speed on `" << gaits.front()
            << "` against MuJoCo's default trial in the same rounds. Simulated seconds per wall "
               "second count the "
            << "step length; MuJoCo's are at 2 ms.\n\n| step | iterations |";
  for (const auto& name : gaits) std::cout << " " << name << " |";
  std::cout
      << " worst gap | steps/s | steps/s vs MuJoCo | simulated s per s vs MuJoCo |\n|---|---|";
  for (std::size_t gi = 0; gi < gaits.size(); ++gi) std::cout << "---|";
  std::cout << "---|---|---|---|\n";
  const double mjm = Median(mj);
  for (std::size_t s = 0; s < settings.size(); ++s) {
    double worst = 0.0;
    std::cout << "| " << Fixed(settings[s].step_s * 1000.0, 1) << " ms"
              << (s == 0 ? " (default)" : "") << " | " << settings[s].iterations << " |";
    for (std::size_t gi = 0; gi < gaits.size(); ++gi) {
      const double mr = mean_distance(0, gi);
      if (std::fabs(mr) <= 0.05) {
        std::cout << " — |";
        continue;
      }
      const double ratio = mean_distance(s + 1, gi) / mr;
      std::cout << " " << Fixed(ratio, 3)
                << (falls(s + 1, gi) != falls(0, gi) ? " (falls differ)" : "") << " |";
      if (falls(0, gi) == 0) worst = std::max(worst, std::fabs(ratio - 1.0));
    }
    const double v = Median(sps[s]);
    std::cout << " " << Fixed(100.0 * worst, 1) << " % | " << Kilo(v) << " | " << Fixed(v / mjm, 2)
              << " | " << Fixed(v * settings[s].step_s / (mjm * 0.002), 2) << " |\n";
  }
  std::cout << "\nMuJoCo's default trial in these rounds: " << Kilo(mjm) << " steps/s.\n\n";
}

// Steps per second of the same world with the trial's controller and nothing else.
double ControllerOnly(const gait::Genome& g, const sim::TrialOptions& o) {
  const double t0 = Now();
  const long long steps = bench::StepControllerOnly(g, o);
  return static_cast<double>(steps) / (Now() - t0);
}

void OverheadSection(const std::string& gait_name, int rounds) {
  const auto g = CommittedGenome(gait_name);
  const sim::TrialOptions o;
  sim::TrialOptions push = o;
  push.physics.push_impulse_n_s = 0.5;
  push.physics.push_direction_rad = 1.0;
  push.physics.push_time_s = 5.0;
  std::vector<double> bare, trial, rec, pushed;
  for (int r = 0; r < rounds; ++r) {
    bare.push_back(ControllerOnly(g, o));
    trial.push_back(TimeTrial(g, o).steps_per_s);
    sim::Trajectory t;
    rec.push_back(TimeTrial(g, o, &t).steps_per_s);
    pushed.push_back(TimeTrial(g, push).steps_per_s);
  }
  const double b = Median(bare);
  std::cout << "### The trial's own cost\n\n"
            << "`" << gait_name << "` at the default setting, " << rounds
            << " interleaved rounds, medians. The reference "
            << "steps the same world with the same target schedule and nothing else (no "
               "indicators, fall check, sole "
            << "sampling, energy or recording).\n\n"
            << "| run | steps/s | cost per step vs the controller alone |\n|---|---|---|\n"
            << "| the controller alone (reference) | " << Kilo(b) << " | — |\n";
  auto row = [&](const std::string& label, const std::vector<double>& v) {
    std::cout << "| " << label << " | " << Kilo(Median(v)) << " | **"
              << (b / Median(v) - 1.0 >= 0 ? "+" : "") << Fixed(100.0 * (b / Median(v) - 1.0), 1)
              << " %** |\n";
  };
  row("default trial (indicators, fall check, soles, energy)", trial);
  row("default trial, recording the trajectory at 50 Hz", rec);
  row("default trial with a 0.5 N·s push (a robust condition's perturbation)", pushed);
  std::cout << "\n";
}

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "speed_bench: trial speed against MuJoCo, accuracy against a 0.5 ms reference, the trial's "
      "own cost"};
  int rounds = 5, seeds = 4, threads = 2;
  double noise_deg = 0.2;
  std::string gaits = "walking,robust,transfer,transfer-fast,champion";
  std::string accuracy_gaits =
      "walking,robust,transfer,transfer-fast,transfer-explicit,transfer-response,cmaes-stepping,fast-shuffle,standing";
  std::string sections = "speed,accuracy,overhead";
  app.add_option("--rounds", rounds, "interleaved timing rounds")->check(CLI::Range(1, 100));
  app.add_option("--seeds", seeds, "noisy start postures per gait and setting")
      ->check(CLI::Range(1, 100));
  app.add_option("--noise-deg", noise_deg, "start posture noise (deg)")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--threads", threads, "threads for the accuracy trials (not timed)")
      ->check(CLI::Range(1, 64));
  app.add_option("--gaits", gaits, "committed gaits timed against MuJoCo");
  app.add_option("--accuracy-gaits", accuracy_gaits, "committed gaits compared with the reference");
  app.add_option("--sections", sections, "speed, accuracy, overhead");
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& s : Split(sections)) {
      if (s == "speed") {
        SpeedSection(Split(gaits), rounds);
      } else if (s == "accuracy") {
        AccuracySection(Split(accuracy_gaits), seeds, noise_deg, threads, rounds);
      } else if (s == "overhead") {
        OverheadSection(Split(gaits).front(), rounds);
      } else {
        std::cerr << "speed_bench: unknown section '" << s << "' (speed, accuracy, overhead)\n";
        return 2;
      }
      std::cout.flush();
    }
  } catch (const std::exception& e) {
    std::cerr << "speed_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
