// `glgrade run FILE... [--script S.json] [--out DIR] [--compiler auto|gcc|tcc] [--no-pool]
// [--no-sandbox]`.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>

#include "commands.h"
#include "common/read_file.h"
#include "pool_daemon.h"
#include "run/run.h"

namespace glgrade::cli {

namespace {

struct RunArgs {
  std::vector<std::string> files;
  std::string script_path, out_dir = "out", compiler = "auto";
  bool no_pool = false, no_sandbox = false;
};

int bad(const std::string& msg) {
  std::fprintf(stderr, "glgrade run: %s\n", msg.c_str());
  return kExitBadInput;
}

int run_program(const RunArgs& a) {
  run::Options o;
  o.files = a.files;
  o.out_dir = a.out_dir;
  o.compiler = build::compiler_from_string(a.compiler);  // one of CLI::IsMember's
  if (a.no_sandbox) o.policy.isolation = sandbox::Isolation::unsafe_none;
  const char* pool_env = std::getenv("GLGRADE_POOL");
  const bool use_pool = !a.no_pool && !(pool_env && std::string(pool_env) == "off");
  if (!a.script_path.empty()) {
    try {
      o.script = script::parse_text(read_file(a.script_path, script::kMaxScriptBytes));
      o.script_given = true;
    } catch (const FileError& e) {
      return bad(std::string("cannot read the script: ") + e.what());
    } catch (const std::invalid_argument& e) {
      return bad(a.script_path + ": " + e.what());
    }
  }
  if (o.policy.isolation == sandbox::Isolation::unsafe_none)
    std::fputs(
        "glgrade run: WARNING: --no-sandbox runs the program with your own rights, without any\n"
        "isolation. Use it only for your own code.\n",
        stderr);
  nlohmann::json j;
  bool pooled = false;
  try {
    if (use_pool) {
      if (std::optional<nlohmann::json> r = pool::run_in_daemon(o)) {
        j = std::move(*r);
        pooled = true;
      }
    }
    if (!pooled) {
      if (o.policy.isolation != sandbox::Isolation::unsafe_none)
        sandbox::start_availability_probe();  // beside the run; checked before results are kept
      j = run::run(o);
    }
  } catch (const run::InputError& e) {
    return bad(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glgrade run: internal error: %s\n", e.what());
    return kExitGraderFault;
  }
  if (!pooled && o.policy.isolation != sandbox::Isolation::unsafe_none)
    if (std::string missing = sandbox::check_available(); !missing.empty()) {
      std::fprintf(stderr,
                   "glgrade run: refusing to run untrusted code: the sandbox cannot be set up "
                   "here (%s).\nUse --no-sandbox only to check your own program.\n",
                   missing.c_str());
      return kExitGraderFault;
    }
  std::string path = o.out_dir + "/run.json";
  std::ofstream out(path);
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (!out) {
    std::fprintf(stderr, "glgrade run: cannot write %s\n", path.c_str());
    return kExitGraderFault;
  }
  std::fprintf(stderr, "glgrade run: %s, %s; %zu capture(s) in %s\n",
               j.value("verdict", "?").c_str(), j.value("outcome", "?").c_str(),
               j["captures"].size(), path.c_str());
  if (j.value("verdict", "") == "internal_error")
    std::fprintf(stderr, "glgrade run: %s\n", j.value("verdict_detail", "").c_str());
  if (j.value("verdict", "") == "compile_error")
    std::fputs(j["compile"].value("diagnostics", "").c_str(), stderr);
  // The next run finds warm runners (pool_daemon.h); this one has its results already.
  if (use_pool && !pooled) pool::spawn_daemon(o.policy.isolation);
  return j.value("verdict", "") == "internal_error" ? kExitGraderFault : kExitOk;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Compile and run a lab program (or render a .wrl scene) under an event script; writes "
      "DIR/NAME.png for each capture and DIR/run.json. Exit 0 when the run happened (whatever "
      "the program did), 2 for bad input, 3 for a fault of the grader.");
  sub->add_option("FILE", a->files,
                  "the submission: .c/.cpp sources, headers, .bmp/.rgb assets, or one .wrl")
      ->required();
  sub->add_option("--script", a->script_path, "the event script (docs/script.md)");
  sub->add_option("--out", a->out_dir, "folder for the captures and run.json")
      ->capture_default_str();
  sub->add_option("--compiler", a->compiler, "who compiles C: tcc when it can, or always gcc/tcc")
      ->check(CLI::IsMember({"auto", "gcc", "tcc"}))
      ->capture_default_str();
  sub->add_flag("--no-pool", a->no_pool, "run in this process; start no pool daemon");
  sub->add_flag("--no-sandbox", a->no_sandbox,
                "UNSAFE: no isolation, for checking your own program only");
  return {sub, [a] { return run_program(*a); }};
}

}  // namespace glgrade::cli
