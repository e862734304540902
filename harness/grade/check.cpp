#include "check.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "harness/grade/references.h"

namespace glgrade::grade {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string short_hash(const std::string& h) { return h.substr(0, 12); }

std::string lost_list(const GradeResult& g) {
  std::string s;
  for (const CriterionResult& c : g.criteria)
    if (c.points < c.max_points)
      s += (s.empty() ? "" : "; ") + c.id + " " + num(c.points, Lang::en) + "/" +
           num(c.max_points, Lang::en) + " (" + c.feedback.en.substr(0, 160) + ")";
  return s.empty() ? "nothing" : s;
}

std::set<std::string> lost_ids(const GradeResult& g) {
  std::set<std::string> s;
  for (const CriterionResult& c : g.criteria)
    if (c.points < c.max_points) s.insert(c.id);
  return s;
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& x : s) out += (out.empty() ? "" : ", ") + x;
  return out.empty() ? "(none)" : out;
}

std::string sha_of(const json& run, const std::string& capture) {
  for (const json& c : run.value("captures", json::array()))
    if (c.value("name", "") == capture) return c.value("sha256", "");
  return "";
}

}  // namespace

std::string golden_path(const Rubric& r) {
  std::string p = r.path;
  if (p.ends_with(".json")) p.resize(p.size() - 5);
  return p + ".golden.json";
}

std::optional<Golden> load_golden(const Rubric& r) {
  const std::string p = golden_path(r);
  std::ifstream in(p);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string label = fs::path(r.file).replace_extension("").string() + ".golden.json";
  json j;
  try {
    j = json::parse(ss.str());
  } catch (const json::exception& e) {
    throw RubricError(label + ": not valid JSON: " + e.what());
  }
  const Node top(j, label);
  top.expect_keys({"assignment", "frames"});
  Golden g;
  for (const auto& [scenario, caps] : top["frames"].members())
    for (const auto& [capture, sha] : caps.members()) g[scenario][capture] = sha.str();
  return g;
}

void save_golden(const Rubric& r, const Golden& g) {
  nlohmann::ordered_json j;
  j["assignment"] = r.id;
  j["frames"] = nlohmann::ordered_json::object();
  for (const Scenario& s : r.scenarios) {
    auto it = g.find(s.id);
    if (it == g.end()) continue;
    for (const std::string& c : s.captures) {
      auto f = it->second.find(c);
      if (f != it->second.end()) j["frames"][s.id][c] = f->second;
    }
  }
  std::ofstream out(golden_path(r));
  out << j.dump(2) << "\n";
  if (!out) throw GraderFault("cannot write " + golden_path(r));
}

Golden golden_of(const Rubric& r, const Runs& runs) {
  Golden g;
  for (std::size_t i = 0; i < r.scenarios.size() && i < runs.scenarios.size(); ++i)
    for (const std::string& c : r.scenarios[i].captures)
      g[r.scenarios[i].id][c] = sha_of(runs.scenarios[i].run, c);
  return g;
}

CheckReport check_rubric(const Rubric& r, const Environment& env, const std::string& work_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckReport rep;
  rep.id = r.id;
  auto problem = [&](const std::string& p) { rep.problems.push_back(p); };
  try {
    const Runs first = reference_runs(r, env, /*fresh=*/true);
    const Runs second = run_scenarios(r, r.reference, work_dir + "/reference-again", env, &first);
    const Golden g1 = golden_of(r, first), g2 = golden_of(r, second);
    for (const auto& [scenario, caps] : g1)
      for (const auto& [capture, sha] : caps)
        if (g2.at(scenario).at(capture) != sha)
          problem("the reference draws capture \"" + capture + "\" differently on two runs");
    const std::optional<Golden> golden = load_golden(r);
    if (!golden) {
      problem("no golden hashes (" + fs::path(golden_path(r)).filename().string() +
              "): look at the reference's frames, then run glgrade bless " + r.id);
    } else {
      for (const auto& [scenario, caps] : g1)
        for (const auto& [capture, sha] : caps) {
          auto s = golden->find(scenario);
          const std::string want =
              s == golden->end() || !s->second.count(capture) ? "" : s->second.at(capture);
          if (want != sha)
            problem("capture \"" + capture + "\" is not the golden frame (golden " +
                    (want.empty() ? std::string("none") : short_hash(want)) + ", now " +
                    short_hash(sha) + "): if the change is right, glgrade bless " + r.id);
        }
    }
    const GradeOptions options = grade_options(r);
    const GradeResult self = grade(r, second, first, options);
    if (self.score < self.max_score || self.verdict != "ok")
      problem("the reference gets " + num(self.score, Lang::en) + "/" + num(self.max_score, Lang::en) +
              " from its own rubric: loses " + lost_list(self));
    for (std::size_t i = 0; i < r.variants.size(); ++i) {
      const Variant& v = r.variants[i];
      std::string label = v.where + " (" + fs::path(v.files.front()).filename().string() + ")";
      const std::string dir = work_dir + "/variant-" + std::to_string(i);
      Runs runs;
      try {
        check_submission(r, v.files);
        runs = run_scenarios(r, v.files, dir, env, &first);
      } catch (const run::InputError& e) {
        problem(label + ": refused as bad input: " + e.what());
        continue;
      }
      const GradeResult g = grade(r, runs, first, options);
      ++rep.variants;
      if (g.verdict == "internal_error") {
        problem(label + ": grader fault: " + g.verdict_text.en);
        continue;
      }
      const std::set<std::string> lost = lost_ids(g);
      const std::set<std::string> want(v.loses.begin(), v.loses.end());
      if (lost != want) {
        if (want.empty())
          problem(label + ": a correct variant must get full marks, gets " + num(g.score, Lang::en) +
                  "/" + num(g.max_score, Lang::en) + ": loses " + lost_list(g));
        else
          problem(label + ": must lose exactly " + join(want) + ", loses " + join(lost) +
                  (lost.empty() ? "" : ": " + lost_list(g)));
      }
      for (const CriterionResult& c : g.criteria)
        if (c.points < c.max_points && c.feedback.ro.empty())
          problem(label + ": criterion " + c.id + " is lost without feedback");
    }
  } catch (const GraderFault& e) {
    problem(e.what());
  } catch (const run::InputError& e) {
    problem(std::string("the reference is refused as bad input: ") + e.what());
  }
  rep.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

BlessReport bless(const Rubric& r, const Environment& env) {
  BlessReport rep;
  const Runs runs = reference_runs(r, env, /*fresh=*/true);
  const Golden now = golden_of(r, runs);
  const std::optional<Golden> before = load_golden(r);
  for (std::size_t i = 0; i < r.scenarios.size(); ++i) {
    const Scenario& s = r.scenarios[i];
    for (const std::string& c : s.captures) {
      const std::string sha = now.at(s.id).at(c);
      std::string old;
      if (before && before->count(s.id) && before->at(s.id).count(c)) old = before->at(s.id).at(c);
      const std::string frame = runs.scenarios[i].frame_files.count(c)
                                    ? runs.scenarios[i].frame_files.at(c)
                                    : std::string("(no file)");
      if (old.empty())
        rep.changes.push_back("new      " + s.id + "/" + c + " " + short_hash(sha) + "  " + frame);
      else if (old != sha)
        rep.changes.push_back("changed  " + s.id + "/" + c + " " + short_hash(old) + " -> " +
                              short_hash(sha) + "  " + frame);
    }
  }
  if (before)
    for (const auto& [scenario, caps] : *before)
      for (const auto& [capture, sha] : caps)
        if (!now.count(scenario) || !now.at(scenario).count(capture))
          rep.changes.push_back("gone     " + scenario + "/" + capture + " " + short_hash(sha));
  if (!runs.scenarios.empty() && !runs.scenarios[0].frame_files.empty())
    rep.frames_dir = fs::path(runs.scenarios[0].frame_files.begin()->second).parent_path().string();
  save_golden(r, now);
  return rep;
}

}  // namespace glgrade::grade
