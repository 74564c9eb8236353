// evogait-sim: run one trial from the command line, or measure the simulator's speed.
//   evogait-sim evaluate --genome FILE.json [--duration S] [--seed N] [--options FILE.json]
//                        [--record FILE.json]
//   evogait-sim evaluate --db FILE.sqlite --evaluation ID [--record FILE.json]   (exact replay)
//   evogait-sim bench [--trials N] [--genome FILE.json]
//   evogait-sim crosscheck --genome FILE.json [--duration S] [--seed N]   (Bullet against MuJoCo)
//   (evaluate, validate and bench take --engine bullet|mujoco)
//   evogait-sim export --genome FILE.json --format naoqi-python|json|csv [--duration S]
//                      [--rate-hz R] [--output FILE]       (a gait for a real Nao)
//   evogait-sim schema [--markdown | --idl]   the genes, indicators and options (GET
//                                     /api/v1/schema), the options reference in Markdown, or the
//                                     options' DDS IDL (idl/evogait_types.idl)
// Exit codes (error.h): 0 done, 2 bad input (missing file, malformed JSON, bad value), 1 internal.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "evogait/common/data_dir.h"
#include "evogait/common/error.h"
#include "evogait/service/cli.h"
#include "evogait/common/json_fields.h"
#include "evogait/export/naoqi_export.h"
#include "evogait/experiment/crosscheck.h"
#include "evogait/local_evaluator/local_evaluator.h"
#include "evogait/experiment/experiment_config.h"
#include "evogait/experiment/runner.h"
#include "evogait/experiment/schema.h"
#include "evogait/store/store.h"
#include "evogait/gait/genome.h"
#include "evogait/engines/robust.h"
#include "evogait/engines/run_job.h"
#include "evogait/engines/trial.h"
#include "evogait/sim/trial_json.h"

namespace {

using evogait::Error;
using evogait::ErrorCode;

std::string ReadFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::kNotFound, what + " " + path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

evogait::gait::Genome LoadGenome(const std::string& path) {
  const auto j = evogait::ParseJson(ReadFile(path, "genome"), "genome " + path);
  try {
    return evogait::gait::GenomeFromJson(j);
  } catch (const Error& e) {
    throw Error(e.code(), "genome " + path + ": " + e.what());
  }
}

// A trial options file as JSON, or an empty object when no file is given.
nlohmann::json LoadOptionsJson(const std::string& path) {
  if (path.empty()) return nlohmann::json::object();
  return evogait::ParseJson(ReadFile(path, "options"), "options " + path);
}

// Trial options from a JSON file, or the defaults when no file is given.
evogait::sim::TrialOptions LoadOptions(const std::string& path) {
  return evogait::sim::TrialOptionsFromJson(LoadOptionsJson(path), "trial");
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorCode::kNotFound, "cannot write " + path);
  out << text;
  if (!out) throw Error(ErrorCode::kInternal, "failed writing " + path);
}


namespace sim = evogait::sim;

// ---- evaluate: one trial, or the exact replay of a stored evaluation ----
struct EvaluateArgs {
  CLI::App* cmd = nullptr;
  std::string genome_path, options_path, record_path, db_path, engine;
  double duration_s = 10.0;
  long long seed = 0;
  long long evaluation_id = 0;
};

void AddEvaluate(CLI::App& app, EvaluateArgs& a, const CLI::Validator& engines) {
  a.cmd = app.add_subcommand("evaluate", "evaluate one genome and print its indicators as JSON");
  auto* genome_opt = a.cmd->add_option("--genome", a.genome_path, "genome JSON file");
  auto* db_opt = a.cmd->add_option("--db", a.db_path, "replay a stored evaluation from this database...");
  auto* eval_id_opt = a.cmd->add_option("--evaluation", a.evaluation_id, "...with this evaluations.id (genome and trial options as stored)");
  db_opt->needs(eval_id_opt);
  eval_id_opt->needs(db_opt);
  genome_opt->excludes(db_opt);
  a.cmd->add_option("--duration", a.duration_s, "gait time in seconds (default 10)");
  a.cmd->add_option("--seed", a.seed, "seed for the trial's random choices");
  a.cmd->add_option("--engine", a.engine, "physics engine: bullet or mujoco (default: the options', else bullet)")->check(engines);
  a.cmd->add_option("--options", a.options_path, "trial options JSON file");
  a.cmd->add_option("--record", a.record_path, "write the trajectory to this JSON file");
}

int RunEvaluate(const sim::SimModel& model, const EvaluateArgs& a) {
  if (a.genome_path.empty() && a.db_path.empty())
    throw Error(ErrorCode::kInvalidArgument, "evaluate: give --genome FILE or --db FILE --evaluation ID");
  sim::Job job;  // a stored robust evaluation replays all its conditions
  if (!a.db_path.empty()) {
    if (!std::filesystem::exists(a.db_path)) throw Error(ErrorCode::kNotFound, "database " + a.db_path + ": no such file");
    const auto store = evogait::store::Store::Open(a.db_path);
    const auto row = store->GetEvaluation(a.evaluation_id);
    if (!row) throw Error(ErrorCode::kNotFound, "evaluation " + std::to_string(a.evaluation_id) + " is not in " + a.db_path);
    job.genome = evogait::gait::FromVector(row->genes);
    const auto exp = store->GetExperiment(row->experiment_id);
    if (!exp) throw Error(ErrorCode::kNotFound, "experiment " + std::to_string(row->experiment_id) + " is not in " + a.db_path);
    const auto config = evogait::experiment::StoredConfig(*exp);
    job.options = evogait::experiment::TrialOptionsFor(config, row->generation, row->individual);
    job.robust = config.robust;
  } else {
    job.genome = LoadGenome(a.genome_path);
  }
  if (!a.options_path.empty()) job.options = LoadOptions(a.options_path);
  if (a.cmd->count("--duration") > 0) job.options.duration_s = a.duration_s;
  if (a.cmd->count("--seed") > 0) {
    if (a.seed < 0) throw Error(ErrorCode::kInvalidArgument, "--seed: must be >= 0");
    job.options.seed = static_cast<std::uint64_t>(a.seed);
  }
  if (!a.engine.empty()) job.options.engine = sim::EngineKindFromString(a.engine, "--engine");
  sim::Validate(job.options);
  job.record = !a.record_path.empty();
  const sim::JobResult r = evogait::engines::RunJob(model, job);
  if (r.trajectory) WriteFile(a.record_path, sim::ToJson(*r.trajectory).dump());
  std::cout << sim::ToJson(r.result).dump() << "\n";
  return 0;
}

// ---- validate: fresh perturbed conditions from the validation stream ----
struct ValidateArgs {
  CLI::App* cmd = nullptr;
  std::string genome, options, ranges, engine = "bullet";
  int conditions = 50;
  long long seed = 1;
  bool per_condition = false;
  double fall_tilt_deg = 0.0;  // 0: the options' (trial.fall_tilt_deg, 50 by default)
};

void AddValidate(CLI::App& app, ValidateArgs& a, const CLI::Validator& engines) {
  a.cmd = app.add_subcommand("validate", "run a genome under fresh perturbed conditions and report how it holds up");
  a.cmd->add_option("--genome", a.genome, "genome JSON file")->required();
  a.cmd->add_option("--conditions", a.conditions, "number of conditions")->check(CLI::Range(1, 1000))->capture_default_str();
  a.cmd->add_option("--seed", a.seed, "seed of the validation conditions")->capture_default_str();
  a.cmd->add_option("--options", a.options,
                    "trial options JSON file (the nominal trial's settings; each condition draws "
                    "its step, solver iterations, friction, masses, push and slope from --ranges)");
  a.cmd->add_option("--ranges", a.ranges,
                    "condition ranges JSON file, the keys of an experiment's robust.ranges "
                    "(default: its defaults)");
  a.cmd->add_option("--engine", a.engine, "physics engine: bullet or mujoco")->check(engines)->capture_default_str();
  a.cmd->add_flag("--per-condition", a.per_condition, "include every condition's indicators");
  a.cmd->add_option("--fall-tilt-deg", a.fall_tilt_deg,
                    "a stricter tilt limit: a trial whose torso tilts further counts as fallen (default: the "
                    "options' trial.fall_tilt_deg, 50)")
      ->check(CLI::Range(1.0, 180.0));
}

int RunValidate(const sim::SimModel& model, const ValidateArgs& a) {
  const auto genome = LoadGenome(a.genome);
  const nlohmann::json options_json = LoadOptionsJson(a.options);
  sim::TrialOptions options = sim::TrialOptionsFromJson(options_json, "trial");
  if (a.seed < 0) throw Error(ErrorCode::kInvalidArgument, "--seed: must be >= 0");
  options.engine = sim::EngineKindFromString(a.engine, "--engine");
  if (a.fall_tilt_deg > 0.0) options.fall_tilt_deg = a.fall_tilt_deg;
  sim::ConditionRanges ranges;
  if (!a.ranges.empty()) {
    const auto j = evogait::ParseJson(ReadFile(a.ranges, "ranges"), "ranges " + a.ranges);
    try {
      ranges = sim::ConditionRangesFromJson(j, "ranges");
    } catch (const Error& e) {
      throw Error(e.code(), "ranges " + a.ranges + ": " + e.what());
    }
  }
  // What every condition sets for itself, an --options file or --engine decides for the
  // nominal trial only: say so rather than drop it silently.
  for (const auto& field : sim::SettingsConditionsReplace(options_json, ranges))
    std::cerr << "evogait-sim: note: every condition sets trial." << field
              << " (--ranges); --options sets it for the nominal trial only\n";
  if (a.cmd->count("--engine") > 0 && !ranges.engines.empty())
    std::cerr << "evogait-sim: note: the conditions run in the engines of --ranges; "
                 "--engine sets the nominal trial's only\n";
  auto report = sim::ValidateGenome(model, genome, options, ranges, a.conditions, static_cast<std::uint64_t>(a.seed));
  if (!a.per_condition) report.erase("per_condition");
  std::cout << report.dump() << "\n";
  return 0;
}

// ---- export: a gait's joint timeline for a real Nao ----
struct ExportArgs {
  CLI::App* cmd = nullptr;
  std::string genome, format = "naoqi-python", output;
  evogait::exporter::ExportOptions options;
};

void AddExport(CLI::App& app, ExportArgs& a) {
  a.cmd = app.add_subcommand("export", "export a gait's joint timeline for a real Nao (NAOqi)");
  a.cmd->add_option("--genome", a.genome, "genome JSON file")->required();
  a.cmd->add_option("--format", a.format, "naoqi-python, json or csv")
      ->check(CLI::IsMember({"naoqi-python", "json", "csv"}))
      ->capture_default_str();
  a.cmd->add_option("--duration", a.options.duration_s, "gait time in seconds, blend-in included")->capture_default_str();
  a.cmd->add_option("--rate-hz", a.options.rate_hz, "samples per second")->capture_default_str();
  a.cmd->add_option("--output", a.output, "write to this file (default: stdout)");
}

int RunExport(const sim::SimModel& model, const ExportArgs& a) {
  const auto genome = LoadGenome(a.genome);
  const auto timeline = evogait::exporter::ExportTimeline(model.robot(), genome, a.options);
  evogait::exporter::Provenance provenance;
  provenance.genome = evogait::gait::ToJson(genome);
  provenance.source = "genome file " + a.genome;
  provenance.commit = evogait::exporter::BuildCommit();
  const std::string text = a.format == "json"  ? evogait::exporter::ToJson(timeline, provenance).dump() + "\n"
                           : a.format == "csv" ? evogait::exporter::ToCsv(timeline, provenance)
                                               : evogait::exporter::ToNaoqiScript(genome, timeline, a.options, provenance);
  if (a.output.empty()) {
    std::cout << text;
  } else {
    WriteFile(a.output, text);
  }
  return 0;
}

// ---- bench: trial throughput on one core ----
struct BenchArgs {
  CLI::App* cmd = nullptr;
  int trials = 5;
  std::string genome;  // empty: config/genomes/walking.json in the data folder
  std::string engine = "bullet";
};

void AddBench(CLI::App& app, BenchArgs& a, const CLI::Validator& engines) {
  a.cmd = app.add_subcommand("bench", "measure trial throughput on one core");
  a.cmd->add_option("--trials", a.trials, "number of trials")->check(CLI::Range(1, 10000));
  a.cmd->add_option("--genome", a.genome, "genome JSON file (default: config/genomes/walking.json of the data folder)");
  a.cmd->add_option("--engine", a.engine, "physics engine: bullet or mujoco")->check(engines)->capture_default_str();
}

int RunBench(const sim::SimModel& model, const BenchArgs& a) {
  const auto genome = LoadGenome(a.genome.empty() ? evogait::DataPath("config/genomes/walking.json").string() : a.genome);
  sim::TrialOptions options;
  options.engine = sim::EngineKindFromString(a.engine, "--engine");
  long long steps = 0;
  double sim_s = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < a.trials; ++i) {
    const auto r = sim::EvaluateGait(model, genome, options);
    steps += r.physics_steps;
    sim_s += r.sim_time_s;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json out = {{"engine", a.engine},
                        {"trials", a.trials},
                        {"time_step_s", options.physics.time_step_s},
                        {"solver_iterations", options.physics.solver_iterations},
                        {"physics_steps", steps},
                        {"wall_time_s", wall_s},
                        {"steps_per_second", static_cast<double>(steps) / wall_s},
                        {"real_time_factor", sim_s / wall_s},
                        {"trials_per_second", a.trials / wall_s}};
  std::cout << out.dump() << "\n";
  return 0;
}

// ---- crosscheck: Bullet against MuJoCo ----
struct CrosscheckArgs {
  CLI::App* cmd = nullptr;
  std::string genome, options;
  double duration_s = 10.0;
  long long seed = 0;
};

void AddCrosscheck(CLI::App& app, CrosscheckArgs& a) {
  a.cmd = app.add_subcommand("crosscheck", "run a genome in Bullet and in MuJoCo and compare the outcomes");
  a.cmd->add_option("--genome", a.genome, "genome JSON file")->required();
  a.cmd->add_option("--duration", a.duration_s, "gait time in seconds")->capture_default_str();
  a.cmd->add_option("--seed", a.seed, "seed for the trial's random choices")->capture_default_str();
  a.cmd->add_option("--options", a.options, "trial options JSON file");
}

int RunCrosscheck(const std::shared_ptr<const sim::SimModel>& model, const CrosscheckArgs& a) {
  const auto genome = LoadGenome(a.genome);
  sim::TrialOptions options = LoadOptions(a.options);
  if (a.cmd->count("--duration") > 0) options.duration_s = a.duration_s;
  if (a.seed < 0) throw Error(ErrorCode::kInvalidArgument, "--seed: must be >= 0");
  options.seed = static_cast<std::uint64_t>(a.seed);
  sim::Validate(options);
  evogait::experiment::LocalEvaluator evaluator(model, 2, "evogait-sim");
  std::cout << sim::ToJson(evogait::experiment::Crosscheck(evaluator, genome, options)).dump() << "\n";
  return 0;
}

// ---- schema: what users write and read, from its declarations ----
struct SchemaArgs {
  CLI::App* cmd = nullptr;
  bool markdown = false;
  bool idl = false;
};

void AddSchema(CLI::App& app, SchemaArgs& a) {
  a.cmd = app.add_subcommand("schema", "print the genes, the indicators and the options' schemas as JSON");
  a.cmd->add_flag("--markdown", a.markdown, "print the options reference in Markdown instead");
  a.cmd->add_flag("--idl", a.idl, "print the options as DDS IDL (idl/evogait_types.idl) instead")->excludes("--markdown");
}

int RunSchema(const SchemaArgs& a) {
  std::cout << (a.markdown ? evogait::experiment::OptionsReference()
                : a.idl    ? evogait::experiment::OptionsIdl()
                           : evogait::experiment::SchemaDocument().dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"evogait-sim: one Nao walking trial in Bullet, on simulated time"};
  app.require_subcommand(1);
  std::string model_path = sim::SimModel::DefaultUrdfPath();
  app.add_option("--model", model_path, "robot URDF")->capture_default_str();
  const auto engines = CLI::IsMember({"bullet", "mujoco"});
  EvaluateArgs evaluate;
  ValidateArgs validate;
  ExportArgs export_args;
  BenchArgs bench;
  CrosscheckArgs crosscheck;
  SchemaArgs schema;
  AddEvaluate(app, evaluate, engines);
  AddValidate(app, validate, engines);
  AddExport(app, export_args);
  AddBench(app, bench, engines);
  AddCrosscheck(app, crosscheck);
  AddSchema(app, schema);
  if (auto code = evogait::service::ParseCommandLine(app, argc, argv)) return *code;

  try {
    if (*schema.cmd) return RunSchema(schema);  // needs no model
    const auto model = sim::SimModel::LoadFile(model_path);
    if (*evaluate.cmd) return RunEvaluate(*model, evaluate);
    if (*validate.cmd) return RunValidate(*model, validate);
    if (*crosscheck.cmd) return RunCrosscheck(model, crosscheck);
    if (*export_args.cmd) return RunExport(*model, export_args);
    if (*bench.cmd) return RunBench(*model, bench);
  } catch (const Error& e) {
    std::cerr << "evogait-sim: " << e.what() << "\n";
    return evogait::ExitCode(e.code());
  } catch (const std::exception& e) {
    std::cerr << "evogait-sim: unexpected error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
