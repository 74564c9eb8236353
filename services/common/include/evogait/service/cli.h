// What every evogait program's main shares besides RunApp: the command line (CLI11) with a
// --log-level flag, exit codes that follow error.h's table (2 for bad usage), and logging
// through spdlog (levels and timestamps on stderr).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace evogait::service {

// Adds --log-level (trace, debug, info, warn, error, off; default info) to `app`.
void AddLogLevelOption(CLI::App& app, std::string& level);

// Parses the command line. Returns nullopt when the program should go on, or the exit code to
// return now: 0 after --help, 2 for bad usage (the message on stderr).
std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv);

// Sends the default spdlog logger to stderr as "<time> <level> <program>: <message>" at
// `level`. Throws Error(kInvalidArgument) for an unknown level.
void SetupLogging(std::string_view program, std::string_view level);

}  // namespace evogait::service
