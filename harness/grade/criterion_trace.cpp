// Trace criteria: the program's GL calls, glBegin modes and GL state, required or forbidden.
#include <algorithm>
#include <cctype>

#include "harness/grade/criteria.h"

namespace glgrade::grade {
using nlohmann::json;

namespace {

// Appends the "; "-separated parts of `what` that `to` does not hold yet. Conditions about one
// call each say what the program drew ("the program draws gluCylinder(...), ..."): said once,
// not once per condition.
void append_once(std::string& to, const std::string& what) {
  std::size_t start = 0;
  while (start <= what.size()) {
    const std::size_t end = std::min(what.find("; ", start), what.size());
    const std::string part = what.substr(start, end - start);
    if (!part.empty() && ("; " + to + "; ").find("; " + part + "; ") == std::string::npos)
      to += (to.empty() ? "" : "; ") + part;
    start = end + 2;
  }
}

}  // namespace

void grade_trace(const TraceSpec& spec, const TraceView& view, CriterionResult& out) {
  int held = 0, total = 0;
  Text wrong, right;
  json figures = json::array();
  auto note = [&](const Condition& c, bool forbidden) {
    const ConditionResult r = evaluate(c, view);
    const bool ok = forbidden ? !r.holds : r.holds;
    ++total;
    held += ok;
    figures.push_back({{"where", c.where}, {"holds", ok}, {"value", r.figure}});
    Text said = r.observed;
    if (forbidden && !ok) said = {"nepermis aici: " + r.observed.ro, "not allowed here: " + r.observed.en};
    if (forbidden && ok && !r.forbidden_ok.empty()) said = r.forbidden_ok;
    Text& into = ok ? right : wrong;
    append_once(into.ro, said.ro);
    append_once(into.en, said.en);
  };
  for (const Condition& c : spec.require) note(c, false);
  for (const Condition& c : spec.forbid) note(c, true);
  const bool all = held == total;
  const double fraction = spec.partial ? double(held) / total : (all ? 1.0 : 0.0);
  out.points = points_for(fraction, out.max_points);
  out.status = all ? Status::passed : out.points > 0 ? Status::partial : Status::failed;
  out.figures = {{"conditions", figures}, {"held", held}, {"of", total}};
  const Text& said = all ? right : wrong;
  out.feedback = {said.ro.empty() ? "" : said.ro + ".", said.en.empty() ? "" : said.en + "."};
  if (!out.feedback.ro.empty()) out.feedback.ro[0] = std::toupper(out.feedback.ro[0]);
  if (!out.feedback.en.empty()) out.feedback.en[0] = std::toupper(out.feedback.en[0]);
}

}  // namespace glgrade::grade
