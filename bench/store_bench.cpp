// The rate one SQLite writer sustains: evaluations stored one transaction each, as the evolution
// service stores them (WAL, synchronous=NORMAL), into a real file (docs/deployment.md, "A farm of
// 1,000 workers").
//   store_bench [--rows 20000] [--dir /tmp]
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "evogait/store/store.h"

using namespace evogait;

int main(int argc, char** argv) {
  CLI::App app{"store_bench: evaluations per second one SQLite writer stores"};
  int rows = 20000;
  std::string dir = std::filesystem::temp_directory_path().string();
  app.add_option("--rows", rows, "evaluations to store")->check(CLI::Range(100, 10000000));
  app.add_option("--dir", dir, "directory for the database file");
  CLI11_PARSE(app, argc, argv);
  const auto path =
      std::filesystem::path(dir) / ("evogait-store-bench-" + std::to_string(getpid()) + ".sqlite");
  double rate = 0.0;
  try {
    auto s = store::Store::Open(path.string());
    const auto id = s->CreateExperiment("store-bench", "random", "{}", 1, rows);
    store::EvaluationRow r;
    r.experiment_id = id;
    r.worker = "bench";
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < rows; ++i) {
      r.generation = i / 100;
      r.individual = i % 100;
      r.genes[0] = 0.5 + (i % 97) / 97.0;
      r.result.fitness = (i * 7919 % 1000) / 1000.0;
      r.result.indicators.distance_m = r.result.fitness;
      s->InsertEvaluation(r);
    }
    const double s_elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rate = rows / s_elapsed;
  } catch (const std::exception& e) {
    std::cerr << "store_bench: " << e.what() << "\n";
    std::filesystem::remove(path);
    return 1;
  }
  for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + ext);
  std::cout << "| one SQLite writer, one transaction per evaluation | " << rows << " | "
            << static_cast<long>(rate) << " evaluations/s |\n";
  return 0;
}
