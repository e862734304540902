// A program the limits stopped before it showed its first frame, in one scenario of a grade,
// stops the same way in any other scenario that starts alike and has no more time: nothing of a
// script is played before the first frame (docs/script.md), so until then a run depends only on
// the program, its files and the script's settings (window, idle tick). The grade then does not
// spend that scenario's seconds again: a program that loops in main held a worker for every
// scenario's CPU limit, and 1% of loopers in a deadline burst took ~13% of its CPU.
// (A setting added to script::Script must be compared in starts_alike.)
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "harness/grade/rubric.h"
#include "sandbox/sandbox.h"

namespace glgrade::grade {

struct StoppedStart {
  std::string scenario;                      // the id of the scenario that was run
  script::Script settings;                   // its script without the steps
  double cpu_seconds = 0, wall_seconds = 0;  // the limits it was stopped under
  nlohmann::json run;                        // its run.json
};

// The run stopped before its first frame: a time limit with no capture although its script
// begins with a plain capture (which waits for the first frame and comes before any input).
std::optional<StoppedStart> stopped_before_first_frame(const Scenario& s,
                                                       const sandbox::Limits& limits,
                                                       const nlohmann::json& run_json);

// True when `s` under `limits` would be stopped as `stopped` was: the same settings and no more
// CPU or wall time.
bool starts_alike(const StoppedStart& stopped, const Scenario& s, const sandbox::Limits& limits);

// The run.json of `s`, not run: the stopped run's verdict, a detail that says why, no `run`
// accounting.
nlohmann::json run_like(const StoppedStart& stopped, const Scenario& s);

// A submission that did not compile in one scenario does not in any other: a scenario changes
// only the script and the run's limits, which the build (gcc's, under the grade's compile limits)
// never sees. The run.json of `s` for it, not built again: the failed run's verdict and
// diagnostics, `compiled_like` naming the scenario that was built. A compile that ran out of
// time is built again (compile_timeout: the machine's load has a say in it).
bool failed_to_compile(const nlohmann::json& run_json);
nlohmann::json compiled_like(const nlohmann::json& failed, const std::string& scenario,
                             const Scenario& s);

}  // namespace glgrade::grade
