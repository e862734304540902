#include "rubric.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "harness/grade/conditions.h"
#include "harness/grade/digest.h"
#include "harness/grade/pitfalls.h"

namespace glgrade::grade {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxRubricBytes = 4u << 20;

std::string read_text(const std::string& path, const std::string& label) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw RubricError(label + ": cannot read: " + ec.message());
  if (size > kMaxRubricBytes) throw RubricError(label + ": larger than 4 MiB");
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw RubricError(label + ": cannot read");
  return ss.str();
}

Text text(const Node& n) {
  if (n.json().is_string()) n.fail("expected {\"ro\": ..., \"en\": ...}: both languages");
  n.expect_keys({"ro", "en"});
  Text t{n["ro"].str(), n["en"].str()};
  if (t.ro.empty() || t.en.empty()) n.fail("both \"ro\" and \"en\" must be non-empty");
  return t;
}

// A file the rubric names, relative to its folder; it must exist.
std::string resolve(const Node& n, const std::string& dir) {
  const std::string rel = n.str();
  if (rel.empty()) n.fail("empty file name");
  fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(dir) / rel;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) n.fail("no such file: " + rel);
  return fs::weakly_canonical(p).string();
}

std::vector<std::string> resolve_all(const Node& n, const std::string& dir) {
  std::vector<std::string> out;
  if (n.json().is_string()) return {resolve(n, dir)};
  for (const Node& f : n.items()) out.push_back(resolve(f, dir));
  return out;
}

compare::Settings settings_from(const Node& where, const json& merged) {
  try {
    compare::Settings s;
    from_json(merged, s);
    return s;
  } catch (const compare::SettingsError& e) {
    where.fail(e.what());
  }
}

// Rubric-wide comparison defaults with the criterion's own keys over them.
json merged_compare(const json& defaults, const std::optional<Node>& own) {
  json m = defaults;
  if (own) {
    own->expect_object();
    m.merge_patch(own->json());
  }
  return m;
}

CreditCurve curve(const Node& n) {
  n.expect_keys({"metric", "points"});
  CreditCurve c;
  c.metric = n["metric"].str();
  static const std::set<std::string> metrics = {"mismatch_ratio", "aligned_mismatch_ratio", "ssim",
                                                "flip_mean", "iou"};
  if (!metrics.count(c.metric))
    n["metric"].fail("\"" + c.metric +
                     "\": one of mismatch_ratio, aligned_mismatch_ratio, ssim, flip_mean, iou");
  for (const Node& p : n["points"].items()) {
    if (!p.json().is_array() || p.json().size() != 2) p.fail("expected [metric value, fraction]");
    c.points.emplace_back(p.at(0).number(-1e9, 1e9), p.at(1).number(0, 1));
  }
  if (c.points.size() < 2) n["points"].fail("a curve needs at least two points");
  for (std::size_t i = 1; i < c.points.size(); ++i)
    if (c.points[i].first == c.points[i - 1].first)
      n["points"].at(i).fail("two points at the same metric value");
  std::sort(c.points.begin(), c.points.end());
  return c;
}

BehaviourSpec::Kind behaviour_kind(const Node& n) {
  static const std::map<std::string, BehaviourSpec::Kind> kinds = {
      {"moved", BehaviourSpec::Kind::moved},         {"still", BehaviourSpec::Kind::still},
      {"differs", BehaviourSpec::Kind::differs},     {"same", BehaviourSpec::Kind::same},
      {"colours", BehaviourSpec::Kind::colours},     {"covers", BehaviourSpec::Kind::covers},
      {"aspect", BehaviourSpec::Kind::aspect},       {"colour_at", BehaviourSpec::Kind::colour_at},
      {"components", BehaviourSpec::Kind::components}, {"shaded", BehaviourSpec::Kind::shaded},
      {"area_ratio", BehaviourSpec::Kind::area_ratio}, {"fills", BehaviourSpec::Kind::fills}};
  auto it = kinds.find(n.str());
  if (it == kinds.end()) {
    std::string list;
    for (const auto& [k, v] : kinds) list += (list.empty() ? "" : ", ") + k;
    n.fail("unknown check \"" + n.str() + "\" (one of " + list + ")");
  }
  return it->second;
}

// Which keys each behaviour takes besides the common ones; `a`/`b` are required where listed.
struct BehaviourKeys {
  std::set<std::string> keys;
  bool two_captures;
};
BehaviourKeys behaviour_keys(BehaviourSpec::Kind k) {
  using K = BehaviourSpec::Kind;
  switch (k) {
    case K::moved: return {{"direction", "min_px", "max_px", "max_off_axis_px"}, true};
    case K::still: return {{"max_px"}, true};
    case K::differs: return {{"min_fraction", "min_px"}, true};
    case K::same: return {{}, true};
    case K::colours: return {{"min", "max", "min_px", "min_saturation"}, false};
    case K::covers: return {{"region", "min_fraction", "max_fraction"}, false};
    case K::aspect: return {{"min", "max"}, false};
    case K::colour_at: return {{"point", "rgb", "tolerance"}, false};
    case K::components: return {{"min", "max", "min_px"}, false};
    case K::shaded: return {{"min"}, false};
    case K::area_ratio: return {{"min", "max"}, true};
    case K::fills: return {{"min_fraction", "max_fraction"}, false};
  }
  return {{}, false};
}

BehaviourSpec behaviour(const Node& c, const json& compare_defaults) {
  BehaviourSpec b;
  b.kind = behaviour_kind(c["check"]);
  const BehaviourKeys bk = behaviour_keys(b.kind);
  std::set<std::string> keys = {"id",      "kind",     "title", "points", "feedback",
                                "pitfalls", "check",   "compare"};
  keys.insert(bk.keys.begin(), bk.keys.end());
  if (bk.two_captures) {
    keys.insert({"from", "to"});
    b.a = c["from"].id();
    b.b = c["to"].id();
  } else {
    keys.insert("capture");
    b.a = c["capture"].id();
  }
  c.expect_keys(keys);
  b.settings = settings_from(c, merged_compare(compare_defaults, c.get("compare")));
  b.settings.evidence = false;
  if (auto d = c.get("direction")) {
    b.direction = d->str();
    static const std::set<std::string> dirs = {"up", "down", "left", "right", "any"};
    if (!dirs.count(b.direction)) d->fail("one of up, down, left, right, any");
  }
  b.min_px = c.number_or("min_px", b.kind == BehaviourSpec::Kind::differs ? 50 : 1, 0, 1e7);
  b.max_px = c.number_or("max_px", b.kind == BehaviourSpec::Kind::still ? 2 : 1e9, 0, 1e9);
  b.max_off_axis_px = c.number_or("max_off_axis_px", -1, 0, 1e6);
  b.min_fraction = c.number_or("min_fraction", b.kind == BehaviourSpec::Kind::differs ? 0.02 : 0,
                               0, 1);
  b.max_fraction = c.number_or("max_fraction", 1, 0, 1);
  if (b.min_fraction > b.max_fraction) c.fail("min_fraction is above max_fraction");
  b.min = c.number_or("min", 0, 0, 1e9);
  b.max = c.number_or("max", 1e9, 0, 1e9);
  if (b.min > b.max) c.fail("min is above max");
  if (b.kind == BehaviourSpec::Kind::colours) b.min_px = c.number_or("min_px", 100, 1, 1e7);
  if (b.kind == BehaviourSpec::Kind::components) b.min_px = c.number_or("min_px", 30, 1, 1e7);
  if (b.kind == BehaviourSpec::Kind::shaded) b.min = c.number_or("min", 16, 1, 256);
  b.min_saturation = c.number_or("min_saturation", 0.25, 0, 1);
  if (auto r = c.get("region")) {
    if (!r->json().is_array() || r->json().size() != 4) r->fail("expected [x0, y0, x1, y1]");
    for (int i = 0; i < 4; ++i) b.region[i] = r->at(i).number(0, 1);
    if (b.region[0] >= b.region[2] || b.region[1] >= b.region[3])
      r->fail("x0 < x1 and y0 < y1 (fractions of the frame, y down)");
  }
  if (auto p = c.get("point")) {
    if (!p->json().is_array() || p->json().size() != 2) p->fail("expected [x, y]");
    for (int i = 0; i < 2; ++i) b.point[i] = p->at(i).number(0, 1);
  }
  if (b.kind == BehaviourSpec::Kind::colour_at) {
    Node rgb = c["rgb"];
    if (!rgb.json().is_array() || rgb.json().size() != 3) rgb.fail("expected [r, g, b]");
    for (int i = 0; i < 3; ++i) b.rgb[i] = rgb.at(i).integer(0, 255);
    if (!c.has("point")) c.fail("colour_at needs \"point\"");
  }
  b.tolerance = c.integer_or("tolerance", 6, 0, 255);
  return b;
}

TraceSpec trace(const Node& c) {
  c.expect_keys({"id", "kind", "title", "points", "feedback", "pitfalls", "at", "require", "forbid",
                 "partial"});
  TraceSpec t;
  if (auto at = c.get("at")) t.at = at->id();
  if (auto r = c.get("require"))
    for (const Node& n : r->items()) t.require.push_back(parse_condition(n, t.at));
  if (auto f = c.get("forbid"))
    for (const Node& n : f->items()) t.forbid.push_back(parse_condition(n, t.at));
  if (t.require.empty() && t.forbid.empty()) c.fail("a trace criterion needs require or forbid");
  t.partial = c.boolean_or("partial", false);
  return t;
}

ImageSpec image(const Node& c, const json& compare_defaults, const std::string& dir) {
  c.expect_keys({"id", "kind", "title", "points", "feedback", "pitfalls", "capture", "compare",
                 "partial"});
  ImageSpec s;
  s.capture = c["capture"].id();
  auto own = c.get("compare");
  s.settings = settings_from(own ? *own : c, merged_compare(compare_defaults, own));
  if (!s.settings.mask.empty()) {
    json m = {{"mask", s.settings.mask}};
    s.mask_path = resolve(Node(m, c.file(), c.path() + ".compare")["mask"], dir);
  }
  if (auto p = c.get("partial")) s.partial = curve(*p);
  return s;
}

Criterion criterion(const Node& c, const json& compare_defaults, const std::string& dir) {
  Criterion k;
  k.where = c.path();
  k.id = c["id"].id();
  k.title = text(c["title"]);
  if (auto f = c.get("feedback")) k.feedback = text(*f);
  k.points = c["points"].number(0, 1000);
  if (auto p = c.get("pitfalls")) {
    k.pitfalls = p->strings();
    for (std::size_t i = 0; i < k.pitfalls.size(); ++i)
      if (!pitfall_known(k.pitfalls[i]))
        (p->json().is_array() ? p->at(i) : *p)
            .fail("unknown pitfall \"" + k.pitfalls[i] + "\" (" + pitfall_names() + ")");
  }
  const std::string kind = c["kind"].str();
  if (kind == "runs") {
    c.expect_keys({"id", "kind", "title", "points", "feedback", "pitfalls"});
    k.spec = RunsSpec{};
  } else if (kind == "image") {
    k.spec = image(c, compare_defaults, dir);
  } else if (kind == "trace") {
    k.spec = trace(c);
  } else if (kind == "behaviour") {
    k.spec = behaviour(c, compare_defaults);
  } else {
    c["kind"].fail("unknown kind \"" + kind + "\" (runs, image, trace, behaviour)");
  }
  return k;
}

Scenario scenario(const Node& s, const std::string& dir) {
  s.expect_keys({"id", "script", "script_file"});
  Scenario sc;
  sc.id = s["id"].id();
  json script_json;
  std::optional<Node> where;
  if (auto f = s.get("script_file")) {
    const std::string p = resolve(*f, dir);
    try {
      script_json = json::parse(read_text(p, f->str()));
    } catch (const json::exception& e) {
      f->fail(std::string("not JSON: ") + e.what());
    }
    where = f;
  } else {
    where = s["script"];
    script_json = where->json();
  }
  if (s.has("script") && s.has("script_file")) s.fail("give script or script_file, not both");
  try {
    sc.script = script::parse(script_json);
  } catch (const std::exception& e) {
    where->fail(e.what());
  }
  for (const script::Step& st : sc.script.steps)
    if (auto* c = std::get_if<script::Capture>(&st)) sc.captures.push_back(c->name);
  if (sc.captures.empty()) where->fail("the script takes no capture");
  return sc;
}

Variant variant(const Node& v, const std::string& dir, const std::set<std::string>& criteria) {
  v.expect_keys({"files", "loses", "note"});
  Variant out;
  out.where = v.path();
  out.files = resolve_all(v["files"], dir);
  out.note = v.str_or("note", "");
  if (auto l = v.get("loses")) {
    out.loses = l->strings();
    for (std::size_t i = 0; i < out.loses.size(); ++i)
      if (!criteria.count(out.loses[i]))
        (l->json().is_array() ? l->at(i) : *l).fail("no criterion \"" + out.loses[i] + "\"");
  }
  return out;
}

// A capture named by a criterion (or one of its conditions) must be taken by some scenario.
void check_capture(const Rubric& r, const Node& where, const std::string& name) {
  if (!name.empty() && r.scenario_of(name) < 0)
    where.fail("no scenario captures \"" + name + "\"");
}

void check_condition_captures(const Rubric& r, const Node& crit, const Condition& c) {
  if (!c.at.empty() && r.scenario_of(c.at) < 0)
    throw RubricError(crit.file() + ": " + c.where + ": no scenario captures \"" + c.at + "\"");
  for (const Condition& ch : c.children) check_condition_captures(r, crit, ch);
}

std::string sha256_files(const std::vector<std::string>& paths) {
  Sha256 h;
  for (const std::string& p : paths) h.field(fs::path(p).filename().string()).file(p);
  return h.hex();
}

}  // namespace

double CreditCurve::at(double value) const {
  if (value <= points.front().first) return points.front().second;
  if (value >= points.back().first) return points.back().second;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const auto& [x1, y1] = points[i];
    if (value <= x1) {
      const auto& [x0, y0] = points[i - 1];
      return y0 + (y1 - y0) * (value - x0) / (x1 - x0);
    }
  }
  return points.back().second;
}

const char* Criterion::kind() const {
  switch (spec.index()) {
    case 0: return "runs";
    case 1: return "image";
    case 2: return "trace";
    default: return "behaviour";
  }
}

int Rubric::scenario_of(const std::string& capture) const {
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    for (const std::string& c : scenarios[i].captures)
      if (c == capture) return static_cast<int>(i);
  return -1;
}

Rubric load_rubric(const std::string& path, const std::string& file_label) {
  json j;
  try {
    j = json::parse(read_text(path, file_label), nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw RubricError(file_label + ": not valid JSON: " + e.what());
  }
  const Node top(j, file_label);
  top.expect_keys({"id", "lab", "title", "statement", "kind", "submission", "assets", "reference",
                   "scenarios", "compare", "criteria", "points", "policy", "variants"});
  Rubric r;
  r.file = file_label;
  r.path = fs::weakly_canonical(path).string();
  r.dir = fs::path(r.path).parent_path().string();
  r.id = top["id"].str();
  // The id is the file's place: rubrics/lab02/app3-pixels.json is lab02/app3-pixels.
  std::string expected_id = file_label;
  if (expected_id.size() > 5 && expected_id.ends_with(".json"))
    expected_id.resize(expected_id.size() - 5);
  if (r.id != expected_id) top["id"].fail("\"" + r.id + "\" but the file says " + expected_id);
  r.lab = top["lab"].integer(1, 12);
  r.title = text(top["title"]);
  r.statement = text(top["statement"]);
  r.kind = top.str_or("kind", "glaux");
  if (r.kind != "glaux" && r.kind != "vrml") top["kind"].fail("glaux or vrml");
  if (auto s = top.get("submission")) {
    s->expect_keys({"files", "max_files"});
    if (auto f = s->get("files")) r.expected_files = f->strings();
    r.max_files = s->integer_or("max_files", 20, 1, 100);
  }
  if (auto a = top.get("assets")) r.assets = resolve_all(*a, r.dir);
  r.reference = resolve_all(top["reference"], r.dir);
  r.policy = top.str_or("policy", "best");
  if (r.policy != "best" && r.policy != "last") top["policy"].fail("best or last");

  std::set<std::string> scenario_ids, capture_names;
  for (const Node& s : top["scenarios"].items()) {
    Scenario sc = scenario(s, r.dir);
    if (!scenario_ids.insert(sc.id).second) s["id"].fail("two scenarios named \"" + sc.id + "\"");
    for (const std::string& c : sc.captures)
      if (!capture_names.insert(c).second)
        s.fail("capture \"" + c + "\" is taken by two scenarios: criteria could not tell which");
    r.scenarios.push_back(std::move(sc));
  }
  if (r.scenarios.empty()) top["scenarios"].fail("at least one scenario");

  json compare_defaults = json::object();
  if (auto c = top.get("compare")) {
    settings_from(*c, c->json());  // reject a bad default even if every criterion overrides it
    compare_defaults = c->json();
  }
  std::set<std::string> ids;
  double sum = 0;
  for (const Node& c : top["criteria"].items()) {
    Criterion k = criterion(c, compare_defaults, r.dir);
    if (!ids.insert(k.id).second) c["id"].fail("two criteria named \"" + k.id + "\"");
    if (auto* im = std::get_if<ImageSpec>(&k.spec)) check_capture(r, c["capture"], im->capture);
    if (auto* b = std::get_if<BehaviourSpec>(&k.spec)) {
      check_capture(r, c.has("from") ? c["from"] : c["capture"], b->a);
      if (c.has("to")) check_capture(r, c["to"], b->b);
    }
    if (auto* t = std::get_if<TraceSpec>(&k.spec)) {
      if (c.has("at")) check_capture(r, c["at"], t->at);
      for (const Condition& cond : t->require) check_condition_captures(r, c, cond);
      for (const Condition& cond : t->forbid) check_condition_captures(r, c, cond);
    }
    sum += k.points;
    r.criteria.push_back(std::move(k));
  }
  if (r.criteria.empty()) top["criteria"].fail("at least one criterion");
  r.points = top["points"].number(0.01, 10000);
  if (std::abs(sum - r.points) > 1e-6)
    top["criteria"].fail("the points add up to " + num(sum, Lang::en) + ", the rubric's \"points\" says " +
                         num(r.points, Lang::en));
  if (std::count_if(r.criteria.begin(), r.criteria.end(),
                    [](const Criterion& k) { return k.spec.index() == 0; }) > 1)
    top["criteria"].fail("more than one runs criterion");

  if (auto v = top.get("variants"))
    for (const Node& n : v->items()) r.variants.push_back(variant(n, r.dir, ids));

  std::vector<std::string> named = {r.path};
  named.insert(named.end(), r.reference.begin(), r.reference.end());
  named.insert(named.end(), r.assets.begin(), r.assets.end());
  if (auto s = top.get("scenarios"))
    for (const Node& sc : s->items())
      if (auto f = sc.get("script_file")) named.push_back(resolve(*f, r.dir));
  r.version = sha256_files(named);
  return r;
}

std::vector<Rubric> load_all(const std::string& root) {
  std::vector<Rubric> out;
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw RubricError(root + ": no rubrics folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    if (e.path().string().ends_with(".golden.json")) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files)
    out.push_back(load_rubric(p.string(), fs::relative(p, root).generic_string()));
  std::sort(out.begin(), out.end(), [](const Rubric& a, const Rubric& b) { return a.id < b.id; });
  return out;
}

std::optional<Rubric> find_rubric(const std::string& root, const std::string& id) {
  // An id is labNN/name: never a path that leaves the folder.
  if (id.empty() || id.size() > 64 || id.find("..") != std::string::npos || id.front() == '/')
    return std::nullopt;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '-' || c == '_'))
      return std::nullopt;
  const fs::path p = fs::path(root) / (id + ".json");
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  return load_rubric(p.string(), id + ".json");
}

}  // namespace glgrade::grade

namespace glgrade::grade {
std::string default_rubrics_dir() {
  if (const char* r = std::getenv("GLGRADE_RUBRICS"); r && *r) return r;
  return GLGRADE_SOURCE_RUBRICS;
}
}  // namespace glgrade::grade
