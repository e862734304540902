#include "conditions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <set>

namespace glgrade::grade {
using nlohmann::json;
using K = Condition::Kind;

namespace {

const std::set<std::string> kBeginModes = {
    "GL_POINTS",         "GL_LINES",        "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",     "GL_QUAD_STRIP", "GL_POLYGON"};
const std::set<std::string> kClearBits = {"GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT",
                                          "GL_ACCUM_BUFFER_BIT", "GL_STENCIL_BUFFER_BIT"};
// The top-level keys of the state snapshot (harness/runtime/trace/snapshot.cpp).
const std::set<std::string> kStateKeys = {
    "error",         "enabled",      "lights",         "clip_planes",    "depth",
    "cull_face_mode", "front_face",  "polygon_mode",   "shade_model",    "blend",
    "light_model",   "material",     "color_material", "current_color",  "matrices",
    "matrix_mode",   "viewport",     "clear_color",    "texture",        "point_size",
    "line_width"};
const std::set<std::string> kWindowKeys = {"double", "depth", "depth_bits", "stencil", "accum",
                                           "alpha"};

std::string list(const std::vector<std::string>& names, const char* sep = ", ") {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : sep) + ("`" + n + "`");
  return s;
}

std::vector<std::string> names_of(const Node& n, const char* what,
                                  const std::function<bool(const std::string&)>& valid) {
  std::vector<std::string> names = n.strings();
  if (names.empty()) n.fail(std::string("name at least one ") + what);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!valid(names[i]))
      (n.json().is_array() ? n.at(i) : n).fail("\"" + names[i] + "\" is not a " + what);
  return names;
}

bool gl_function(const std::string& s) {
  static const std::regex re("(gl|glu|aux)[A-Z][A-Za-z0-9_]*");
  return std::regex_match(s, re);
}
bool gl_token(const std::string& s) {
  static const std::regex re("GL_[A-Z0-9_]+");
  return std::regex_match(s, re);
}

// The value at a dotted path of the snapshot ("depth.func", "texture.wrap_s"), or null. A number
// indexes an array: "lights.GL_LIGHT0.position.3" is w (0 directional, 1 positional).
const json* at_path(const json& root, const std::string& path) {
  const json* v = &root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (v->is_array() && !key.empty() && key.size() < 6 &&
        std::all_of(key.begin(), key.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
      const std::size_t i = std::stoul(key);
      if (i >= v->size()) return nullptr;
      v = &(*v)[i];
      if (dot == std::string::npos) break;
      start = dot + 1;
      continue;
    }
    if (!v->is_object() || !v->contains(key)) return nullptr;
    v = &(*v)[key];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}

bool value_matches(const json& got, const json& want, double tol) {
  if (got.is_number() && want.is_number())
    return std::abs(got.get<double>() - want.get<double>()) <= tol + 1e-9;
  if (got.is_array() && want.is_array()) {
    if (got.size() != want.size()) return false;
    for (std::size_t i = 0; i < got.size(); ++i)
      if (!value_matches(got[i], want[i], tol)) return false;
    return true;
  }
  return got == want;
}

std::string shown(const json& v) {
  if (v.is_string()) return "`" + v.get<std::string>() + "`";
  std::string s = v.dump();
  return "`" + (s.size() > 80 ? s.substr(0, 77) + "..." : s) + "`";
}

// Where a condition reads: the capture's entry in its scenario's run.json, or null.
const json* capture_entry(const TraceView& v, const std::string& name) {
  const int s = v.rubric ? v.rubric->scenario_of(name) : -1;
  if (s < 0 || s >= static_cast<int>(v.runs.size()) || !v.runs[s]) return nullptr;
  const json& run = *v.runs[s];
  if (!run.contains("captures")) return nullptr;
  for (const json& c : run["captures"])
    if (c.value("name", "") == name) return &c;
  return nullptr;
}

// A count from the trace at `at` (or the most any scenario's run reached by its end).
long long count(const TraceView& v, const std::string& at, const char* table,
                const std::string& name) {
  auto read = [&](const json& trace) -> long long {
    if (!trace.contains(table) || !trace[table].contains(name)) return 0;
    return trace[table][name].get<long long>();
  };
  if (!at.empty()) {
    const json* c = capture_entry(v, at);
    return c && c->contains("trace") ? read((*c)["trace"]) : 0;
  }
  long long most = 0;
  for (const json* r : v.runs)
    if (r && r->contains("trace")) most = std::max(most, read((*r)["trace"]));
  return most;
}

Text at_suffix(const std::string& at) {
  if (at.empty()) return {};
  return {"(la captura `" + at + "`)", "(at capture `" + at + "`)"};
}

Text times(long long n) {
  if (n == 1) return {"o dată", "once"};
  return {"de " + std::to_string(n) + " ori", std::to_string(n) + " times"};
}

ConditionResult counted(const Condition& c, const TraceView& v, const char* table) {
  long long n = 0;
  for (const std::string& name : c.names) n += count(v, c.at, table, name);
  ConditionResult r;
  r.figure = n;
  r.holds = n >= c.min && (!c.max || n <= *c.max);
  // A long list of alternatives (every glVertex variant, every aux solid) is named by its
  // first three: "`glVertex2f` / `glVertex2d` / `glVertex2i` / ... (8 more)".
  Text names{list(c.names, " / "), list(c.names, " / ")};
  if (c.names.size() > 4) {
    const std::vector<std::string> first(c.names.begin(), c.names.begin() + 3);
    const std::string more = std::to_string(c.names.size() - 3);
    names = {list(first, " / ") + " / ... (încă " + more + ")",
             list(first, " / ") + " / ... (" + more + " more)"};
  }
  const Text subject =
      c.kind == K::called  ? names
      : c.kind == K::nodes ? Text{"nodul VRML " + names.ro, "VRML node " + names.en}
                           : Text{"`glBegin` cu " + names.ro, "`glBegin` with " + names.en};
  const Text t = times(n);
  if (c.kind == K::nodes) {
    // Nodes are in the scene, not called: "the scene has 8 `Sphere` nodes, at least 12 expected".
    const std::string k = std::to_string(n);
    r.observed = {n == 0 ? "scena nu are niciun nod " + names.ro
                         : "scena are " + k + (n == 1 ? " nod " : " noduri ") + names.ro,
                  n == 0 ? "the scene has no " + names.en + " node"
                         : "the scene has " + k + " " + names.en + (n == 1 ? " node" : " nodes")};
    if (!r.holds && n < c.min)
      r.observed = {r.observed.ro + ", cel puțin " + std::to_string(c.min) + " așteptate",
                    r.observed.en + ", at least " + std::to_string(c.min) + " expected"};
    if (!r.holds && c.max && n > *c.max)
      r.observed = {r.observed.ro + ", cel mult " + std::to_string(*c.max) + " așteptate",
                    r.observed.en + ", at most " + std::to_string(*c.max) + " expected"};
    return r;
  }
  if (n == 0) {
    r.observed = {subject.ro + " nu este apelat(ă) niciodată", subject.en + " is never called"};
  } else if (n < c.min) {
    r.observed = {subject.ro + " este apelat(ă) " + t.ro + ", cel puțin " + std::to_string(c.min) +
                      " așteptat",
                  subject.en + " is called " + t.en + ", at least " + std::to_string(c.min) +
                      " expected"};
  } else if (c.max && n > *c.max) {
    r.observed = {subject.ro + " este apelat(ă) " + t.ro + ", cel mult " + std::to_string(*c.max) +
                      " așteptat",
                  subject.en + " is called " + t.en + ", at most " + std::to_string(*c.max) +
                      " expected"};
  } else {
    r.observed = {subject.ro + " este apelat(ă) " + t.ro, subject.en + " is called " + t.en};
  }
  r.observed = r.observed + at_suffix(c.at);
  return r;
}

ConditionResult cleared(const Condition& c, const TraceView& v) {
  ConditionResult r;
  r.holds = true;
  json figs = json::object();
  std::vector<std::string> missing;
  for (const std::string& bit : c.names) {
    const long long n = count(v, c.at, "clear_bits", bit);
    figs[bit] = n;
    if (n < c.min) missing.push_back(bit);
  }
  r.figure = figs;
  r.holds = missing.empty();
  if (!r.holds)
    r.observed = {"`glClear` nu golește niciodată " + list(missing),
                  "`glClear` never clears " + list(missing)};
  else
    r.observed = {"`glClear` golește " + list(c.names), "`glClear` clears " + list(c.names)};
  r.observed = r.observed + at_suffix(c.at);
  return r;
}

ConditionResult capability(const Condition& c, const TraceView& v) {
  ConditionResult r;
  const json* cap = capture_entry(v, c.at);
  if (!cap || !cap->contains("state") || !(*cap)["state"].contains("enabled")) {
    r.observed = {"captura `" + c.at + "` lipsește", "capture `" + c.at + "` is missing"};
    return r;
  }
  const json& enabled = (*cap)["state"]["enabled"];
  std::vector<std::string> wrong;
  for (const std::string& n : c.names) {
    const bool on = std::find(enabled.begin(), enabled.end(), json(n)) != enabled.end();
    if (on != (c.kind == K::enabled)) wrong.push_back(n);
  }
  r.figure = enabled;
  r.holds = wrong.empty();
  const bool want_on = c.kind == K::enabled;
  const std::vector<std::string>& shown_names = r.holds ? c.names : wrong;
  const bool is_on = r.holds ? want_on : !want_on;
  r.observed = {list(shown_names) + (is_on ? " activat(ă)" : " nu este activat(ă)") +
                    " la captura `" + c.at + "`",
                list(shown_names) + (is_on ? " enabled" : " not enabled") + " at capture `" +
                    c.at + "`"};
  return r;
}

ConditionResult state(const Condition& c, const TraceView& v) {
  ConditionResult r;
  const json* got = nullptr;
  std::string where_ro, where_en;
  if (c.kind == K::window) {
    for (const json* run : v.runs)
      if (run && run->contains("window")) {
        got = at_path((*run)["window"], "display_mode." + c.path);
        break;
      }
    where_ro = "fereastra (auxInitDisplayMode): `" + c.path + "`";
    where_en = "the window (auxInitDisplayMode): `" + c.path + "`";
  } else {
    const json* cap = capture_entry(v, c.at);
    if (cap && cap->contains("state")) got = at_path((*cap)["state"], c.path);
    where_ro = "`" + c.path + "` la captura `" + c.at + "`";
    where_en = "`" + c.path + "` at capture `" + c.at + "`";
  }
  std::string want;
  for (const json& w : c.values) want += (want.empty() ? "" : " / ") + shown(w);
  if (!got) {
    r.observed = {where_ro + " nu a putut fi citit", where_en + " could not be read"};
    return r;
  }
  r.figure = *got;
  r.holds = std::any_of(c.values.begin(), c.values.end(),
                        [&](const json& w) { return value_matches(*got, w, c.tolerance); });
  if (r.holds)
    r.observed = {where_ro + " este " + shown(*got), where_en + " is " + shown(*got)};
  // A tolerance is part of what is expected: "expected `1.6` ± 1.45", not "expected `1.6`".
  const Text within = c.tolerance > 0 ? Text{" ± " + num(c.tolerance, Lang::ro, 4),
                                             " ± " + num(c.tolerance, Lang::en, 4)}
                                      : Text{};
  if (!r.holds)
    r.observed = {where_ro + " este " + shown(*got) + ", se așteaptă " + want + within.ro,
                  where_en + " is " + shown(*got) + ", expected " + want + within.en};
  if (!r.holds)
    r.forbidden_ok = {where_ro + " este " + shown(*got) + ", nu " + want + within.ro,
                      where_en + " is " + shown(*got) + ", not " + want + within.en};
  return r;
}

std::string sizes_text(const std::vector<int>& sizes) {
  std::string s;
  for (int n : sizes) s += (s.empty() ? "" : ", ") + std::to_string(n);
  return "[" + s + "]";
}

// "6 faces [4, 4, 4, 4, 4, 4], 5 outward, 1 inward".
Text face_set_text(const json& f) {
  const std::string n = std::to_string(f["faces"].get<int>());
  const std::string sizes = sizes_text(f["face_sizes"].get<std::vector<int>>());
  Text t{n + " fețe " + sizes, n + " faces " + sizes};
  if (f["outward"].is_number() && f["inward"].is_number()) {
    const std::string out = std::to_string(f["outward"].get<int>());
    const std::string in = std::to_string(f["inward"].get<int>());
    t.ro += ", " + out + " spre exterior, " + in + " spre interior";
    t.en += ", " + out + " outward, " + in + " inward";
  }
  return t;
}

bool count_matches(const std::optional<int>& want, const json& got) {
  return !want || (got.is_number() && got.get<int>() == *want);
}

ConditionResult face_set(const Condition& c, const TraceView& v) {
  ConditionResult r;
  json seen = json::array();
  for (const json* run : v.runs) {
    if (!run || !run->contains("trace")) continue;
    for (const json& ifs : (*run)["trace"].value("indexed_face_sets", json::array())) {
      std::vector<int> sizes = ifs.value("face_sizes", std::vector<int>{});
      std::sort(sizes.begin(), sizes.end());
      const int faces = ifs.value("faces", 0);
      const json out = ifs.value("outward_faces", json()), in = ifs.value("inward_faces", json());
      seen.push_back({{"faces", faces}, {"face_sizes", sizes}, {"outward", out}, {"inward", in}});
      if ((!c.faces || *c.faces == faces) && (c.face_sizes.empty() || c.face_sizes == sizes) &&
          count_matches(c.outward_faces, out) && count_matches(c.inward_faces, in))
        r.holds = true;
    }
    break;  // a scene is the same in every scenario
  }
  r.figure = seen;
  // "of 6 faces with [4, ...] vertices", "with 5 faces turned outward and 1 inward".
  std::string want, want_ro;
  if (c.faces) want = " of " + std::to_string(*c.faces) + " faces", want_ro = " cu " + std::to_string(*c.faces) + " fețe";
  if (!c.face_sizes.empty()) {
    want += (c.faces ? " with " : " with faces of ") + sizes_text(c.face_sizes) + " vertices";
    want_ro += (c.faces ? " cu " : " cu fețe de ") + sizes_text(c.face_sizes) + " vârfuri";
  }
  if (c.outward_faces || c.inward_faces) {
    std::string en, ro;
    if (c.outward_faces) {
      en = std::to_string(*c.outward_faces) + " faces turned outward";
      ro = std::to_string(*c.outward_faces) + " fețe întoarse spre exterior";
    }
    if (c.inward_faces) {
      const std::string k = std::to_string(*c.inward_faces);
      en += c.outward_faces ? " and " + k + " inward" : k + " faces turned inward";
      ro += c.outward_faces ? " și " + k + " spre interior" : k + " fețe întoarse spre interior";
    }
    want += (want.empty() ? " with " : ", ") + en;
    want_ro += (want_ro.empty() ? " cu " : ", ") + ro;
  }
  Text got;
  for (const json& f : seen) got = Text::join(got, face_set_text(f), "; ");
  if (seen.empty()) got = {"niciunul", "none"};
  r.observed = {"un IndexedFaceSet" + want_ro + (r.holds ? "" : ": scena are " + got.ro),
                "an IndexedFaceSet" + want + (r.holds ? "" : ": the scene has " + got.en)};
  return r;
}

const std::set<std::string> kQuadrics = {"gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"};

bool quadric_matches(const Condition& c, const json& q) {
  const std::string call = q.value("call", "");
  if (std::find(c.names.begin(), c.names.end(), call) == c.names.end()) return false;
  const int slices = q.value("slices", 0);
  if (slices < c.min_slices || slices > c.max_slices) return false;
  if (!c.radii.empty()) {
    const double base = q.value("base", 0.0), top = q.value("top", 0.0);
    const bool zero = base == 0 || top == 0;
    if (c.radii == "equal" && !(base == top && base != 0)) return false;
    if (c.radii == "one_zero" && !(zero && base != top)) return false;
    if (c.radii == "different" && !(!zero && base != top)) return false;
  }
  if (c.inner == "zero" && q.value("inner", 0.0) != 0) return false;
  if (c.inner == "positive" && !(q.value("inner", 0.0) > 0)) return false;
  return true;
}

// "gluCylinder(35, 35, 50, slices 6)": the shape arguments as the student wrote them.
std::string quadric_text(const json& q) {
  auto n = [&](const char* k) { return num(q.value(k, 0.0), Lang::en); };
  const std::string call = q.value("call", "?");
  std::string args;
  if (call == "gluSphere") args = n("radius");
  if (call == "gluCylinder") args = n("base") + ", " + n("top") + ", " + n("height");
  if (call == "gluDisk" || call == "gluPartialDisk") args = n("inner") + ", " + n("outer");
  args += ", slices " + std::to_string(q.value("slices", 0));
  if (call == "gluPartialDisk") args += ", " + n("start") + "°+" + n("sweep") + "°";
  return "`" + call + "(" + args + ")`";
}

Text quadric_shape(const Condition& c) {
  Text t{list(c.names, " / "), list(c.names, " / ")};
  if (c.min_slices == c.max_slices) {
    t.ro += " cu slices = " + std::to_string(c.min_slices);
    t.en += " with slices = " + std::to_string(c.min_slices);
  } else if (c.min_slices > 0 || c.max_slices < (1 << 30)) {
    const std::string lo = std::to_string(c.min_slices), hi = std::to_string(c.max_slices);
    t.ro += c.max_slices < (1 << 30) ? " cu slices între " + lo + " și " + hi
                                     : " cu slices de cel puțin " + lo;
    t.en += c.max_slices < (1 << 30) ? " with slices " + lo + " to " + hi
                                     : " with at least " + lo + " slices";
  }
  if (c.radii == "equal") t.ro += ", raze egale", t.en += ", equal radii";
  if (c.radii == "one_zero") t.ro += ", o rază 0", t.en += ", one radius 0";
  if (c.radii == "different") t.ro += ", raze diferite, nenule", t.en += ", different non-zero radii";
  if (c.inner == "zero") t.ro += ", raza interioară 0", t.en += ", inner radius 0";
  if (c.inner == "positive") t.ro += ", raza interioară > 0", t.en += ", inner radius > 0";
  return t;
}

ConditionResult quadric(const Condition& c, const TraceView& v) {
  auto matching = [&](const json& trace, std::vector<std::string>* drawn) {
    long long n = 0;
    for (const json& q : trace.value("quadrics", json::array())) {
      if (quadric_matches(c, q)) n += q.value("count", 0LL);
      const bool same_call = std::find(c.names.begin(), c.names.end(), q.value("call", "")) !=
                             c.names.end();
      if (drawn && same_call && drawn->size() < 16) drawn->push_back(quadric_text(q));
    }
    return n;
  };
  long long n = 0;
  std::vector<std::string> drawn;
  if (!c.at.empty()) {
    const json* cap = capture_entry(v, c.at);
    if (cap && cap->contains("trace")) n = matching((*cap)["trace"], &drawn);
  } else {
    for (const json* r : v.runs)
      if (r && r->contains("trace")) {
        std::vector<std::string> d;
        const long long k = matching((*r)["trace"], &d);
        if (k >= n) n = k, drawn = d;
      }
  }
  ConditionResult r;
  r.figure = n;
  r.holds = n >= c.min && (!c.max || n <= *c.max);
  const Text shape = quadric_shape(c), t = times(n);
  r.observed = {shape.ro + ": apelat(ă) " + t.ro, shape.en + ": called " + t.en};
  if (n == 0) r.observed = {shape.ro + ": nu este apelat(ă) niciodată", shape.en + ": never called"};
  if (!r.holds && n > 0 && n < c.min)
    r.observed = r.observed + Text{"(cel puțin " + std::to_string(c.min) + " așteptat)",
                                   "(at least " + std::to_string(c.min) + " expected)"};
  if (!r.holds && c.max && n > *c.max)
    r.observed = r.observed + Text{"(cel mult " + std::to_string(*c.max) + " așteptat)",
                                   "(at most " + std::to_string(*c.max) + " expected)"};
  r.observed = r.observed + at_suffix(c.at);
  if (!r.holds && !drawn.empty()) {
    std::string calls;
    for (const std::string& d : drawn) calls += (calls.empty() ? "" : ", ") + d;
    r.observed = Text::join(r.observed, {"programul desenează " + calls,
                                         "the program draws " + calls}, "; ");
  }
  return r;
}

ConditionResult no_error(const Condition& c, const TraceView& v) {
  ConditionResult r;
  const json* cap = capture_entry(v, c.at);
  const std::string err =
      cap && cap->contains("state") ? (*cap)["state"].value("error", "?") : std::string("?");
  r.figure = err;
  r.holds = err == "GL_NO_ERROR";
  if (r.holds)
    r.observed = {"nicio eroare GL până la captura `" + c.at + "`",
                  "no GL error by capture `" + c.at + "`"};
  else
    r.observed = {"GL a semnalat `" + err + "` până la captura `" + c.at + "`",
                  "GL reported `" + err + "` by capture `" + c.at + "`"};
  return r;
}

}  // namespace

Condition parse_condition(const Node& n, const std::string& default_at) {
  n.expect_object();
  static const std::map<std::string, K> kinds = {
      {"called", K::called},     {"begin_mode", K::begin_mode}, {"cleared", K::cleared},
      {"enabled", K::enabled},   {"disabled", K::disabled},     {"state", K::state},
      {"window", K::window},     {"no_gl_error", K::no_gl_error}, {"any_of", K::any_of},
      {"nodes", K::nodes},       {"face_set", K::face_set},     {"quadric", K::quadric},
      {"all_of", K::all_of},     {"none_of", K::none_of}};
  Condition c;
  c.where = n.path();
  std::string key;
  for (const auto& [k, v] : kinds)
    if (n.has(k.c_str())) {
      if (!key.empty()) n.fail("one condition per object: both \"" + key + "\" and \"" + k + "\"");
      key = k;
      c.kind = v;
    }
  if (key.empty())
    n.fail("a condition names one of called, begin_mode, cleared, enabled, disabled, state, "
           "window, no_gl_error, nodes, face_set, quadric, any_of, all_of, none_of");
  std::set<std::string> allowed = {key, "at"};
  c.at = n.has("at") ? n["at"].id() : default_at;
  const Node v = n[key.c_str()];
  switch (c.kind) {
    case K::called:
      c.names = names_of(v, "GL, GLU or aux function name", gl_function);
      allowed.insert({"min", "max"});
      break;
    case K::begin_mode:
      c.names = names_of(v, "glBegin mode", [](const std::string& s) { return kBeginModes.count(s) > 0; });
      allowed.insert({"min", "max"});
      break;
    case K::cleared:
      c.names = names_of(v, "glClear bit", [](const std::string& s) { return kClearBits.count(s) > 0; });
      allowed.insert("min");
      break;
    case K::enabled:
    case K::disabled:
      c.names = names_of(v, "GL capability (GL_...)", gl_token);
      break;
    case K::state:
    case K::window: {
      c.path = v.str();
      const std::string top = c.path.substr(0, c.path.find('.'));
      if (c.kind == K::state && !kStateKeys.count(top))
        v.fail("\"" + c.path + "\": the state snapshot has no \"" + top + "\" (docs/rubrics.md)");
      if (c.kind == K::window && !kWindowKeys.count(c.path))
        v.fail("\"" + c.path + "\": one of double, depth, depth_bits, stencil, accum, alpha");
      allowed.insert({"equals", "one_of", "tolerance"});
      if (n.has("equals") == n.has("one_of")) n.fail("give \"equals\" or \"one_of\"");
      if (n.has("equals"))
        c.values = {n["equals"].json()};
      else
        for (const Node& x : n["one_of"].items()) c.values.push_back(x.json());
      c.tolerance = n.number_or("tolerance", 0, 0, 1e9);
      break;
    }
    case K::no_gl_error:
      if (!v.boolean()) v.fail("write \"no_gl_error\": true");
      break;
    case K::nodes:
      c.names = names_of(v, "VRML node type (Cylinder, IndexedFaceSet...)", [](const std::string& s) {
        return !s.empty() && std::isupper(static_cast<unsigned char>(s[0]));
      });
      allowed.insert({"min", "max"});
      break;
    case K::face_set:
      v.expect_keys({"faces", "face_sizes", "outward_faces", "inward_faces"});
      if (auto f = v.get("faces")) c.faces = f->integer(1, 1 << 20);
      if (auto f = v.get("outward_faces")) c.outward_faces = f->integer(0, 1 << 20);
      if (auto f = v.get("inward_faces")) c.inward_faces = f->integer(0, 1 << 20);
      if (auto sz = v.get("face_sizes"))
        for (const Node& x : sz->items()) c.face_sizes.push_back(x.integer(3, 1 << 20));
      std::sort(c.face_sizes.begin(), c.face_sizes.end());
      if (!c.faces && c.face_sizes.empty() && !c.outward_faces && !c.inward_faces)
        v.fail("give faces, face_sizes, outward_faces and/or inward_faces");
      if (c.faces && !c.face_sizes.empty() && *c.faces != static_cast<int>(c.face_sizes.size()))
        v.fail("faces differs from the number of face_sizes");
      break;
    case K::quadric: {
      c.names = names_of(v, "GLU quadric call (gluSphere, gluCylinder, gluDisk, gluPartialDisk)",
                         [](const std::string& s) { return kQuadrics.count(s) > 0; });
      allowed.insert({"min", "max", "slices", "min_slices", "max_slices", "radii", "inner"});
      if (n.has("slices") && (n.has("min_slices") || n.has("max_slices")))
        n.fail("give \"slices\" or \"min_slices\"/\"max_slices\", not both");
      if (n.has("slices")) c.min_slices = c.max_slices = n["slices"].integer(1, 1 << 20);
      if (n.has("min_slices")) c.min_slices = n["min_slices"].integer(1, 1 << 20);
      if (n.has("max_slices")) c.max_slices = n["max_slices"].integer(1, 1 << 20);
      if (c.max_slices < c.min_slices) n.fail("max_slices is below min_slices");
      const bool cylinders = std::all_of(c.names.begin(), c.names.end(),
                                         [](const std::string& s) { return s == "gluCylinder"; });
      const bool disks = std::all_of(c.names.begin(), c.names.end(), [](const std::string& s) {
        return s == "gluDisk" || s == "gluPartialDisk";
      });
      if (n.has("radii")) {
        c.radii = n["radii"].str();
        if (!cylinders) n["radii"].fail("\"radii\" (base and top) is for gluCylinder only");
        if (c.radii != "equal" && c.radii != "one_zero" && c.radii != "different")
          n["radii"].fail("one of equal, one_zero, different");
      }
      if (n.has("inner")) {
        c.inner = n["inner"].str();
        if (!disks) n["inner"].fail("\"inner\" is for gluDisk and gluPartialDisk only");
        if (c.inner != "zero" && c.inner != "positive") n["inner"].fail("one of zero, positive");
      }
      break;
    }
    case K::any_of:
    case K::all_of:
    case K::none_of:
      for (const Node& ch : v.items()) c.children.push_back(parse_condition(ch, c.at));
      if (c.children.empty()) v.fail("at least one condition");
      break;
  }
  n.expect_keys(allowed);
  if (c.kind == K::called || c.kind == K::begin_mode || c.kind == K::cleared ||
      c.kind == K::nodes || c.kind == K::quadric) {
    c.min = n.integer_or("min", 1, 0, 1 << 30);
    if (n.has("max")) c.max = n["max"].integer(0, 1 << 30);
    if (c.max && *c.max < c.min) n.fail("max is below min");
  }
  const bool reads_state = c.kind == K::enabled || c.kind == K::disabled || c.kind == K::state ||
                           c.kind == K::no_gl_error;
  if (reads_state && c.at.empty())
    n.fail("\"" + key + "\" reads the GL state at a capture: give \"at\" (here or on the criterion)");
  return c;
}

ConditionResult evaluate(const Condition& c, const TraceView& v) {
  switch (c.kind) {
    case K::called: return counted(c, v, "calls");
    case K::begin_mode: return counted(c, v, "begin_modes");
    case K::cleared: return cleared(c, v);
    case K::enabled:
    case K::disabled: return capability(c, v);
    case K::state:
    case K::window: return state(c, v);
    case K::no_gl_error: return no_error(c, v);
    case K::nodes: return counted(c, v, "nodes");
    case K::face_set: return face_set(c, v);
    case K::quadric: return quadric(c, v);
    case K::any_of:
    case K::all_of:
    case K::none_of: {
      ConditionResult r;
      r.figure = json::array();
      std::vector<ConditionResult> kids;
      for (const Condition& ch : c.children) {
        kids.push_back(evaluate(ch, v));
        r.figure.push_back(kids.back().figure);
      }
      auto holds = [](const ConditionResult& k) { return k.holds; };
      if (c.kind == K::any_of) r.holds = std::any_of(kids.begin(), kids.end(), holds);
      if (c.kind == K::all_of) r.holds = std::all_of(kids.begin(), kids.end(), holds);
      if (c.kind == K::none_of) r.holds = std::none_of(kids.begin(), kids.end(), holds);
      // Say what decided it: the failing parts of all_of, every part of a failed any_of, the
      // parts of none_of that hold.
      for (const ConditionResult& k : kids) {
        const bool tell = c.kind == K::any_of ? !r.holds || k.holds
                          : c.kind == K::all_of ? r.holds || !k.holds
                                                 : r.holds ? true : k.holds;
        if (tell) r.observed = Text::join(r.observed, k.observed, "; ");
      }
      return r;
    }
  }
  return {};
}

Text describe(const Condition& c) {
  switch (c.kind) {
    case K::called:
      return {"se apelează " + list(c.names, " / "), "calls " + list(c.names, " / ")};
    case K::begin_mode:
      return {"`glBegin` cu " + list(c.names, " / "), "`glBegin` with " + list(c.names, " / ")};
    case K::cleared:
      return {"glClear cu " + list(c.names), "glClear with " + list(c.names)};
    case K::enabled:
      return {list(c.names) + " activat", list(c.names) + " enabled"};
    case K::disabled:
      return {list(c.names) + " dezactivat", list(c.names) + " disabled"};
    case K::state:
    case K::window:
      return {"`" + c.path + "` = " + shown(c.values.front()),
              "`" + c.path + "` = " + shown(c.values.front())};
    case K::no_gl_error:
      return {"nicio eroare GL", "no GL error"};
    case K::nodes:
      return {"nodul VRML " + list(c.names, " / "), "VRML node " + list(c.names, " / ")};
    case K::face_set:
      return {"un IndexedFaceSet anume", "a given IndexedFaceSet"};
    case K::quadric: {
      const Text shape = quadric_shape(c);
      return {"se desenează " + shape.ro, "draws " + shape.en};
    }
    default: {
      Text t;
      for (const Condition& ch : c.children) t = Text::join(t, describe(ch), "; ");
      return t;
    }
  }
}

}  // namespace glgrade::grade
