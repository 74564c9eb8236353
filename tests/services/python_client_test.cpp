// The Python client (clients/python) against a real gateway, evolution service and simulator on
// loopback DDS: its example submits an experiment, follows it and prints the best evaluation;
// a refusal comes back as ApiError with the API's message; the export is the NAOqi script.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "evogait/store/store.h"
#include "process_util.h"
#include "service_process.h"

namespace {

class PythonClient : public ServiceTest {
 protected:
  PythonClient() : ServiceTest("evogait-python-client") {}
  static std::string Root() { return EVOGAIT_SOURCE_DIR_FOR_TESTS; }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

std::string LastLine(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

TEST_F(PythonClient, TheExampleRunsAnExperimentAndPrintsItsBest) {
  ServiceProcess sim("evogait-simulator", {"--threads", "2", "--id", "w1"}, Log("w1"));
  ServiceProcess evolution("evogait-evolution", {"--db", db_, "--poll", "0.2"}, Log("evolution"));
  ServiceProcess gateway("evogait-gateway", {"--db", db_, "--port", "0"}, Log("gateway"));
  const int port = WaitForGatewayPort(Log("gateway"), 30);
  ASSERT_GT(port, 0) << "the gateway logged no port";
  const std::string url = "http://127.0.0.1:" + std::to_string(port);
  const std::string example = "python3 " + Root() + "/clients/python/examples/run_experiment.py --url " + url;

  const std::string good = Write("good.json", R"({"name": "from-python", "algorithm": "random", "population_size": 3,
      "generations": 2, "seed": 5, "trial": {"duration_s": 1}})");
  const RunResult r = RunCommand(example + " --experiment " + good + " --poll 0.2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("of 6 evaluations"), std::string::npos) << r.err;  // its progress
  const auto best = nlohmann::json::parse(LastLine(r.out));
  auto store = evogait::store::Store::Open(db_);
  const auto at = r.err.find("experiment ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const std::int64_t experiment_id = std::stoll(r.err.substr(at + 11));  // "experiment N submitted"
  const auto stored = store->Best(experiment_id);
  ASSERT_TRUE(stored);
  EXPECT_EQ(best["id"].get<std::int64_t>(), stored->id);
  EXPECT_EQ(best["fitness"].get<double>(), stored->result.fitness);
  EXPECT_EQ(best["genome"]["frequency_hz"].get<double>(), stored->genes[0]);

  // A refusal: exit 2, the API's message naming the field, nothing stored.
  const std::string bad = Write("bad.json", R"({"name": "bad", "population_size": 0})");
  const RunResult refused = RunCommand(example + " --experiment " + bad);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("population_size"), std::string::npos) << refused.err;
  EXPECT_EQ(store->CountExperiments(std::nullopt), 1);

  // The library: ApiError carries the status; the export is the NAOqi script.
  const std::string script = Write("lib.py", "import sys\nsys.path.insert(0, '" + Root() + "/clients/python')\n" +
                                                 R"(from evogait_client import ApiError, Client
api = Client(sys.argv[1])
try:
    api.evaluation(999999)
    print("no error")
except ApiError as e:
    print("status", e.status)
text = api.export(int(sys.argv[2]))
print("naoqi" if "from naoqi import ALProxy" in text else "not a script")
print(len(api.workers()["workers"]))
)");
  const RunResult lib = RunCommand("python3 " + script + " " + url + " " + std::to_string(stored->id));
  ASSERT_EQ(lib.exit_code, 0) << lib.err;
  EXPECT_NE(lib.out.find("status 404"), std::string::npos) << lib.out;
  EXPECT_NE(lib.out.find("naoqi"), std::string::npos) << lib.out;
  EXPECT_EQ(LastLine(lib.out), "1");  // one live worker
}

}  // namespace
