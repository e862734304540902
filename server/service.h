// The whole service in one object: the store, the rubrics, the HTTP API and the workers. main()
// and the tests start it the same way: Service s(config); s.start() returns once it listens (or
// throws why it cannot); s.stop() shuts it down as SIGTERM does.
#pragma once

#include <httplib.h>

#include <memory>
#include <string>
#include <thread>

#include "api.h"
#include "catalog.h"
#include "config.h"
#include "metrics.h"
#include "store.h"
#include "worker.h"

namespace glgrade::server {

class SlowClientGuard;  // slow_clients.h

class Service {
 public:
  explicit Service(Config config);
  ~Service();

  // Opens the store (made on first start: the course with its assignments, a first admin,
  // whose password start() prints unless given), starts the workers and, for `serve`, listens.
  void start();
  int port() const { return port_; }
  // Stops taking requests, lets the workers finish or give back their jobs, closes the store.
  void stop();
  Store& store() { return *store_; }
  const Config& config() const { return config_; }

 private:
  void bootstrap();
  void install_routes();

  Config config_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<Catalog> catalog_;
  Metrics metrics_;
  std::unique_ptr<Workers> workers_;
  std::unique_ptr<Api> api_;
  std::unique_ptr<httplib::Server> http_;
  std::unique_ptr<SlowClientGuard> guard_;
  std::thread listener_;
  int port_ = 0;
  bool stopped_ = false;
};

// `glgrade serve` / `glgrade worker`: starts a service and runs it until SIGTERM or SIGINT.
int run_until_signal(const Config& config);

}  // namespace glgrade::server
