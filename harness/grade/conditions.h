// Trace conditions: what the program called and the GL state it left, read from run.json.
// Parsed from a rubric's `require`/`forbid` lists; evaluated against the submission's runs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/grade/json_reader.h"
#include "harness/grade/rubric.h"
#include "harness/grade/text.h"

namespace glgrade::grade {

// One condition; `default_at` is the criterion's `at` (conditions may name their own).
Condition parse_condition(const Node& n, const std::string& default_at);

// What the conditions read: the run.json of each scenario, and which scenario takes a capture.
struct TraceView {
  std::vector<const nlohmann::json*> runs;  // run.json per scenario (the submission's)
  const Rubric* rubric = nullptr;
};

struct ConditionResult {
  bool holds = false;
  Text observed;          // what the program did, in words ("`gluCylinder` is never called")
  nlohmann::json figure;  // the value read (a count, a state value)
  // How a condition that does not hold reads where it was forbidden, when `observed` would
  // say "expected" ("`depth.func` is `GL_LESS`, not `GL_GREATER`"); empty: `observed` reads well.
  Text forbidden_ok;
};

ConditionResult evaluate(const Condition& c, const TraceView& view);

// How the condition reads as a requirement ("`gluCylinder` called at least once"), for the
// feedback of a forbidden condition and for the rubric's documentation.
Text describe(const Condition& c);

}  // namespace glgrade::grade
