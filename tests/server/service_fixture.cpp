#include "service_fixture.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <thread>

#include "common/read_file.h"
#include "temp_postgres.h"

namespace glgrade::test {
namespace fs = std::filesystem;

std::string fresh_db(const std::string& backend) {
  if (backend == "postgresql") return TempPostgres::get().fresh_database();
  return "";
}

std::string temp_dir(const std::string& tag) {
  std::string t = (fs::temp_directory_path() / ("glgrade-" + tag + "-XXXXXX")).string();
  if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp");
  return t;
}

std::string source_path(const std::string& rel) {
  return std::string(GLGRADE_SOURCE_DIR) + "/" + rel;
}

std::string read_source(const std::string& rel) {
  return glgrade::read_file(source_path(rel), 4u << 20);  // a lab program or a rubric
}

std::string server_bin() {
  return GLGRADE_SERVER_BIN;
}

// ---- Http -----------------------------------------------------------------------------------

Http::Http(int port) : c_(std::make_unique<httplib::Client>("127.0.0.1", port)) {
  c_->set_connection_timeout(5);
  c_->set_read_timeout(60);
  c_->set_write_timeout(30);
}

httplib::Headers Http::headers() const {
  if (token_.empty()) return {};
  return {{"Authorization", "Bearer " + token_}};
}

void Http::login(const std::string& user, const std::string& password) {
  auto r = c_->Post("/api/v1/login", headers(),
                    json{{"username", user}, {"password", password}}.dump(), "application/json");
  if (!r || r->status != 200)
    throw std::runtime_error("log-in of " + user + " failed: " + (r ? r->body : "no answer"));
  token_ = json::parse(r->body)["token"];
}

httplib::Result Http::get(const std::string& path) {
  return c_->Get(path.c_str(), headers());
}
httplib::Result Http::del(const std::string& path) {
  return c_->Delete(path.c_str(), headers());
}

httplib::Result Http::post_json(const std::string& path, const json& body) {
  return c_->Post(path.c_str(), headers(), body.dump(), "application/json");
}

httplib::Result Http::put_json(const std::string& path, const json& body) {
  return c_->Put(path.c_str(), headers(), body.dump(), "application/json");
}

httplib::Result Http::post_raw(const std::string& path, const std::string& body,
                               const std::string& type) {
  return c_->Post(path.c_str(), headers(), body, type.c_str());
}

httplib::Result Http::post_parts(const std::string& path, const std::vector<Part>& parts) {
  httplib::MultipartFormDataItems items;
  for (const Part& p : parts) items.push_back({p.name, p.content, p.filename, p.type});
  return c_->Post(path.c_str(), headers(), items);
}

json Http::get_json(const std::string& path, int want) {
  auto r = get(path);
  if (!r) throw std::runtime_error("no answer to GET " + path);
  EXPECT_EQ(r->status, want) << path << ": " << r->body;
  return json::parse(r->body);
}

httplib::Result Http::submit(const std::vector<std::pair<std::string, std::string>>& files,
                             const std::string& assignment) {
  std::vector<Part> parts{{"assignment", assignment, "", "text/plain"}};
  for (const auto& [name, content] : files) parts.push_back({"files", content, name});
  return post_parts("/api/v1/submissions", parts);
}

json Http::wait_for(int64_t id, const std::function<bool(const json&)>& pred, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  json s;
  while (std::chrono::steady_clock::now() < until) {
    auto r = get("/api/v1/submissions/" + std::to_string(id));
    if (r && r->status == 200) {
      s = json::parse(r->body);
      if (pred(s)) return s;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  throw std::runtime_error("submission " + std::to_string(id) + " did not get there: " + s.dump());
}

json Http::wait_done(int64_t id, double seconds) {
  return wait_for(
      id, [](const json& s) { return s["status"] == "graded" || s["status"] == "failed"; },
      seconds);
}

// ---- TestService ----------------------------------------------------------------------------

TestService::TestService(const std::string& backend, int workers,
                         const std::function<void(server::Config&)>& tweak) {
  config_.port = 0;
  config_.data_dir = temp_dir("srv");
  config_.db = fresh_db(backend);
  config_.workers = workers;
  config_.quiet = true;
  config_.admin_password = kAdminPassword;
  config_.lease_seconds = 3;
  config_.submit_burst = 1000;
  config_.submit_every_seconds = 0.001;
  config_.requests_per_second = 10000;
  config_.request_burst = 10000;
  const std::string own_data = config_.data_dir;
  if (tweak) tweak(config_);
  if (config_.data_dir != own_data) {  // the test brought its own (and removes it)
    std::error_code ec;
    fs::remove_all(own_data, ec);
  }
  service_ = std::make_unique<server::Service>(config_);
  service_->start();
}

TestService::~TestService() {
  service_->stop();
  service_.reset();
  std::error_code ec;
  fs::remove_all(config_.data_dir, ec);
}

Http TestService::admin() {
  Http h(port());
  h.login("admin", kAdminPassword);
  return h;
}

Http TestService::user(const std::string& username, const std::string& role,
                       const std::string& course) {
  Http a = admin();
  const std::string pw = "password-of-" + username;
  auto r = a.post_json("/api/v1/users", {{"username", username},
                                         {"display_name", "Name " + username},
                                         {"role", role == "admin" ? "admin" : role},
                                         {"password", pw}});
  if (!r || r->status != 201)
    throw std::runtime_error("cannot make " + username + ": " + (r ? r->body : ""));
  if (!course.empty() && role != "admin") {
    r = a.post_json("/api/v1/courses/" + course + "/members",
                    {{"username", username}, {"role", role}});
    if (!r || r->status != 200) throw std::runtime_error("cannot enrol " + username);
  }
  Http h(port());
  h.login(username, pw);
  return h;
}

// ---- ChildProcess ---------------------------------------------------------------------------

ChildProcess::ChildProcess(const std::vector<std::string>& args) {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw std::runtime_error("pipe");
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(p[1], 2);
    ::dup2(p[1], 1);
    std::vector<std::string> a = {server_bin()};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::setenv("GLGRADE_ADMIN_PASSWORD", kAdminPassword, 1);
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  ::close(p[1]);
  fd_ = p[0];
  static const std::regex listening(R"(listening on http://[0-9.]+:([0-9]+))");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, 200) > 0) {
      char buf[4096];
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      out_.append(buf, n);
      std::smatch m;
      if (std::regex_search(out_, m, listening)) {
        port_ = std::stoi(m[1]);
        return;
      }
      if (out_.find("taking jobs") != std::string::npos) return;
    }
  }
  throw std::runtime_error("glgrade-server did not start: " + out_);
}

std::string ChildProcess::output() {
  char buf[4096];
  for (;;) {
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, 0) <= 0) break;
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n <= 0) break;
    out_.append(buf, n);
  }
  return out_;
}

void ChildProcess::kill9() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int st;
  ::waitpid(pid_, &st, 0);
  pid_ = -1;
}

int ChildProcess::terminate_and_wait() {
  ::kill(pid_, SIGTERM);
  int st = 0;
  ::waitpid(pid_, &st, 0);
  pid_ = -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

ChildProcess::~ChildProcess() {
  kill9();
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace glgrade::test
