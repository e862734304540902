#include "pool_daemon.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "protocol/channel.h"
#include "run/pool.h"

namespace glgrade::cli::pool {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr size_t kMaxMessage = 1 << 20;

// One framed JSON message (protocol/channel.h framing, no payload), bounded.
std::optional<json> read_message(int fd) {
  unsigned char le[4];
  size_t got = 0;
  while (got < 4) {
    ssize_t n = ::read(fd, le + got, 4 - got);
    if (n <= 0) return std::nullopt;
    got += static_cast<size_t>(n);
  }
  size_t len = le[0] | (le[1] << 8) | (le[2] << 16) | (static_cast<size_t>(le[3]) << 24);
  if (len > kMaxMessage) return std::nullopt;
  std::string s(len, '\0');
  for (size_t at = 0; at < len;) {
    ssize_t n = ::read(fd, s.data() + at, len - at);
    if (n <= 0) return std::nullopt;
    at += static_cast<size_t>(n);
  }
  json j = json::parse(s, nullptr, false);
  if (!j.is_object()) return std::nullopt;
  return j;
}

int connect_to(const std::string& path) {
  sockaddr_un a{};
  if (path.size() >= sizeof a.sun_path) return -1;
  a.sun_family = AF_UNIX;
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

std::string file_stamp(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return path + ":missing";
  return path + ":" + std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

std::string isolation_name(sandbox::Isolation i) {
  return i == sandbox::Isolation::sandboxed ? "sandboxed" : "none";
}

json options_json(const run::Options& o) {
  json files = json::array();
  for (const std::string& f : o.files) files.push_back(fs::absolute(f).string());
  return {{"files", files},
          {"script", script::to_json(o.script)},
          {"script_given", o.script_given},
          {"out_dir", fs::absolute(o.out_dir).string()},
          {"isolation", isolation_name(o.policy.isolation)},
          {"compiler", build::to_string(o.compiler)},
          {"run_cpu_seconds", o.limits.run.cpu_seconds}};
}

run::Options options_from_json(const json& j) {
  run::Options o;
  o.files = j.at("files").get<std::vector<std::string>>();
  o.script = script::parse(j.at("script"));
  o.script_given = j.value("script_given", false);
  o.out_dir = j.at("out_dir").get<std::string>();
  o.policy.isolation = j.value("isolation", "") == "none" ? sandbox::Isolation::unsafe_none
                                                          : sandbox::Isolation::sandboxed;
  o.compiler = build::compiler_from_string(j.value("compiler", "auto"));
  // Only ever lower than the daemon's own (a grade's scenario limit, grade/pipeline.h).
  const double cpu = j.value("run_cpu_seconds", o.limits.run.cpu_seconds);
  if (cpu > 0 && cpu < o.limits.run.cpu_seconds) o.limits.run.cpu_seconds = cpu;
  return o;
}

// The socket's folder: ours alone, or refused.
std::string ensure_private_dir(const std::string& dir) {
  ::mkdir(dir.c_str(), 0700);
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) return "cannot create " + dir;
  if (!S_ISDIR(st.st_mode) || st.st_uid != ::geteuid() || (st.st_mode & 077) != 0)
    return dir + " is not a private folder of this user";
  return "";
}

class Daemon {
 public:
  Daemon(std::string id, double idle_seconds) : id_(std::move(id)), idle_(idle_seconds) {}

  run::RunnerPool& pool_for(sandbox::Isolation iso) {
    std::lock_guard<std::mutex> lock(mu_);
    auto& p = pools_[static_cast<int>(iso)];
    if (!p) {
      sandbox::Policy policy;
      policy.isolation = iso;
      policy.slot = 100;  // its own slots, apart from in-process runs (slot 0)
      p = std::make_unique<run::RunnerPool>(run::Install::from_build(), policy,
                                            run::StepLimits().run, 1);
    }
    return *p;
  }

  void serve(int listen_fd) {
    auto last = std::chrono::steady_clock::now();
    while (!stop_) {
      pollfd p{listen_fd, POLLIN, 0};
      int n = ::poll(&p, 1, 200);
      if (n > 0) {
        int c = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
        if (c >= 0) {
          ++active_;
          std::thread([this, c] { handle(c); }).detach();
        }
        last = std::chrono::steady_clock::now();
      } else if (active_ == 0 &&
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() >
                     idle_) {
        break;
      }
    }
    while (active_ > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // replies finish
    std::lock_guard<std::mutex> lock(mu_);
    pools_.clear();  // kills the waiting runners and removes their folders
  }

 private:
  void handle(int c) {
    ucred cred{};
    socklen_t len = sizeof cred;
    if (::getsockopt(c, SOL_SOCKET, SO_PEERCRED, &cred, &len) != 0 || cred.uid != ::geteuid()) {
      ::close(c);
      --active_;
      return;
    }
    run::RunnerPool* refill = nullptr;
    if (std::optional<json> req = read_message(c)) {
      const std::string type = req->value("type", "");
      if (type == "status") {
        protocol::send(c, {{"type", "status"}, {"pid", ::getpid()}, {"identity", id_}});
      } else if (type == "stop" || (type == "run" && req->value("identity", "") != id_)) {
        protocol::send(c, {{"type", type == "stop" ? "stopping" : "stale"}});
        stop_ = true;
      } else if (type == "run") {
        try {
          run::Options o = options_from_json(req->at("options"));
          run::RunnerPool& pool = pool_for(o.policy.isolation);
          o.pool = &pool;
          refill = &pool;  // whatever happens to the run, its runner is gone
          json result = run::run(o);
          protocol::send(c, {{"type", "result"}, {"run", result}});
        } catch (const run::InputError& e) {
          protocol::send(c, {{"type", "input_error"}, {"message", e.what()}});
        } catch (const std::exception& e) {
          protocol::send(c, {{"type", "error"}, {"message", e.what()}});
        }
      }
    }
    ::close(c);
    if (refill) refill->refill_async();  // after the reply: off the run's critical path
    --active_;
  }

  const std::string id_;
  const double idle_;
  std::atomic<bool> stop_{false};
  std::atomic<int> active_{0};
  std::mutex mu_;
  std::map<int, std::unique_ptr<run::RunnerPool>> pools_;
};

struct ServeArgs {
  double idle_seconds = 600;
  int ready_fd = -1;
  std::string isolation = "sandboxed";
};

int serve(const ServeArgs& args) {
  const double idle = args.idle_seconds;
  const int ready_fd = args.ready_fd;
  const sandbox::Isolation first =
      args.isolation == "none" ? sandbox::Isolation::unsafe_none : sandbox::Isolation::sandboxed;
  ::signal(SIGPIPE, SIG_IGN);
  const std::string path = socket_path();
  if (std::string why = ensure_private_dir(fs::path(path).parent_path().string()); !why.empty()) {
    std::fprintf(stderr, "glgrade pool: %s\n", why.c_str());
    return 3;
  }
  // One daemon per socket: the lock is held for the daemon's life.
  int lock = ::open((path + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (lock < 0 || ::flock(lock, LOCK_EX | LOCK_NB) != 0) return 0;  // another one serves
  ::unlink(path.c_str());
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::chmod(path.c_str(), 0600) != 0 || ::listen(fd, 16) != 0) {
    std::fprintf(stderr, "glgrade pool: cannot listen on %s: %s\n", path.c_str(),
                 std::strerror(errno));
    return 3;
  }
  if (::chdir("/") != 0) return 3;
  Daemon d(identity(run::Install::from_build()), idle);
  d.pool_for(first).refill();
  if (ready_fd >= 0) {
    (void)!::write(ready_fd, "ready\n", 6);
    ::close(ready_fd);
  }
  d.serve(fd);
  ::unlink(path.c_str());
  ::close(fd);
  return 0;
}

int request(const char* type) {
  int fd = connect_to(socket_path());
  if (fd < 0) {
    std::printf("no glgrade pool is running on %s\n", socket_path().c_str());
    return 0;
  }
  protocol::send(fd, {{"type", type}});
  std::optional<json> r = read_message(fd);
  ::close(fd);
  std::printf("%s\n", r ? r->dump().c_str() : "{}");
  return r ? 0 : 3;
}

}  // namespace

std::string socket_path() {
  if (const char* p = std::getenv("GLGRADE_POOL_SOCKET"); p && *p) return p;
  if (const char* x = std::getenv("XDG_RUNTIME_DIR"); x && *x)
    return std::string(x) + "/glgrade/pool.sock";
  return "/tmp/glgrade-" + std::to_string(::geteuid()) + "/pool.sock";
}

std::string identity(const run::Install& in) {
  std::string id = file_stamp("/proc/self/exe");
  for (const char* f : {"/glgrade-runner", "/libglgrade_runtime.so", "/wrap.rsp"})
    id += "|" + file_stamp(in.runtime_dir + f);
  return id + "|" + in.include_dir + "|" + file_stamp(in.vrml_renderer);
}

std::optional<json> run_in_daemon(const run::Options& o) {
  int fd = connect_to(socket_path());
  if (fd < 0) return std::nullopt;
  ::signal(SIGPIPE, SIG_IGN);
  protocol::send(
      fd, {{"type", "run"}, {"identity", identity(o.install)}, {"options", options_json(o)}});
  std::optional<json> r = read_message(fd);
  ::close(fd);
  if (!r) return std::nullopt;
  const std::string type = r->value("type", "");
  if (type == "input_error") throw run::InputError(r->value("message", ""));
  if (type != "result" || !r->contains("run")) return std::nullopt;
  return (*r)["run"];
}

void spawn_daemon(sandbox::Isolation isolation) {
  pid_t pid = ::fork();
  if (pid != 0) {
    if (pid > 0) ::waitpid(pid, nullptr, 0);
    return;
  }
  ::setsid();
  if (::fork() != 0) _exit(0);
  int null = ::open("/dev/null", O_RDWR);
  ::dup2(null, 0);
  ::dup2(null, 1);
  ::dup2(null, 2);
  for (int fd = 3; fd < 1024; ++fd) ::close(fd);
  const std::string iso = isolation_name(isolation);
  const char* args[] = {"glgrade", "pool", "serve", "--isolation", iso.c_str(), nullptr};
  ::execv("/proc/self/exe", const_cast<char**>(args));
  _exit(127);
}

Command add_pool_command(CLI::App& app) {
  CLI::App* pool = app.add_subcommand(
      "pool", "The per-user daemon that keeps runners warm between runs (started by run)");
  pool->require_subcommand(1);
  auto a = std::make_shared<ServeArgs>();
  CLI::App* serve_cmd = pool->add_subcommand("serve", "Serve runs on the pool's socket");
  serve_cmd
      ->add_option("--idle-seconds", a->idle_seconds, "leave after this long without a request")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  serve_cmd->add_option("--isolation", a->isolation, "the isolation of the first runners it starts")
      ->check(CLI::IsMember({"sandboxed", "none"}))
      ->capture_default_str();
  serve_cmd->add_option("--ready-fd", a->ready_fd, "write \"ready\" to this descriptor when warm")
      ->check(CLI::NonNegativeNumber);
  CLI::App* stop = pool->add_subcommand("stop", "Ask the daemon to leave");
  pool->add_subcommand("status", "Print the daemon's pid and identity");
  return {pool, [=] {
            if (serve_cmd->parsed()) return serve(*a);
            return request(stop->parsed() ? "stop" : "status");
          }};
}

}  // namespace glgrade::cli::pool
