#include "service.h"

#include <signal.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "auth.h"
#include "harness/grade/rubric.h"
#include "sandbox/sandbox.h"
#include "slow_clients.h"

namespace glgrade::server {
namespace fs = std::filesystem;

// Connections waiting for the accepting thread (the kernel caps it at net.core.somaxconn).
constexpr int kListenQueue = 1024;

Service::Service(Config config) : config_(std::move(config)) {}

Service::~Service() {
  stop();
}

void Service::bootstrap() {
  if (store_->count_users() == 0) {
    std::string pw = config_.admin_password;
    const bool made = pw.empty();
    if (made) pw = auth::new_password();
    if (std::string why = auth::check_password(pw); !why.empty())
      throw std::runtime_error("GLGRADE_ADMIN_PASSWORD: " + why);
    try {
      store_->create_user(config_.admin_user, "Administrator", "admin", auth::hash_password(pw));
      if (!config_.quiet)
        std::fprintf(stderr, "glgrade serve: first start: made the account \"%s\" (admin)%s%s\n",
                     config_.admin_user.c_str(), made ? " with the password " : "",
                     made ? pw.c_str() : " with the password of GLGRADE_ADMIN_PASSWORD");
    } catch (const DbConflict&) {
      // another server made it at the same moment
    }
  }
  if (!config_.course.empty()) {
    store_->create_course(config_.course, config_.course_title);
    catalog_->install_builtin(config_.course);
    if (auto admin = store_->user_by_name(config_.admin_user))
      store_->add_member(config_.course, admin->id, "instructor");
  }
}

void Service::install_routes() {
  http_ = std::make_unique<httplib::Server>();
  const int threads = config_.http_threads;
  http_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  // A slow client holds one thread for at most these (and the watchdog for headers).
  http_->set_read_timeout(5, 0);
  http_->set_write_timeout(5, 0);
  // A kept-alive connection holds its thread: a page that polls every 2 s (a queued
  // submission) gives it back between polls, and one polling faster (a running one) after 20
  // requests, so the pages of a whole class take turns instead of the first comers keeping
  // every thread.
  http_->set_keep_alive_timeout(1);
  http_->set_keep_alive_max_count(20);
  // An answer is written as headers then body: with Nagle's algorithm the body waits for the
  // client's delayed ACK, 40 ms on every JSON answer and every file of the pages.
  http_->set_tcp_nodelay(true);
  // The largest request: a whole submission and its multipart framing.
  http_->set_payload_max_length(config_.uploads.max_total_bytes + (256 << 10));
  http_->set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    std::string msg = "no such page";
    if (res.status == 413)
      msg = "the request is too large";
    else if (res.status == 414)
      msg = "the address is too long";
    else if (res.status == 400)
      msg = "the request could not be read";
    else if (res.status != 404)
      msg = "error";
    if (res.status == 404 && req.path.rfind("/api/", 0) == 0)
      msg = "no such endpoint: " + req.method + " " + req.path.substr(0, 100);
    send_error(res, ApiError{res.status, msg});
  });
  http_->set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        send_error(res, ApiError{500, "internal error (the grader's fault, not yours)"});
      });
  http_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response&) {
    if (guard_) guard_->request_started(req.remote_addr, req.remote_port);
    return httplib::Server::HandlerResponse::Unhandled;
  });
  http_->set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    if (guard_) guard_->answered(req.remote_addr, req.remote_port);
    metrics_.count_http(res.status);
    if (res.status >= 500)
      std::fprintf(stderr, "glgrade serve: %s %s -> %d\n", req.method.c_str(),
                   req.path.substr(0, 100).c_str(), res.status);
  });
  http_->Get("/healthz", [this](const httplib::Request&, httplib::Response& res) {
    try {
      const auto q = store_->jobs_by_state();
      send_json(res, 200,
                {{"ok", true},
                 {"db", store_->db().name()},
                 {"workers", workers_ ? workers_->count() : 0},
                 {"queue", q.at("available") + q.at("running")}});
    } catch (const std::exception& e) {
      send_json(res, 503, {{"ok", false}, {"db", store_->db().name()}, {"error", e.what()}});
    }
  });
  http_->Get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
    try {
      res.set_content(metrics_.render(*store_), "text/plain; version=0.0.4");
    } catch (const std::exception& e) {
      send_error(res, ApiError{503, std::string("the database does not answer: ") + e.what()});
    }
  });
  api_ = std::make_unique<Api>(config_, *store_, *catalog_, metrics_, [this] {
    if (workers_) workers_->wake();
  });
  api_->install(*http_);
  std::string web = config_.web_dir.empty() ? GLGRADE_SOURCE_WEB : config_.web_dir;
  std::error_code ec;
  if (fs::is_directory(web, ec)) http_->set_mount_point("/", web);
}

void Service::start() {
  auth::init();
  fs::create_directories(config_.data_dir);
  store_ = open_store(config_.db, config_.data_dir, config_.serve_api ? 12 : 2);
  catalog_ = std::make_unique<Catalog>(
      *store_, config_.rubrics_dir.empty() ? grade::default_rubrics_dir() : config_.rubrics_dir,
      config_.data_dir);
  bootstrap();
  // Work folders of a process that was killed are of no use to anyone.
  std::error_code ec;
  fs::remove_all(config_.data_dir + "/work", ec);
  if (config_.workers > 0) {
    if (!config_.no_sandbox) {
      if (std::string missing = sandbox::check_available(); !missing.empty())
        throw std::runtime_error("refusing to grade: the sandbox cannot be set up here (" +
                                 missing + "); --no-sandbox only for your own programs");
    }
    workers_ = std::make_unique<Workers>(config_, *store_, *catalog_, metrics_);
    workers_->start();
  }
  if (!config_.serve_api) {
    if (!config_.quiet)
      std::fprintf(stderr, "glgrade worker: %d worker(s) taking jobs from %s\n", config_.workers,
                   store_->db().name());
    return;
  }
  install_routes();
  // cpp-httplib (Debian builds it as a library) listens with a queue of 5 connections: in a
  // deadline burst, while the cores graded, the kernel dropped connection attempts and each such
  // client waited a second for its SYN to be sent again. listen() again on the same socket
  // lengthens the queue (Linux keeps the socket listening and takes the new length).
  int listening = -1;
  http_->set_socket_options([&listening](socket_t sock) {
    httplib::default_socket_options(sock);
    listening = sock;
  });
  if (config_.port == 0) {
    port_ = http_->bind_to_any_port(config_.host.c_str());
  } else {
    port_ = http_->bind_to_port(config_.host.c_str(), config_.port) ? config_.port : -1;
  }
  if (port_ <= 0)
    throw std::runtime_error("cannot listen on " + config_.host + ":" +
                             std::to_string(config_.port));
  http_->set_socket_options(httplib::default_socket_options);  // `listening` goes with start()
  if (listening >= 0 && ::listen(listening, kListenQueue) != 0)
    throw std::runtime_error(std::string("cannot lengthen the listen queue: ") +
                             std::strerror(errno));
  guard_ = std::make_unique<SlowClientGuard>(port_, config_.header_timeout_seconds, 60);
  api_->set_guard(guard_.get());
  listener_ = std::thread([this] { http_->listen_after_bind(); });
  if (!config_.quiet)
    std::fprintf(stderr,
                 "glgrade serve: listening on http://%s:%d (%s, %d worker(s), data in %s)\n",
                 config_.host.c_str(), port_, store_->db().name(), config_.workers,
                 config_.data_dir.c_str());
}

void Service::stop() {
  if (stopped_ || !store_) return;
  stopped_ = true;
  if (http_) http_->stop();
  if (listener_.joinable()) listener_.join();
  if (api_) api_->set_guard(nullptr);
  guard_.reset();
  if (workers_) workers_->stop();
  workers_.reset();
}

int run_until_signal(const Config& config) {
  // SIGTERM and SIGINT are waited for by a thread of their own (sigwait), never handled inside
  // a request; SIGPIPE (a client gone mid-answer) is ignored.
  ::signal(SIGPIPE, SIG_IGN);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);  // threads started from here inherit the mask
  Service service(config);
  try {
    service.start();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glgrade %s: %s\n", config.serve_api ? "serve" : "worker", e.what());
    return 3;
  }
  int sig = 0;
  sigwait(&set, &sig);
  std::fprintf(stderr, "glgrade: %s: stopping (jobs in hand finish or go back to the queue)\n",
               sig == SIGTERM ? "SIGTERM" : "SIGINT");
  // Stop within 10 s whatever a run in hand does: past the workers' grace their jobs are given
  // back, and a run still going is ended with the process (its box dies with its parent).
  std::thread watchdog([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(9500));
    std::fprintf(stderr, "glgrade: stopped with a run still going; its job is back in the queue\n");
    std::_Exit(0);
  });
  watchdog.detach();
  service.stop();
  std::fprintf(stderr, "glgrade: stopped\n");
  return 0;
}

}  // namespace glgrade::server
