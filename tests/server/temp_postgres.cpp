#include "temp_postgres.h"

#include <glob.h>
#include <pwd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace glgrade::test {
namespace fs = std::filesystem;

namespace {

std::string find_bin() {
  glob_t g{};
  std::string found;
  if (::glob("/usr/lib/postgresql/*/bin/initdb", 0, nullptr, &g) == 0 && g.gl_pathc > 0)
    found = fs::path(g.gl_pathv[g.gl_pathc - 1]).parent_path().string();
  globfree(&g);
  if (found.empty())
    throw std::runtime_error("PostgreSQL's initdb is not installed (Debian: postgresql)");
  return found;
}

// Runs argv as `user` (when we are root) and waits; true on exit status 0.
bool run_as(const std::string& user, std::vector<std::string> argv, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0) {
      const passwd* pw = ::getpwnam(user.c_str());
      if (!pw || ::setgid(pw->pw_gid) != 0 || ::setuid(pw->pw_uid) != 0) _exit(126);
    }
    if (!log.empty()) {
      std::FILE* f = std::freopen(log.c_str(), "a", stdout);
      (void)f;
      ::dup2(1, 2);
    }
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    _exit(127);
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) && WEXITSTATUS(st) == 0;
}

}  // namespace

TempPostgres& TempPostgres::get() {
  static TempPostgres pg;
  return pg;
}

TempPostgres::TempPostgres() {
  bin_ = find_bin();
  user_ = ::geteuid() == 0 ? "nobody" : "";
  char tmpl[] = "/tmp/glgrade-pg-XXXXXX";
  if (!::mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  dir_ = tmpl;
  if (!user_.empty()) {
    const passwd* pw = ::getpwnam(user_.c_str());
    if (!pw) throw std::runtime_error("no user nobody to run PostgreSQL as");
    if (::chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0)
      throw std::runtime_error("chown failed");
  }
  port_ = 20000 + static_cast<int>(::getpid() % 20000);
  const std::string log = dir_ + "/log";
  if (!run_as(user_,
              {bin_ + "/initdb", "-D", dir_ + "/data", "-A", "trust", "-U", "glgrade", "--no-sync",
               "-E", "UTF8", "--locale=C"},
              log))
    throw std::runtime_error("initdb failed: see " + log);
  // fsync off: a test cluster need not survive a power cut, and it makes the tests quick.
  if (!run_as(user_,
              {bin_ + "/pg_ctl", "-D", dir_ + "/data", "-l", log, "-w", "-t", "60", "-o",
               "-c listen_addresses='' -c unix_socket_directories=" + dir_ + " -p " +
                   std::to_string(port_) + " -c fsync=off -c max_connections=200",
               "start"},
              ""))
    throw std::runtime_error("pg_ctl start failed: see " + log);
}

TempPostgres::~TempPostgres() {
  run_as(user_, {bin_ + "/pg_ctl", "-D", dir_ + "/data", "-m", "immediate", "-w", "stop"}, "");
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::string TempPostgres::fresh_database() {
  const std::string name = "t" + std::to_string(::getpid()) + "_" + std::to_string(next_++);
  if (!run_as(user_,
              {bin_ + "/createdb", "-h", dir_, "-p", std::to_string(port_), "-U", "glgrade", name},
              dir_ + "/log"))
    throw std::runtime_error("createdb failed");
  return "postgresql://glgrade@/" + name + "?host=" + dir_ + "&port=" + std::to_string(port_);
}

}  // namespace glgrade::test
