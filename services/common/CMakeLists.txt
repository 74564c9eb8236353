# What the service and tool executables share: the run loop with signals and exit codes
# (run_app.h), the command line and logging (cli.h).
add_library(evogait_service
  src/cli.cpp
)
target_include_directories(evogait_service PUBLIC include)
target_link_libraries(evogait_service PUBLIC evogait_common CLI11::CLI11 spdlog::spdlog)
evogait_target_defaults(evogait_service)
