// Runs the project's binaries as real processes for tests: capture output and exit status.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string BinDir() {
  const char* d = std::getenv("EVOGAIT_BIN_DIR");
  return d ? d : std::string(EVOGAIT_SOURCE_DIR_FOR_TESTS) + "/build/bin";
}

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `command` through /bin/sh with stderr captured to a temporary file.
inline RunResult RunCommand(const std::string& command) {
  char err_path[] = "/tmp/evogait-stderr-XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd >= 0) close(fd);
  RunResult r;
  FILE* p = popen((command + " 2>" + err_path).c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = ReadAll(err_path);
  std::remove(err_path);
  return r;
}
