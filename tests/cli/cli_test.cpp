// `glgrade` as a user runs it: one parser for every subcommand (--help on each, --opt=value and
// --opt value alike, unknown options refused), and the exit status that says whose fault it is:
// 0 the run happened, 2 bad input (with the path and the reason), 3 the grader failed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPatrat = std::string(REFERENCE_LABS_DIR) + "/lab02/patrat.c";

struct Ran {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// One folder per test process: ctest -j runs this file's tests side by side, and a shared
// folder would be removed under a neighbour's feet. Removed when the process's tests end.
const fs::path& process_folder() {
  static const fs::path d =
      fs::path(::testing::TempDir()) / ("glgrade_cli." + std::to_string(getpid()));
  return d;
}

struct RemoveProcessFolder : ::testing::Environment {
  void TearDown() override { fs::remove_all(process_folder()); }
};
const auto* const kRemoveProcessFolder =
    ::testing::AddGlobalTestEnvironment(new RemoveProcessFolder);

fs::path scratch(const std::string& name) {
  fs::path d = process_folder() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs glgrade with `args`; no pool daemon is used or left behind.
Ran glgrade(const std::vector<std::string>& args) {
  const fs::path d = scratch("io");
  std::vector<std::string> all = {GLGRADE_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) env_s.push_back(*e);
  env_s.push_back("GLGRADE_POOL=off");
  env_s.push_back("GLGRADE_POOL_SOCKET=" + (d / "pool.sock").string());
  std::vector<char*> env;
  for (auto& e : env_s) env.push_back(e.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, (d / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, (d / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Ran r;
  pid_t pid;
  if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), env.data()) == 0) {
    int st = 0;
    if (waitpid(pid, &st, 0) == pid && WIFEXITED(st)) r.status = WEXITSTATUS(st);
  }
  posix_spawn_file_actions_destroy(&fa);
  r.out = slurp(d / "out");
  r.err = slurp(d / "err");
  return r;
}

TEST(CliHelp, EverySubcommandAnswersHelpWithItsOptions) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--help"}, "run"},
      {{"run", "--help"}, "--script"},
      {{"compare", "--help"}, "--settings"},
      {{"pool", "--help"}, "serve"},
      {{"pool", "serve", "--help"}, "--idle-seconds"},
  };
  for (const auto& [args, mention] : cases) {
    const Ran r = glgrade(args);
    EXPECT_EQ(r.status, 0) << args[0] << " " << args.back() << ": " << r.err;
    EXPECT_NE(r.out.find(mention), std::string::npos) << args.back() << ":\n" << r.out;
  }
}

TEST(CliUsage, NoSubcommandOrAnUnknownOneIsExitTwo) {
  EXPECT_EQ(glgrade({}).status, 2);
  const Ran r = glgrade({"grade-everything"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("grade-everything"), std::string::npos) << r.err;
}

// --settings=x worked and --script=x was "unknown option": one parser takes both forms.
TEST(CliUsage, EveryOptionTakesTheEqualsFormToo) {
  const fs::path d = scratch("equals");
  const std::string missing = (d / "missing.script.json").string();
  for (const std::string& form : {"--script=" + missing, std::string("--script")}) {
    std::vector<std::string> args = {"run", kPatrat, form};
    if (form == "--script") args.push_back(missing);
    args.insert(args.end(), {"--out", (d / "out").string(), "--no-sandbox"});
    const Ran r = glgrade(args);
    EXPECT_EQ(r.status, 2) << form << ": " << r.err;
    EXPECT_NE(r.err.find("missing.script.json: cannot open: No such file"), std::string::npos)
        << form << ": " << r.err;
  }
}

TEST(CliUsage, UnknownOptionsAndBadValuesAreRefusedByEverySubcommand) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"run", kPatrat, "--scirpt", "x.json"},
           {"run", kPatrat, "--compiler", "clang"},
           {"run"},
           {"compare", "a.png"},
           {"pool", "serve", "--idle-secnds", "5"},
           {"pool", "serve", "--idle-seconds", "soon"},
           {"pool", "serve", "--ready-fd", "3x"},
           {"pool", "serve", "--isolation", "chroot"},
           {"pool", "restart"},
       }) {
    const Ran r = glgrade(args);
    std::string line;
    for (const auto& a : args) line += a + " ";
    EXPECT_EQ(r.status, 2) << line << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << line;
  }
}

// An output folder that cannot be made is the caller's input: exit 2, naming it and why.
TEST(CliExit, OutFolderThatCannotBeMadeIsBadInputWithThePathAndTheReason) {
  const Ran r = glgrade({"run", kPatrat, "--out", "/proc/nope", "--no-sandbox"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("/proc/nope"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
}

TEST(CliExit, ScriptWithATooLongCaptureNameIsRefusedBeforeAnythingRuns) {
  const fs::path d = scratch("long_name");
  std::ofstream(d / "s.json") << json{{"steps", {{{"capture", std::string(300, 'a')}}}}}.dump();
  const Ran r = glgrade({"run", kPatrat, "--script", (d / "s.json").string(), "--out",
                         (d / "out").string(), "--no-sandbox"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("capture name"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 400u) << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "run.json"));
}

// What the host fails to do is a fault of the grader (exit 3, internal_error), never "ok".
TEST(CliExit, CaptureTheHostCannotWriteIsAnInternalErrorNotOk) {
  const fs::path d = scratch("unwritable_capture");
  fs::create_directories(d / "out" / "initial.png");  // a folder where the PNG must go
  const Ran r = glgrade({"run", kPatrat, "--out", (d / "out").string(), "--no-sandbox"});
  EXPECT_EQ(r.status, 3) << r.err;
  const json j = json::parse(slurp(d / "out" / "run.json"), nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.err;
  EXPECT_EQ(j["verdict"], "internal_error");
  EXPECT_NE(j["verdict_detail"].get<std::string>().find("initial.png"), std::string::npos)
      << j["verdict_detail"];
  EXPECT_NE(r.err.find("initial.png"), std::string::npos) << r.err;
}

}  // namespace
