// The shell every long-running service main shares: build the App, stop it on SIGINT/SIGTERM,
// run it, and map errors to a one-line log message and the exit code of error.h's table (2 for
// invalid input). No exception leaves main.
#pragma once

#include <atomic>
#include <csignal>
#include <exception>
#include <functional>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "evogait/common/error.h"

namespace evogait::service {

namespace detail {
inline std::atomic<void (*)()> g_stop{nullptr};
inline void OnSignal(int) {
  if (auto stop = g_stop.load()) stop();
}
}  // namespace detail

// App needs Run() (blocking until stopped) and Stop() (callable from a signal handler: it may
// only set flags and notify).
template <typename App>
int RunApp(const std::string& name, const std::function<std::unique_ptr<App>()>& make) {
  static App* running = nullptr;
  try {
    std::unique_ptr<App> app = make();
    running = app.get();
    detail::g_stop = [] {
      if (running) running->Stop();
    };
    std::signal(SIGINT, detail::OnSignal);
    std::signal(SIGTERM, detail::OnSignal);
    app->Run();
    detail::g_stop = nullptr;
    running = nullptr;
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return ExitCode(e.code());
  } catch (const std::exception& e) {
    spdlog::error("{}: unexpected error: {}", name, e.what());
    return 1;
  }
}

}  // namespace evogait::service
