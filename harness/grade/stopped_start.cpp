#include "harness/grade/stopped_start.h"

#include <variant>

namespace glgrade::grade {
using nlohmann::json;

std::optional<StoppedStart> stopped_before_first_frame(const Scenario& s,
                                                       const sandbox::Limits& limits,
                                                       const json& run_json) {
  if (run_json.value("verdict", "") != "time_limit") return std::nullopt;
  if (!run_json.contains("captures") || !run_json["captures"].empty()) return std::nullopt;
  if (s.script.steps.empty()) return std::nullopt;
  const auto* first = std::get_if<script::Capture>(&s.script.steps.front());
  if (!first || first->at_ms) return std::nullopt;  // at_ms waits, and waiting plays idle calls
  StoppedStart st;
  st.scenario = s.id;
  st.settings = s.script;
  st.settings.steps.clear();
  st.cpu_seconds = limits.cpu_seconds;
  st.wall_seconds = limits.wall_seconds;
  st.run = run_json;
  return st;
}

bool starts_alike(const StoppedStart& stopped, const Scenario& s, const sandbox::Limits& limits) {
  return s.script.window_width == stopped.settings.window_width &&
         s.script.window_height == stopped.settings.window_height &&
         s.script.idle_tick_ms == stopped.settings.idle_tick_ms &&
         limits.cpu_seconds <= stopped.cpu_seconds && limits.wall_seconds <= stopped.wall_seconds;
}

namespace {

// `s`'s run.json made of another scenario's run that speaks for it: its own script, nothing
// captured, no accounting (nothing ran).
json not_run_again(json j, const Scenario& s) {
  j["script"] = script::to_json(s.script);
  j["captures"] = json::array();
  j.erase("run");
  j["timing"] = {{"total_ms", 0.0}};
  j["runner"] = "not run";
  return j;
}

}  // namespace

json run_like(const StoppedStart& stopped, const Scenario& s) {
  json j = not_run_again(stopped.run, s);
  j["stopped_like"] = stopped.scenario;
  j["verdict_detail"] = "in scenario \"" + stopped.scenario +
                        "\", which starts the same way, the program was stopped before its " +
                        "first frame: " + stopped.run.value("verdict_detail", "") +
                        "; not run again";
  return j;
}

bool failed_to_compile(const json& run_json) {
  return run_json.value("verdict", "") == "compile_error";
}

json compiled_like(const json& failed, const std::string& scenario, const Scenario& s) {
  json j = not_run_again(failed, s);
  j["compiled_like"] = scenario;
  return j;
}

}  // namespace glgrade::grade
