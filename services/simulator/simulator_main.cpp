// evogait-simulator: a stateless simulator worker on the DDS domain. It links the simulation
// library and DDS only: no database.
//   evogait-simulator [--threads N] [--id NAME] [--model FILE.urdf] [--log-level L]
// DDS transports and discovery come from FASTRTPS_DEFAULT_PROFILES_FILE (config/dds/*.xml).
#include <string>
#include <thread>

#include "evogait/common/worker_names.h"
#include "evogait/dds/worker_filter.h"
#include "evogait/service/cli.h"
#include "evogait/service/run_app.h"
#include "worker_app.h"

int main(int argc, char** argv) {
  CLI::App cli{"evogait-simulator: a simulator worker on the DDS domain"};
  evogait::simulator::WorkerConfig config;
  config.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string model_path = evogait::sim::SimModel::DefaultUrdfPath();
  std::string log_level = "info";
  cli.add_option("--threads", config.threads, "trials run at once (default: the cores)")->check(CLI::Range(1, 256));
  cli.add_option("--id", config.worker_id,
                 "worker id, at most " + std::to_string(evogait::dds::kMaxWorkerIdBytes) +
                     " bytes, not \"" + evogait::kCachedWorker + "\" (default: <host>-<pid>)");
  cli.add_option("--model", model_path, "robot URDF")->capture_default_str();
  evogait::service::AddLogLevelOption(cli, log_level);
  if (auto code = evogait::service::ParseCommandLine(cli, argc, argv)) return *code;
  evogait::service::SetupLogging("evogait-simulator", log_level);
  return evogait::service::RunApp<evogait::simulator::WorkerApp>("evogait-simulator", [&] {
    return std::make_unique<evogait::simulator::WorkerApp>(config, evogait::sim::SimModel::LoadFile(model_path));
  });
}
