// The gateway's Prometheus metrics (prometheus-cpp): requests answered by method, route and
// status code, counted as they are answered; experiments by status, stored evaluations and the
// farm's workers, read when scraped (each with one SQL COUNT(*), never by paging rows).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "evogait/store/store.h"
#include "farm.h"

namespace prometheus {
class Registry;
}

namespace evogait::gateway {

class Metrics {
 public:
  Metrics();
  ~Metrics();
  Metrics(const Metrics&) = delete;
  Metrics& operator=(const Metrics&) = delete;

  void CountRequest(const std::string& method, const std::string& route, int status);
  // The exposition text. `store` may be null (the database did not answer: evogait_database_up
  // 0 and no database gauges).
  std::string Scrape(const store::Store* store, const std::vector<WorkerInfo>& workers);

 private:
  struct Families;
  std::mutex mutex_;
  std::shared_ptr<prometheus::Registry> registry_;
  std::unique_ptr<Families> families_;
};

}  // namespace evogait::gateway
