// evogait-evolve as a user runs it: a real process writing a real SQLite file, killed with
// SIGKILL at arbitrary moments and resumed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "process_util.h"

namespace {

std::string Evolve() { return BinDir() + "/evogait-evolve"; }

class TempFiles {
 public:
  TempFiles() : dir_(std::filesystem::temp_directory_path() / ("evogait-evolve-" + std::to_string(getpid()))) {
    std::filesystem::create_directories(dir_);
  }
  ~TempFiles() { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }

 private:
  std::filesystem::path dir_;
};

const char* kConfig = R"({"name": "kill-test", "algorithm": "ga", "population_size": 8, "generations": 4,
  "seed": 11, "ga": {"elitism": 1}, "initial": "stance", "trial": {"duration_s": 2, "settle_s": 0.5}})";

long long Count(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(h);
    return -1;
  }
  sqlite3_busy_timeout(h, 2000);
  sqlite3_stmt* s = nullptr;
  long long v = -1;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
    v = sqlite3_column_int64(s, 0);
  sqlite3_finalize(s);
  sqlite3_close(h);
  return v;
}

nlohmann::json LastLine(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto start = out.rfind('\n', end);
  return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1));
}

// Starts evogait-evolve in the background and SIGKILLs it once `at_least` evaluations are stored.
void RunAndKill(const std::string& args, const std::string& db, long long at_least) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + Evolve() + " " + args + " --quiet >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (Count(db, "SELECT COUNT(*) FROM evaluations") >= at_least) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

}  // namespace

// A run prints progress on stderr and a JSON summary as the last line of stdout.
TEST(EvolveCli, RunsAndSummarises) {
  TempFiles tmp;
  const auto cfg = tmp.Write("c.json", kConfig);
  const auto r = RunCommand(Evolve() + " --config " + cfg + " --db " + tmp.Path("a.sqlite") + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = LastLine(r.out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["evaluations"], 32);
  EXPECT_TRUE(j["best"]["genome"].is_object());
  EXPECT_NE(r.err.find("generation 4/4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("eval/s"), std::string::npos);
  EXPECT_EQ(Count(tmp.Path("a.sqlite"), "SELECT COUNT(*) FROM evaluations"), 32);
  // The stored best replays exactly with evogait-sim.
  const auto replay = RunCommand(BinDir() + "/evogait-sim evaluate --db " + tmp.Path("a.sqlite") +
                                 " --evaluation " + std::to_string(j["best"]["id"].get<long long>()));
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(nlohmann::json::parse(replay.out)["fitness"], j["best"]["fitness"]);
  EXPECT_EQ(nlohmann::json::parse(replay.out)["distance_m"], j["best"]["indicators"]["distance_m"]);
}

// A robust configuration that also sets what every condition replaces runs as given, with a note
// on stderr naming the setting.
TEST(EvolveCli, NotesSettingsThatRobustConditionsReplace) {
  TempFiles tmp;
  const auto cfg =
      tmp.Write("robust.json", R"({"name": "r", "algorithm": "random", "population_size": 2,
    "generations": 1, "seed": 3, "trial": {"duration_s": 0.5, "physics": {"foot_friction": 0.6}},
    "robust": {"conditions": 2}})");
  const auto r =
      RunCommand(Evolve() + " --config " + cfg + " --db " + tmp.Path("r.sqlite") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.err.find("note: trial.physics.foot_friction: every robust condition sets its own value"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(LastLine(r.out)["status"], "completed");
}

// Killed with SIGKILL twice mid-run and resumed, the experiment stores every evaluation once
// and ends with the same best genome and fitness as an uninterrupted run.
TEST(EvolveCli, ResumeAfterKillNineEqualsUninterrupted) {
  TempFiles tmp;
  const auto cfg = tmp.Write("c.json", kConfig);
  const auto ref = RunCommand(Evolve() + " --config " + cfg + " --db " + tmp.Path("ref.sqlite") + " --quiet");
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const auto db = tmp.Path("killed.sqlite");
  RunAndKill("--config " + cfg + " --db " + db + " --threads 2", db, 5);
  const long long after_first = Count(db, "SELECT COUNT(*) FROM evaluations");
  EXPECT_GE(after_first, 5);
  EXPECT_LT(after_first, 32);
  RunAndKill("--db " + db + " --resume 1 --threads 2", db, after_first + 7);
  const auto resumed = RunCommand(Evolve() + " --db " + db + " --resume 1 --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto a = LastLine(ref.out), b = LastLine(resumed.out);
  EXPECT_EQ(b["status"], "completed");
  EXPECT_EQ(a["best"]["genome"], b["best"]["genome"]);
  EXPECT_EQ(a["best"]["fitness"], b["best"]["fitness"]);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM evaluations"), 32);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM (SELECT DISTINCT generation, individual FROM evaluations)"), 32);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM generations"), 4);
}

// Bad invocations: clear one-line errors, exit code 2 as the README promises, nothing created
// for a bad config.
TEST(EvolveCli, BadInputIsRejected) {
  TempFiles tmp;
  const auto db = tmp.Path("x.sqlite");
  auto r = RunCommand(Evolve() + " --config " + tmp.Write("bad.json", R"({"algorithm": "ga", "ga": {"elitism": 99}})") + " --db " + db);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ga.elitism"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  r = RunCommand(Evolve() + " --config " + tmp.Write("m.json", "{\"name\": ") + " --db " + db);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(db)) << "a refused configuration left a database behind";
  r = RunCommand(Evolve() + " --db " + db + " --resume 77");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("experiment 77 does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM experiments"), 0);
  r = RunCommand(Evolve() + " --db " + db);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--config"), std::string::npos) << r.err;
  r = RunCommand(Evolve() + " --config /nonexistent/experiment.json --db " + db);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
  r = RunCommand(Evolve() + " --config " + tmp.Write("ok.json", R"({"name": "x"})") + " --db " + db + " --threads 0");
  EXPECT_EQ(r.exit_code, 2);
  r = RunCommand(Evolve() + " --db " + db + " --resume 1 --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(Count(db, "SELECT COUNT(*) FROM experiments"), 0);
}
