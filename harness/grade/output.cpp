#include "output.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "harness/compare/image_io.h"
#include "run/image_file.h"

namespace glgrade::grade {
namespace fs = std::filesystem;
using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

std::string evidence_name(const std::string& criterion, const std::string& role) {
  return "evidence/" + criterion + "-" + role + ".png";
}

ojson both(const Text& t) { return {{"ro", t.ro}, {"en", t.en}}; }

// A copy that costs nothing when the two folders share a file system.
void place(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::remove(to, ec);
  if (std::error_code e = run::link_or_copy(from, to))
    throw fs::filesystem_error("cannot place evidence", from, to, e);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

const char* label(const std::string& status, Lang l) {
  const bool ro = l == Lang::ro;
  if (status == "passed") return ro ? "reușit" : "passed";
  if (status == "partial") return ro ? "parțial" : "partial";
  if (status == "failed") return ro ? "pierdut" : "lost";
  return ro ? "nenotat" : "not graded";
}

const char* mark(const std::string& status) {
  if (status == "passed") return "✅";
  if (status == "partial") return "🟡";
  if (status == "failed") return "❌";
  return "⏸️";
}

std::string role_caption(const std::string& role, Lang l) {
  const bool ro = l == Lang::ro;
  if (role == "reference") return ro ? "așteptat (referința)" : "expected (reference)";
  if (role == "submission") return ro ? "al tău" : "yours";
  if (role == "diff") return ro ? "diferențe" : "differences";
  if (role == "strip") return ro ? "alăturate" : "side by side";
  if (role == "from") return ro ? "înainte" : "before";
  if (role == "to") return ro ? "după" : "after";
  return ro ? "captura" : "capture";
}

// Markdown would read a student's text as markup: show it as it is.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string num2(double v, Lang l) { return num(v, l, 2); }

}  // namespace

ojson to_json(const GradeResult& g, const Rubric& rubric, Lang lang) {
  ojson j;
  j["assignment"] = g.assignment;
  j["title"] = rubric.title.in(lang);
  j["lang"] = to_string(lang);
  j["rubric_version"] = g.rubric_version;
  j["score"] = g.score;
  j["max_score"] = g.max_score;
  j["verdict"] = g.verdict;
  j["verdict_text"] = g.verdict_text.in(lang);
  j["criteria"] = ojson::array();
  for (const CriterionResult& c : g.criteria) {
    ojson e;
    e["id"] = c.id;
    e["kind"] = c.kind;
    e["title"] = c.title.in(lang);
    e["points"] = c.points;
    e["max_points"] = c.max_points;
    e["status"] = to_string(c.status);
    e["feedback"] = c.feedback.in(lang);
    e["evidence"] = ojson::array();
    for (const EvidenceImage& im : c.evidence)
      e["evidence"].push_back({{"role", im.role}, {"file", evidence_name(c.id, im.role)}});
    e["figures"] = c.figures;
    e["i18n"] = {{"title", both(c.title)}, {"feedback", both(c.feedback)}};
    j["criteria"].push_back(std::move(e));
  }
  j["notes"] = ojson::array();
  for (const auto& [name, text] : g.notes)
    j["notes"].push_back({{"pitfall", name}, {"text", text.in(lang)}, {"i18n", both(text)}});
  j["diagnostics"] = g.diagnostics;
  j["i18n"] = {{"title", both(rubric.title)}, {"verdict_text", both(g.verdict_text)}};
  return j;
}

ojson write_grade(const std::string& dir, const GradeResult& g, const Rubric& rubric, Lang lang) {
  fs::create_directories(fs::path(dir) / "evidence");
  for (const CriterionResult& c : g.criteria)
    for (const EvidenceImage& im : c.evidence) {
      const std::string to = (fs::path(dir) / evidence_name(c.id, im.role)).string();
      if (!im.file.empty())
        place(im.file, to);
      else
        compare::save_png(to, im.image);
    }
  ojson j = to_json(g, rubric, lang);
  write_text((fs::path(dir) / "grade.json").string(),
             j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  write_text((fs::path(dir) / "feedback.md").string(), feedback_markdown(json(j), lang));
  return j;
}

std::string feedback_markdown(const json& gj, Lang l) {
  const bool ro = l == Lang::ro;
  const json& i18n = gj.value("i18n", json::object());
  auto pick = [&](const json& obj, const char* key, const std::string& plain) {
    if (obj.contains(key) && obj[key].contains(to_string(l))) return obj[key][to_string(l)].get<std::string>();
    return plain;
  };
  std::string md;
  md += "# " + gj.value("assignment", "") + " — " + pick(i18n, "title", gj.value("title", "")) + "\n\n";
  md += std::string("**") + (ro ? "Punctaj" : "Score") + ": " + num2(gj.value("score", 0.0), l) +
        " / " + num2(gj.value("max_score", 0.0), l) + "**\n\n";
  const std::string verdict_text = pick(i18n, "verdict_text", gj.value("verdict_text", ""));
  if (!verdict_text.empty()) md += escaped(verdict_text) + "\n\n";

  md += std::string("| | ") + (ro ? "Criteriu" : "Criterion") + " | " + (ro ? "Puncte" : "Points") +
        " |\n|---|---|---|\n";
  for (const json& c : gj.value("criteria", json::array())) {
    const std::string status = c.value("status", "");
    md += std::string("| ") + mark(status) + " " + label(status, l) + " | " +
          escaped(pick(c.value("i18n", json::object()), "title", c.value("title", ""))) + " | " +
          num2(c.value("points", 0.0), l) + " / " + num2(c.value("max_points", 0.0), l) + " |\n";
  }
  md += "\n";
  for (const json& c : gj.value("criteria", json::array())) {
    const std::string status = c.value("status", "");
    md += std::string("## ") + mark(status) + " " +
          escaped(pick(c.value("i18n", json::object()), "title", c.value("title", ""))) + " (" +
          num2(c.value("points", 0.0), l) + " / " + num2(c.value("max_points", 0.0), l) + ")\n\n";
    const std::string fb = pick(c.value("i18n", json::object()), "feedback", c.value("feedback", ""));
    if (!fb.empty()) md += escaped(fb) + "\n\n";
    for (const json& e : c.value("evidence", json::array()))
      md += "![" + role_caption(e.value("role", ""), l) + "](" + e.value("file", "") + ") ";
    if (!c.value("evidence", json::array()).empty()) md += "\n\n";
  }
  const json notes = gj.value("notes", json::array());
  if (!notes.empty()) {
    md += std::string("## ") + (ro ? "Observații" : "Remarks") + "\n\n";
    for (const json& n : notes)
      md += "- " + escaped(pick(n, "i18n", n.value("text", ""))) + "\n";
    md += "\n";
  }
  const std::string diag = gj.value("diagnostics", "");
  if (!diag.empty()) {
    // A fence longer than any run of backticks in the compiler's text: nothing closes it early.
    std::size_t longest = 0, run = 0;
    for (char c : diag) longest = std::max(longest, run = c == '`' ? run + 1 : 0);
    const std::string fence(std::max<std::size_t>(3, longest + 1), '`');
    md += std::string("## ") + (ro ? "Mesajele compilatorului" : "Compiler messages") + "\n\n" +
          fence + "\n" + diag + (diag.back() == '\n' ? "" : "\n") + fence + "\n";
  }
  return md;
}

ojson gradescope_results(const json& gj, Lang l) {
  ojson r;
  r["score"] = gj.value("score", 0.0);
  std::string output = gj.value("verdict_text", "");
  if (gj.contains("i18n") && gj["i18n"].contains("verdict_text"))
    output = gj["i18n"]["verdict_text"].value(to_string(l), output);
  r["output"] = output;
  r["output_format"] = "md";
  r["visibility"] = "visible";
  r["stdout_visibility"] = "hidden";
  r["tests"] = ojson::array();
  int number = 1;
  for (const json& c : gj.value("criteria", json::array())) {
    const json& t = c.value("i18n", json::object());
    auto pick = [&](const char* key) {
      return t.contains(key) ? t[key].value(to_string(l), c.value(key, "")) : c.value(key, "");
    };
    ojson test;
    test["name"] = pick("title");
    test["number"] = std::to_string(number++);
    test["score"] = c.value("points", 0.0);
    test["max_score"] = c.value("max_points", 0.0);
    test["status"] = c.value("status", "") == "passed" ? "passed" : "failed";
    test["output"] = pick("feedback");
    test["output_format"] = "md";
    test["tags"] = {c.value("kind", "")};
    test["visibility"] = "visible";
    r["tests"].push_back(std::move(test));
  }
  return r;
}

}  // namespace glgrade::grade
