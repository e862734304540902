#include "grade.h"

#include <algorithm>
#include <cmath>

#include "harness/grade/criteria.h"
#include "harness/grade/pitfalls.h"

namespace glgrade::grade {
using nlohmann::json;

const char* to_string(Status s) {
  switch (s) {
    case Status::passed: return "passed";
    case Status::partial: return "partial";
    case Status::failed: return "failed";
    case Status::not_run: return "not_run";
  }
  return "?";
}

namespace {

bool finished_well(const json& run) {
  return run.value("verdict", "") == "ok" && run.value("outcome", "") == "finished";
}

// The verdict that speaks for all scenarios: the grader's fault first, then the first scenario
// that did not finish well.
std::string overall_verdict(const Runs& runs) {
  for (const ScenarioRun& s : runs.scenarios)
    if (s.run.value("verdict", "") == "internal_error") return "internal_error";
  for (const ScenarioRun& s : runs.scenarios)
    if (!finished_well(s.run)) {
      const std::string v = s.run.value("verdict", "internal_error");
      // A program that ended before the script's end ran "ok" as far as the sandbox is concerned,
      // but the grade needs its name.
      return v == "ok" ? std::string("did_not_finish") : v;
    }
  return "ok";
}

std::map<std::string, Frame> frames_of(const Runs& runs) {
  std::map<std::string, Frame> out;
  for (const ScenarioRun& s : runs.scenarios)
    for (const auto& [name, img] : s.frames) {
      auto f = s.frame_files.find(name);
      out[name] = Frame{img, f == s.frame_files.end() ? std::string() : f->second};
    }
  return out;
}

std::vector<const json*> run_jsons(const Runs& runs) {
  std::vector<const json*> out;
  for (const ScenarioRun& s : runs.scenarios) out.push_back(&s.run);
  return out;
}

Text not_run_text(const std::string& verdict) {
  if (verdict == "compile_error" || verdict == "compile_timeout")
    return {"Nenotat: programul nu s-a compilat.", "Not graded: the program did not compile."};
  return {"Nenotat: programul nu a rulat până la capătul scenariului.",
          "Not graded: the program did not run to the end of the scenario."};
}

// The rubric's advice and the manual's pitfalls, after what the check observed.
void add_advice(const Criterion& k, const std::vector<const json*>& runs, CriterionResult& r) {
  r.feedback = Text::join(r.feedback, k.feedback);
  for (const std::string& p : k.pitfalls)
    if (auto t = pitfall_feedback(p, runs)) r.feedback = Text::join(r.feedback, *t);
}

}  // namespace

Text verdict_text(const json& run) {
  const std::string v = run.value("verdict", "internal_error");
  const std::string outcome = run.value("outcome", "");
  const std::string detail = run.value("verdict_detail", "");
  const std::string paren = detail.empty() ? "" : " (" + detail + ")";
  if (v == "ok" && outcome == "finished") return {};
  if (v == "ok" && outcome == "exited") {
    const std::string code = run.contains("exit_code") ? std::to_string(run["exit_code"].get<int>()) : "?";
    return {"Programul s-a încheiat (cod " + code + ") înainte de sfârșitul scenariului: nu a "
            "mai primit tastele și clicurile următoare.",
            "The program ended (exit code " + code + ") before the end of the scenario: it did "
            "not get the keys and clicks that followed."};
  }
  if (v == "compile_error")
    return {"Programul nu s-a compilat: vedeți mesajele compilatorului.",
            "The program did not compile: see the compiler's messages."};
  if (v == "compile_timeout")
    return {"Compilarea a durat prea mult" + paren + ".", "Compiling took too long" + paren + "."};
  if (v == "runtime_error") {
    const std::string sig = run.value("signal", "");
    if (!sig.empty())
      return {"Programul s-a oprit cu eroare (" + sig + ")" + paren +
                  ": de obicei un pointer invalid sau o depășire de tablou.",
              "The program crashed (" + sig + ")" + paren +
                  ": usually an invalid pointer or an array overrun."};
    return {"Programul s-a oprit cu eroare" + paren + ".", "The program failed" + paren + "."};
  }
  if (v == "time_limit") {
    if (outcome == "timed_out")
      return {"Programul nu a mai revenit în bucla de evenimente" + paren +
                  ": o buclă fără sfârșit în display sau într-o funcție apelată de ea?",
              "The program never came back to its event loop" + paren +
                  ": an endless loop in display or in something it calls?"};
    return {"Programul a depășit timpul permis" + paren + ".",
            "The program ran out of time" + paren + "."};
  }
  if (v == "memory_limit")
    return {"Programul a depășit memoria permisă" + paren + ".",
            "The program used more memory than allowed" + paren + "."};
  if (v == "output_limit")
    return {"Programul a scris prea mult" + paren + " (printf într-o buclă?).",
            "The program wrote too much output" + paren + " (printf in a loop?)."};
  if (v == "security_violation")
    return {"Programul a încercat o operație interzisă la laborator" + paren + ".",
            "The program tried an operation the lab does not allow" + paren + "."};
  if (v == "internal_error")
    return {"Eroare a evaluatorului, nu a programului" + paren + ": nota nu a putut fi dată.",
            "The grader failed, not the program" + paren + ": no grade could be given."};
  return {"Programul nu a rulat până la capăt (" + v + ")" + paren + ".",
          "The program did not run to the end (" + v + ")" + paren + "."};
}

GradeResult grade(const Rubric& rubric, const Runs& submission, const Runs& reference,
                  const GradeOptions& options) {
  GradeResult g;
  g.assignment = rubric.id;
  g.rubric_version = rubric.version;
  g.max_score = rubric.points;
  if (submission.scenarios.size() != rubric.scenarios.size() ||
      reference.scenarios.size() != rubric.scenarios.size()) {
    g.verdict = "internal_error";
    g.verdict_text = {"Eroare a evaluatorului: rulările nu corespund scenariilor baremului.",
                      "The grader failed: the runs do not match the rubric's scenarios."};
    return g;
  }
  g.verdict = overall_verdict(submission);
  for (const ScenarioRun& s : submission.scenarios) {
    if (g.verdict_text.empty()) g.verdict_text = verdict_text(s.run);
    if (s.run.contains("compile") && g.diagnostics.empty())
      g.diagnostics = s.run["compile"].value("diagnostics", "");
  }
  const bool ran = g.verdict == "ok";
  const std::map<std::string, Frame> sub_frames = frames_of(submission);
  const std::map<std::string, Frame> ref_frames = frames_of(reference);
  const std::vector<const json*> runs = run_jsons(submission);
  const TraceView view{runs, &rubric};

  for (const Criterion& k : rubric.criteria) {
    CriterionResult r;
    r.id = k.id;
    r.kind = k.kind();
    r.title = k.title;
    r.max_points = k.points;
    if (std::holds_alternative<RunsSpec>(k.spec)) {
      r.status = ran ? Status::passed : Status::failed;
      r.points = ran ? k.points : 0;
      r.feedback = ran ? Text{"Programul s-a compilat și a rulat până la capătul scenariului.",
                              "The program compiled and ran to the end of the scenario."}
                       : g.verdict_text;
    } else if (!ran) {
      r.status = Status::not_run;
      r.feedback = not_run_text(g.verdict);
    } else if (const auto* im = std::get_if<ImageSpec>(&k.spec)) {
      auto rf = ref_frames.find(im->capture), sf = sub_frames.find(im->capture);
      if (rf == ref_frames.end()) {  // the reference's fault: a grader problem
        g.verdict = "internal_error";
        g.verdict_text = {"Eroare a evaluatorului: referința nu are captura `" + im->capture + "`.",
                          "The grader failed: the reference has no capture `" + im->capture + "`."};
        return g;
      }
      if (sf == sub_frames.end()) {
        r.status = Status::failed;
        r.feedback = {"Captura `" + im->capture + "` lipsește.",
                      "Capture `" + im->capture + "` is missing."};
      } else {
        auto m = options.masks.find(k.id);
        grade_image(*im, rf->second, sf->second, m == options.masks.end() ? cv::Mat() : m->second,
                    r, options.all_evidence);
      }
    } else if (const auto* t = std::get_if<TraceSpec>(&k.spec)) {
      grade_trace(*t, view, r);
    } else if (const auto* b = std::get_if<BehaviourSpec>(&k.spec)) {
      grade_behaviour(*b, sub_frames, b->b.empty() ? Text{} : steps_between(rubric, b->a, b->b), r);
    }
    if (r.status == Status::partial || r.status == Status::failed) add_advice(k, runs, r);
    if (!options.all_evidence && r.status == Status::passed && r.kind == "behaviour")
      r.evidence.clear();
    g.score += r.points;
    g.criteria.push_back(std::move(r));
  }
  g.score = std::round(g.score * 100.0) / 100.0;
  if (ran && g.score < g.max_score) g.notes = proven_pitfalls(runs);
  return g;
}

}  // namespace glgrade::grade
