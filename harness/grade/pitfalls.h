// The manual's pitfalls (shared/LABS.md, last paragraph): what students are told to remember, so
// what feedback names when a criterion is lost. Where the run's trace shows the cause, the
// feedback says it with the evidence ("the depth buffer is never cleared"); otherwise it recalls
// the manual's rule.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "harness/grade/text.h"

namespace glgrade::grade {

bool pitfall_known(const std::string& name);
std::string pitfall_names();  // "begin_end, color_material, ..."

// The manual's rule, as a reminder.
Text pitfall_rule(const std::string& name);

// What the submission's runs (run.json per scenario) show about a pitfall: a sentence with the
// evidence when the trace proves it is the cause, nullopt when the trace proves it is not, and
// the rule itself when the trace cannot tell.
std::optional<Text> pitfall_feedback(const std::string& name,
                                     const std::vector<const nlohmann::json*>& runs);

// Pitfalls the trace proves whatever the rubric says (a GL error, glColor ignored under
// lighting...): shown beside a grade that is not full.
std::vector<std::pair<std::string, Text>> proven_pitfalls(
    const std::vector<const nlohmann::json*>& runs);

}  // namespace glgrade::grade
