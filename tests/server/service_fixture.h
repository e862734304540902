// What the service's tests share: a real service started in-process on a free loopback port
// (or as a child process, for the kill -9 tests), over SQLite or the tests' own PostgreSQL, an
// HTTP client that logs in, and the lab programs the tests hand in.
#pragma once

#include <httplib.h>
#include <sys/types.h>

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "service.h"

namespace glgrade::test {

using nlohmann::json;

// "sqlite" or "postgresql": a fresh database of that kind, as Config::db.
std::string fresh_db(const std::string& backend);
std::string temp_dir(const std::string& tag);
std::string source_path(const std::string& rel);  // a file of the source tree
std::string read_source(const std::string& rel);

inline const char* kAdminPassword = "admin-password-1";

struct Part {
  std::string name, content, filename, type = "application/octet-stream";
};

// An HTTP client of one service, with a token once logged in.
class Http {
 public:
  explicit Http(int port);
  void login(const std::string& user, const std::string& password);
  void set_token(const std::string& token) { token_ = token; }
  const std::string& token() const { return token_; }

  httplib::Result get(const std::string& path);
  httplib::Result del(const std::string& path);
  httplib::Result post_json(const std::string& path, const json& body);
  httplib::Result put_json(const std::string& path, const json& body);
  httplib::Result post_raw(const std::string& path, const std::string& body,
                           const std::string& type);
  httplib::Result post_parts(const std::string& path, const std::vector<Part>& parts);
  // GET whose body is JSON (asserts on the status).
  json get_json(const std::string& path, int want_status = 200);
  // Submits `files` (name, content) to lab02/app1; returns the answer (id, location...).
  httplib::Result submit(const std::vector<std::pair<std::string, std::string>>& files,
                         const std::string& assignment = "lab02/app1");
  // Polls the submission until graded or failed (at most `seconds`); returns its status.
  json wait_done(int64_t id, double seconds = 120);
  // Polls until `pred(status)` holds; returns the status.
  json wait_for(int64_t id, const std::function<bool(const json&)>& pred, double seconds = 120);

 private:
  httplib::Headers headers() const;
  std::unique_ptr<httplib::Client> c_;
  std::string token_;
};

// A service in this process.
class TestService {
 public:
  // `tweak` may change the configuration before start (workers, limits...).
  explicit TestService(const std::string& backend, int workers = 1,
                       const std::function<void(server::Config&)>& tweak = {});
  ~TestService();
  int port() const { return service_->port(); }
  server::Service& service() { return *service_; }
  server::Config& config() { return config_; }
  Http admin();  // logged in as the first admin
  // A new account (made through the API as the admin), enrolled in the course as `role`.
  Http user(const std::string& username, const std::string& role = "student",
            const std::string& course = "sgc");

 private:
  server::Config config_;
  std::unique_ptr<server::Service> service_;
};

// `glgrade-server ARGS...` as a child process; waits for its start-up line on stderr
// (`listening on http://HOST:PORT` or `taking jobs`), never for a fixed time.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& args);
  ~ChildProcess();  // SIGKILL if still running
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  void kill9();
  int terminate_and_wait();  // SIGTERM; the exit status
  std::string output();      // what it printed so far

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  int fd_ = -1;
  std::string out_;
};

std::string server_bin();

}  // namespace glgrade::test
