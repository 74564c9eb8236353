// Worker names with a meaning of their own in the evaluations table's `worker` column.
#pragma once

namespace evogait {

// An evaluation copied from an earlier identical one instead of simulated (an elite, a
// duplicate; libs/experiment/runner.h). No simulator may take this id: its trials would be
// taken for copies.
inline constexpr const char* kCachedWorker = "cache";

}  // namespace evogait
