// The gateway's HTTP/JSON API over the experiment database (routes under /api/v1, reference in
// docs/reference/api.md, machine-readable at GET /api/v1/openapi.json). Experiments are submitted,
// listed, inspected and cancelled through the database, which the evolution service polls;
// single evaluations run on the simulator farm.
//
// The server runs on its own thread pool (GatewayOptions::threads). Each request borrows a
// database connection from a pool (a store::Store is one SQLite connection and is never shared
// by two threads at once).
// Every error response is {"error": "<message naming the problem>"} with a 4xx/5xx status.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "farm.h"

namespace evogait::gateway {

struct GatewayOptions {
  std::string db_path;
  std::string model_path;  // the robot URDF, for the joint limits of exports; empty: no exports
  std::string bind_address = "127.0.0.1";
  int port = 8080;           // 0 = an ephemeral port chosen at Start()
  std::string bearer_token;  // empty = no authentication on POST and DELETE routes
  // The dashboard's files (web/, built into build/web), served at "/"; empty or missing: the
  // dashboard answers 404 with how to build it.
  std::string web_dir;
  std::size_t max_body_bytes = 1 << 20;
  // How long a request waits for another writer's lock on the database (the evolution service
  // commits each evaluation on its own) before it answers 503 with Retry-After.
  double db_busy_timeout_s = 5;
  // Simulations run on demand at once (POST /evaluations, crosschecks, GET .../trajectory of an
  // evaluation not yet replayed); one more is refused with 429 and Retry-After.
  int max_on_demand_simulations = 8;
  // Connections: each one being read holds a thread; a silent or slow client is dropped after
  // the read timeout, an idle keep-alive connection after its timeout.
  int threads = 256;
  double read_timeout_s = 5;
  double write_timeout_s = 5;
  double keep_alive_timeout_s = 2;
};

class Gateway {
 public:
  Gateway(GatewayOptions options, Farm& farm);
  ~Gateway();  // stops the server
  Gateway(const Gateway&) = delete;
  Gateway& operator=(const Gateway&) = delete;

  // Binds and starts serving on a background thread; returns once the socket is listening.
  // Throws Error(kInternal) when the address cannot be bound (e.g. the port is in use),
  // Error(kInvalidArgument) for a port outside [0, 65535] or a zero body limit, and
  // Error(kFailedPrecondition) when called a second time.
  void Start();
  // The port actually bound (the ephemeral one when options.port was 0); 0 before Start().
  int port() const;
  // Stops accepting, finishes the requests in progress and joins the server thread. Idempotent.
  void Stop();
  // The router's table: (method, path template as in the OpenAPI document, e.g.
  // "/api/v1/experiments/{id}") of every API route.
  std::vector<std::pair<std::string, std::string>> Routes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evogait::gateway
