// `glgrade pool`: the daemon behind `glgrade run` keeps a runner warm; a pooled run must give
// what an in-process run gives, and the daemon must be reachable by its user only.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

extern char** environ;

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

pid_t spawn(std::vector<std::string> args, int ready_fd = -1) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (ready_fd >= 0) posix_spawn_file_actions_adddup2(&fa, ready_fd, 3);
  pid_t pid = -1;
  posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in, nullptr, false);
}

class PoolDaemonTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("glgrade_pool_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sock");
    fs::permissions(dir_ / "sock", fs::perms::owner_all);
    socket_ = (dir_ / "sock" / "pool.sock").string();
    setenv("GLGRADE_POOL_SOCKET", socket_.c_str(), 1);
    int p[2];
    ASSERT_EQ(pipe(p), 0);
    daemon_ = spawn({GLGRADE_BIN, "pool", "serve", "--isolation", "none", "--idle-seconds", "120",
                     "--ready-fd", "3"},
                    p[1]);
    close(p[1]);
    char buf[16] = {};
    // Readiness: the daemon writes "ready" once it listens and its first runner is warm.
    ASSERT_GT(read(p[0], buf, sizeof buf - 1), 0);
    close(p[0]);
    ASSERT_STREQ(buf, "ready\n");
  }
  void TearDown() override {
    if (daemon_ > 0) {
      spawn({GLGRADE_BIN, "pool", "stop"});
      EXPECT_EQ(wait_for(daemon_), 0);
    }
    unsetenv("GLGRADE_POOL_SOCKET");
    fs::remove_all(dir_);
  }
  json run(const std::string& out, bool pool) {
    const std::string lab = std::string(REFERENCE_LABS_DIR) + "/lab02/";
    std::vector<std::string> a = {GLGRADE_BIN,
                                  "run",
                                  lab + "patrat.c",
                                  "--script",
                                  lab + "patrat.script.json",
                                  "--out",
                                  (dir_ / out).string(),
                                  "--no-sandbox"};
    if (!pool) a.push_back("--no-pool");
    EXPECT_EQ(wait_for(spawn(a)), 0);
    return read_json(dir_ / out / "run.json");
  }
  fs::path dir_;
  std::string socket_;
  pid_t daemon_ = -1;
};

TEST_F(PoolDaemonTest, PooledRunGivesTheSameFramesAsAnInProcessRun) {
  json pooled = run("pooled", true);
  json alone = run("alone", false);
  ASSERT_TRUE(pooled.is_object() && alone.is_object());
  EXPECT_EQ(pooled.value("runner", ""), "pooled") << pooled.dump(1);
  EXPECT_EQ(alone.value("runner", ""), "started");
  EXPECT_EQ(pooled["verdict"], "ok");
  ASSERT_EQ(pooled["captures"].size(), alone["captures"].size());
  for (size_t i = 0; i < alone["captures"].size(); ++i) {
    EXPECT_EQ(pooled["captures"][i]["sha256"], alone["captures"][i]["sha256"]) << i;
    EXPECT_TRUE(fs::exists(dir_ / "pooled" / pooled["captures"][i]["file"].get<std::string>()));
  }
  // The pool is refilled after each reply: a later run is pooled too.
  json again = run("again", true);
  EXPECT_EQ(again["captures"][0]["sha256"], alone["captures"][0]["sha256"]);
}

TEST_F(PoolDaemonTest, BadInputIsReportedByTheCommandAsBadInput) {
  std::vector<std::string> a = {
      GLGRADE_BIN,           "run",         (dir_ / "missing.c").string(), "--out",
      (dir_ / "x").string(), "--no-sandbox"};
  EXPECT_EQ(wait_for(spawn(a)), 2);
}

TEST_F(PoolDaemonTest, AnotherUserCannotReachTheSocket) {
  pid_t pid = fork();
  if (pid == 0) {
    if (setresgid(65534, 65534, 65534) != 0 || setresuid(65534, 65534, 65534) != 0) _exit(2);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", socket_.c_str());
    int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    _exit(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 ? 1 : 0);
  }
  EXPECT_EQ(wait_for(pid), 0) << "uid 65534 connected to the daemon's socket";
}

}  // namespace
