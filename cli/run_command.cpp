#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "pool_daemon.h"
#include "run/run.h"

namespace glgrade::cli {

namespace {
int bad(const std::string& msg) {
  std::fprintf(stderr, "glgrade run: %s\n", msg.c_str());
  return 2;
}
}  // namespace

int run_command(int argc, char** argv) {
  run::Options o;
  std::string script_path;
  const char* pool_env = std::getenv("GLGRADE_POOL");
  bool use_pool = !(pool_env && std::string(pool_env) == "off");
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--script" || a == "--out") {
      if (i + 1 >= argc) return bad(a + " needs a value");
      (a == "--script" ? script_path : o.out_dir) = argv[++i];
    } else if (a == "--compiler") {
      if (i + 1 >= argc) return bad(a + " needs a value");
      try {
        o.compiler = build::compiler_from_string(argv[++i]);
      } catch (const std::invalid_argument& e) {
        return bad(e.what());
      }
    } else if (a == "--no-pool") {
      use_pool = false;
    } else if (a == "--no-sandbox") {
      o.policy.isolation = sandbox::Isolation::unsafe_none;
    } else if (a.rfind("--", 0) == 0) {
      return bad("unknown option " + a);
    } else {
      o.files.push_back(a);
    }
  }
  if (o.files.empty()) return bad("no files given (usage: glgrade run FILE... [--script S.json])");
  if (!script_path.empty()) {
    std::ifstream in(script_path);
    if (!in) return bad("cannot read the script " + script_path);
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      o.script = script::parse_text(ss.str());
      o.script_given = true;
    } catch (const std::invalid_argument& e) {
      return bad(script_path + ": " + e.what());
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
    return 3;
  }
  if (!pooled && o.policy.isolation != sandbox::Isolation::unsafe_none)
    if (std::string missing = sandbox::check_available(); !missing.empty()) {
      std::fprintf(stderr,
                   "glgrade run: refusing to run untrusted code: the sandbox cannot be set up "
                   "here (%s).\nUse --no-sandbox only to check your own program.\n",
                   missing.c_str());
      return 3;
    }
  std::string path = o.out_dir + "/run.json";
  std::ofstream out(path);
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (!out) {
    std::fprintf(stderr, "glgrade run: cannot write %s\n", path.c_str());
    return 3;
  }
  std::fprintf(stderr, "glgrade run: %s, %s; %zu capture(s) in %s\n",
               j.value("verdict", "?").c_str(), j.value("outcome", "?").c_str(),
               j["captures"].size(), path.c_str());
  if (j.value("verdict", "") == "compile_error")
    std::fputs(j["compile"].value("diagnostics", "").c_str(), stderr);
  // The next run finds warm runners (pool_daemon.h); this one has its results already.
  if (use_pool && !pooled) pool::spawn_daemon(o.policy.isolation);
  return j.value("verdict", "") == "internal_error" ? 3 : 0;
}

}  // namespace glgrade::cli
