#include "metrics.h"

#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

namespace evogait::gateway {

struct Metrics::Families {
  prometheus::Family<prometheus::Counter>& requests;
  prometheus::Gauge& database_up;
  prometheus::Family<prometheus::Gauge>& experiments;
  prometheus::Gauge& evaluations;
  prometheus::Gauge& workers;
  prometheus::Gauge& capacity;
  prometheus::Gauge& busy;
};

Metrics::Metrics() : registry_(std::make_shared<prometheus::Registry>()) {
  auto& r = *registry_;
  auto gauge = [&r](const char* name, const char* help) -> prometheus::Gauge& {
    return prometheus::BuildGauge().Name(name).Help(help).Register(r).Add({});
  };
  auto& requests = prometheus::BuildCounter()
                       .Name("evogait_http_requests_total")
                       .Help("HTTP requests answered, by method, route and status code.")
                       .Register(r);
  auto& database_up =
      gauge("evogait_database_up", "Whether the experiment database answered this scrape.");
  auto& experiments = prometheus::BuildGauge()
                          .Name("evogait_experiments")
                          .Help("Experiments in the database, by status.")
                          .Register(r);
  auto& evaluations = gauge("evogait_evaluations_total", "Evaluations stored in the database.");
  auto& workers = gauge("evogait_workers", "Live simulator workers.");
  auto& capacity = gauge("evogait_worker_capacity", "Trials the live workers can run at once.");
  auto& busy = gauge("evogait_worker_busy", "Trials running on the live workers now.");
  families_.reset(
      new Families{requests, database_up, experiments, evaluations, workers, capacity, busy});
}

Metrics::~Metrics() = default;

void Metrics::CountRequest(const std::string& method, const std::string& route, int status) {
  std::lock_guard<std::mutex> lock(mutex_);
  families_->requests.Add({{"method", method}, {"route", route}, {"code", std::to_string(status)}})
      .Increment();
}

std::string Metrics::Scrape(const store::Store* store, const std::vector<WorkerInfo>& workers) {
  std::lock_guard<std::mutex> lock(mutex_);
  Families& f = *families_;
  f.database_up.Set(store ? 1 : 0);
  if (store) {
    const auto counts = store->CountExperimentsByStatus();
    for (store::ExperimentStatus s : store::kExperimentStatuses) {
      auto it = counts.find(s);
      f.experiments.Add({{"status", std::string(store::ToString(s))}})
          .Set(static_cast<double>(it == counts.end() ? 0 : it->second));
    }
    f.evaluations.Set(static_cast<double>(store->CountAllEvaluations()));
  }
  long long capacity = 0, busy = 0;
  for (const auto& w : workers) {
    capacity += w.capacity;
    busy += w.busy;
  }
  f.workers.Set(static_cast<double>(workers.size()));
  f.capacity.Set(static_cast<double>(capacity));
  f.busy.Set(static_cast<double>(busy));
  auto families = registry_->Collect();
  if (!store) {
    // No database figures at all rather than stale ones.
    std::erase_if(families, [](const prometheus::MetricFamily& m) {
      return m.name == "evogait_experiments" || m.name == "evogait_evaluations_total";
    });
  }
  return prometheus::TextSerializer().Serialize(families);
}

}  // namespace evogait::gateway
