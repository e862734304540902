#include "report.h"

#include <chrono>

#include "image_file.h"
#include "sandbox/verdict.h"

namespace glgrade::run {
using nlohmann::json;

namespace {

std::string outcome_of(const sandbox::Result& r, const Results& res) {
  if (res.stuck || r.verdict == sandbox::Verdict::time_limit) return "timed_out";
  if (r.signal) return "crashed";
  if (res.script_done) return "finished";
  return "exited";
}

std::string verdict_of(const sandbox::Result& r, const Results& res, std::string* detail) {
  for (const json& f : res.faults)
    if (f.value("who", "") == "grader") {
      *detail = f.value("message", "");
      return "internal_error";
    }
  if (res.stuck) {
    *detail = res.stuck->value("message", "");
    return "time_limit";
  }
  *detail = r.detail;
  switch (r.verdict) {
    case sandbox::Verdict::ok:
      break;
    case sandbox::Verdict::runtime_error:
      if (!res.faults.empty())
        *detail = res.faults.front().value("message", "");
      else if (r.signal)
        *detail = "the program was killed by " + sandbox::signal_name(r.signal);
      else
        *detail = "the program exited with status " + std::to_string(r.exit_code);
      return "runtime_error";
    default:
      return sandbox::to_string(r.verdict);
  }
  if (!res.faults.empty()) {
    *detail = res.faults.front().value("message", "");
    return "runtime_error";
  }
  if (!res.error.empty()) {
    *detail = "the program corrupted the results channel: " + res.error;
    return "runtime_error";
  }
  return "ok";
}

json captures_json(const Results& res, const std::string& out_dir, const KnownPngs* known,
                   json* errors) {
  json caps = json::array();
  for (const Frame& f : res.frames) {
    std::string file = f.name + ".png";
    const std::string sha = sha256_hex(f.rgba);
    std::string err = keep_png(out_dir + "/" + file, f.width, f.height, f.rgba, sha, known);
    if (!err.empty()) errors->push_back("writing " + file + ": " + err);
    caps.push_back({{"name", f.name},
                    {"file", file},
                    {"width", f.width},
                    {"height", f.height},
                    {"virtual_ms", f.virtual_ms},
                    {"presented_ms", f.presented_ms},
                    {"frame", f.frame},
                    {"sha256", sha},
                    {"state", f.state},
                    {"trace", f.trace}});
  }
  return caps;
}

void program_output(json& j, const sandbox::Result& r) {
  auto out = [&](size_t i, const char* key) {
    std::string text = r.outputs.size() > i ? r.outputs[i].data : "";
    j[key] = text;  // run.json is dumped with invalid UTF-8 replaced
    j[std::string(key) + "_truncated"] = r.outputs.size() > i && r.outputs[i].truncated;
  };
  out(0, "stdout");
  out(1, "stderr");
}

}  // namespace

json step_json(const sandbox::Result& r) {
  json j = {{"verdict", sandbox::to_string(r.verdict)},
            {"detail", r.detail},
            {"cpu_seconds", r.cpu_seconds},
            {"wall_seconds", r.wall_seconds},
            {"peak_memory_bytes", r.peak_memory_bytes},
            {"memory_accounting", r.memory_accounting},
            {"isolation", r.isolation}};
  if (r.signal)
    j["signal"] = sandbox::signal_name(r.signal);
  else
    j["exit_code"] = r.exit_code;
  return j;
}

double report_run(json& j, const sandbox::Result& r, const Results& res,
                  const std::string& out_dir, const KnownPngs* known) {
  const auto tw = std::chrono::steady_clock::now();
  json errors = json::array();
  j["captures"] = captures_json(res, out_dir, known, &errors);
  const double writing_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tw).count();
  std::string detail;
  j["verdict"] = verdict_of(r, res, &detail);
  // A capture the host could not keep is the grader's failure, whatever the program did: the
  // run cannot be graded as it was seen.
  if (!errors.empty() && j["verdict"] != "internal_error") {
    j["verdict"] = "internal_error";
    detail = "the grader could not keep a capture: " + errors.front().get<std::string>();
  }
  j["verdict_detail"] = detail;
  j["outcome"] = outcome_of(r, res);
  if (r.signal)
    j["signal"] = sandbox::signal_name(r.signal);
  else
    j["exit_code"] = r.exit_code;
  if (res.window) {
    json w = *res.window;
    w.erase("type");
    j["window"] = w;
  }
  const json* last = res.end ? &*res.end : res.script_done ? &*res.script_done : nullptr;
  j["frames_presented"] = last ? last->value("frames_presented", 0) : 0;
  j["virtual_ms"] = last ? last->value("virtual_ms", 0.0) : 0.0;
  if (res.end && res.end->contains("trace"))
    j["trace"] = (*res.end)["trace"];
  else if (!res.frames.empty())
    j["trace"] = res.frames.back().trace;
  else
    j["trace"] = json::object();
  j["logs"] = res.logs;
  if (!res.error.empty()) j["results_channel_error"] = res.error;
  if (r.outputs.size() > 2 && r.outputs[2].truncated) errors.push_back("results channel truncated");
  if (!errors.empty()) j["host_errors"] = errors;
  program_output(j, r);
  j["run"] = step_json(r);
  return writing_ms;
}

}  // namespace glgrade::run
