#include "script.h"

#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_set>

namespace glgrade::script {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// Bounds keep a hostile or mistyped script from asking for hours of virtual time or a
// gigapixel window; they are far above anything a lab needs.
constexpr int kMaxWindow = 4096;
constexpr int kMaxRepeat = 10000;
constexpr double kMaxMs = 24 * 3600 * 1000.0;
constexpr int kMaxDepth = 8;  // a script nests 4 deep; nlohmann's dump() recurses

// A value as messages show it: at most a short prefix, since a script may hold a megabyte.
std::string shown(const json& v) {
  std::string s = v.dump(-1, ' ', true, json::error_handler_t::replace);
  if (s.size() <= 40) return s;
  return s.substr(0, 32) + "...\" (" + std::to_string(s.size()) + " bytes)";
}

// Before anything reads the script: every string and key within kMaxStringBytes, nesting within
// kMaxDepth. Iterative, as the nesting is what it bounds.
void bound_values(const json& root) {
  struct Item {
    const json* v;
    int depth;
    std::string where;
  };
  std::vector<Item> todo = {{&root, 0, "script"}};
  auto too_long = [](const std::string& str) { return str.size() > kMaxStringBytes; };
  while (!todo.empty()) {
    Item it = std::move(todo.back());
    todo.pop_back();
    if (it.depth > kMaxDepth) fail(it.where, "nested deeper than " + std::to_string(kMaxDepth));
    if (it.v->is_string() && too_long(it.v->get_ref<const std::string&>()))
      fail(it.where,
           "a string longer than " + std::to_string(kMaxStringBytes) + " bytes: " + shown(*it.v));
    if (it.v->is_object()) {
      for (auto e = it.v->begin(); e != it.v->end(); ++e) {
        if (too_long(e.key()))
          fail(it.where, "a field name longer than " + std::to_string(kMaxStringBytes) +
                             " bytes: " + shown(e.key()));
        const bool steps = it.depth == 0 && e.key() == "steps" && e->is_array();
        if (!steps) {
          todo.push_back({&*e, it.depth + 1, it.where});
          continue;
        }
        for (size_t i = 0; i < e->size() && i <= kMaxSteps; ++i)
          todo.push_back({&(*e)[i], it.depth + 2, "step " + std::to_string(i + 1)});
      }
    } else if (it.v->is_array()) {
      for (const json& e : *it.v) todo.push_back({&e, it.depth + 1, it.where});
    }
  }
}

// What each step asks the program to handle (events()); a new kind of step must say.
struct StepEvents {
  double operator()(const Capture&) const { return 0; }  // at_ms waits: counted in events()
  double operator()(const Key& k) const { return k.repeat; }
  double operator()(const Mouse&) const { return 1; }
  double operator()(const Drag& d) const { return d.steps + 2; }
  double operator()(const Idle& i) const { return i.calls; }
  double operator()(const Wait&) const { return 0; }  // counted as time in events()
  double operator()(const Resize&) const { return 1; }
  // The program's own sleeps move the clock; no idle call is made while it settles.
  double operator()(const Settle&) const { return 0; }
};

struct EventCount {
  double asked = 0, waited = 0, last_at = 0;
  void add(const Step& st) {
    asked += std::visit(StepEvents{}, st);
    if (const auto* w = std::get_if<Wait>(&st)) waited += w->ms;
    if (const auto* c = std::get_if<Capture>(&st); c && c->at_ms)
      last_at = std::max(last_at, *c->at_ms);
  }
  double total(double idle_tick_ms) const {
    return asked + std::max(waited, last_at) / idle_tick_ms;
  }
};

int get_int(const json& v, const std::string& where, const char* field, int lo, int hi) {
  if (!v.is_number_integer() && !(v.is_number_float() && std::floor(v.get<double>()) == v))
    fail(where, std::string("\"") + field + "\" must be an integer, got " + shown(v));
  double d = v.get<double>();
  if (d < lo || d > hi)
    fail(where, std::string("\"") + field + "\" must be between " + std::to_string(lo) + " and " +
                    std::to_string(hi) + ", got " + shown(v));
  return static_cast<int>(d);
}

double get_ms(const json& v, const std::string& where, const char* field) {
  if (!v.is_number()) fail(where, std::string("\"") + field + "\" must be a number of ms");
  double d = v.get<double>();
  if (!(d >= 0 && d <= kMaxMs))
    fail(where, std::string("\"") + field + "\" must be between 0 and 86400000 ms");
  return d;
}

void only_keys(const json& o, const std::string& where, std::initializer_list<const char*> keys) {
  for (auto it = o.begin(); it != o.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) fail(where, "unknown field " + shown(it.key()));
  }
}

Button get_button(const json& v, const std::string& where) {
  if (v == "left") return Button::left;
  if (v == "middle") return Button::middle;
  if (v == "right") return Button::right;
  fail(where, "\"button\" must be \"left\", \"middle\" or \"right\", got " + shown(v));
}

std::pair<int, int> get_point(const json& v, const std::string& where, const char* field) {
  if (!v.is_array() || v.size() != 2) fail(where, std::string("\"") + field + "\" must be [x, y]");
  return {get_int(v[0], where, field, -kMaxWindow, kMaxWindow),
          get_int(v[1], where, field, -kMaxWindow, kMaxWindow)};
}

Step parse_step(const json& s, const std::string& where) {
  if (!s.is_object()) fail(where, "a step must be an object, got " + shown(s));
  if (s.contains("capture")) {
    only_keys(s, where + " (capture)", {"capture", "at_ms"});
    const json& n = s["capture"];
    if (!n.is_string() || n.get<std::string>().empty())
      fail(where + " (capture)", "\"capture\" must be a non-empty name");
    std::string name = n.get<std::string>();
    if (name.size() > kMaxCaptureNameBytes)
      fail(where + " (capture)", "a capture name has at most " +
                                     std::to_string(kMaxCaptureNameBytes) + " bytes, got " +
                                     std::to_string(name.size()) + ": " + shown(n));
    for (char c : name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
        fail(where + " (capture)",
             "capture names use only letters, digits, '_', '-' and '.': " + shown(n));
    if (name[0] == '.') fail(where + " (capture)", "a capture name cannot start with '.'");
    Capture c{name, std::nullopt};
    if (s.contains("at_ms")) c.at_ms = get_ms(s["at_ms"], where + " (capture)", "at_ms");
    return c;
  }
  if (s.contains("key")) {
    std::string w = where + " (key)";
    only_keys(s, w, {"key", "repeat"});
    if (!s["key"].is_string()) fail(w, "\"key\" must be a string");
    Key k;
    k.name = s["key"].get<std::string>();
    k.code = key_code(k.name);
    if (k.code < 0)
      fail(w, "unknown key " + shown(k.name) +
                  " (use LEFT, RIGHT, UP, DOWN, ESCAPE, SPACE, RETURN or one character)");
    if (s.contains("repeat")) k.repeat = get_int(s["repeat"], w, "repeat", 1, kMaxRepeat);
    return k;
  }
  if (s.contains("mouse")) {
    std::string w = where + " (mouse)";
    only_keys(s, w, {"mouse", "button", "x", "y"});
    Mouse m;
    if (s["mouse"] == "down")
      m.down = true;
    else if (s["mouse"] == "up")
      m.down = false;
    else
      fail(w, "\"mouse\" must be \"down\" or \"up\", got " + shown(s["mouse"]));
    if (!s.contains("x") || !s.contains("y")) fail(w, "needs \"x\" and \"y\"");
    m.button = s.contains("button") ? get_button(s["button"], w) : Button::left;
    m.x = get_int(s["x"], w, "x", -kMaxWindow, kMaxWindow);
    m.y = get_int(s["y"], w, "y", -kMaxWindow, kMaxWindow);
    return m;
  }
  if (s.contains("drag")) {
    std::string w = where + " (drag)";
    only_keys(s, w, {"drag"});
    const json& d = s["drag"];
    if (!d.is_object()) fail(w, "\"drag\" must be an object");
    only_keys(d, w, {"button", "from", "to", "steps"});
    if (!d.contains("from") || !d.contains("to")) fail(w, "needs \"from\" and \"to\"");
    Drag g;
    g.button = d.contains("button") ? get_button(d["button"], w) : Button::left;
    std::tie(g.from_x, g.from_y) = get_point(d["from"], w, "from");
    std::tie(g.to_x, g.to_y) = get_point(d["to"], w, "to");
    if (d.contains("steps")) g.steps = get_int(d["steps"], w, "steps", 1, kMaxRepeat);
    return g;
  }
  if (s.contains("idle")) {
    only_keys(s, where + " (idle)", {"idle"});
    return Idle{get_int(s["idle"], where + " (idle)", "idle", 0, 1000000)};
  }
  if (s.contains("wait_ms")) {
    only_keys(s, where + " (wait_ms)", {"wait_ms"});
    return Wait{get_ms(s["wait_ms"], where + " (wait_ms)", "wait_ms")};
  }
  if (s.contains("settle")) {
    std::string w = where + " (settle)";
    only_keys(s, w, {"settle"});
    if (!s["settle"].is_object()) fail(w, "\"settle\" must be an object, {\"max_ms\": T}");
    only_keys(s["settle"], w, {"max_ms"});
    Settle st;
    if (s["settle"].contains("max_ms")) st.max_ms = get_ms(s["settle"]["max_ms"], w, "max_ms");
    return st;
  }
  if (s.contains("resize")) {
    std::string w = where + " (resize)";
    only_keys(s, w, {"resize"});
    const json& r = s["resize"];
    if (!r.is_array() || r.size() != 2) fail(w, "\"resize\" must be [width, height]");
    return Resize{get_int(r[0], w, "width", 1, kMaxWindow),
                  get_int(r[1], w, "height", 1, kMaxWindow)};
  }
  std::string first = s.empty() ? "(empty)" : s.begin().key();
  fail(where, "unknown step " + shown(first) +
                  " (expected capture, key, mouse, drag, idle, wait_ms, resize or settle)");
}

}  // namespace

int key_code(const std::string& name) {
  static const std::map<std::string, int> named = {
      {"LEFT", 0x25}, {"UP", 0x26},    {"RIGHT", 0x27},  {"DOWN", 0x28}, {"ESCAPE", 0x1B},
      {"ESC", 0x1B},  {"SPACE", 0x20}, {"RETURN", 0x0D}, {"ENTER", 0x0D}};
  if (auto it = named.find(name); it != named.end()) return it->second;
  if (name.size() == 1 && static_cast<unsigned char>(name[0]) >= 0x20 &&
      static_cast<unsigned char>(name[0]) < 0x7f)
    return static_cast<unsigned char>(name[0]);
  return -1;
}

int button_mask(Button b) {
  switch (b) {
    case Button::left:
      return 1;
    case Button::right:
      return 2;
    case Button::middle:
      return 4;
  }
  return 1;
}

const char* button_name(Button b) {
  switch (b) {
    case Button::left:
      return "left";
    case Button::right:
      return "right";
    case Button::middle:
      return "middle";
  }
  return "left";
}

Script parse(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("script: must be a JSON object");
  bound_values(j);
  only_keys(j, "script", {"window", "steps", "idle_tick_ms", "description"});
  Script s;
  if (j.contains("window")) {
    const json& w = j["window"];
    if (!w.is_object()) fail("script: \"window\"", "must be an object");
    only_keys(w, "script: \"window\"", {"width", "height"});
    if (!w.contains("width") || !w.contains("height"))
      fail("script: \"window\"", "needs \"width\" and \"height\"");
    s.window_width = get_int(w["width"], "script: \"window\"", "width", 1, kMaxWindow);
    s.window_height = get_int(w["height"], "script: \"window\"", "height", 1, kMaxWindow);
  }
  if (j.contains("idle_tick_ms")) {
    s.idle_tick_ms = get_ms(j["idle_tick_ms"], "script", "idle_tick_ms");
    if (s.idle_tick_ms <= 0) fail("script", "\"idle_tick_ms\" must be positive");
  }
  if (!j.contains("steps")) fail("script", "needs \"steps\"");
  if (!j["steps"].is_array()) fail("script", "\"steps\" must be an array");
  if (j["steps"].size() > kMaxSteps)
    fail("script", "more than " + std::to_string(kMaxSteps) + " steps (" +
                       std::to_string(j["steps"].size()) + ")");
  int i = 0;
  std::unordered_set<std::string> names;
  EventCount count;
  size_t resizes = 0;
  for (const json& step : j["steps"]) {
    std::string where = "step " + std::to_string(++i);
    s.steps.push_back(parse_step(step, where));
    // Each capture becomes NAME.png: two of one name would overwrite each other.
    if (const auto* c = std::get_if<Capture>(&s.steps.back())) {
      if (!names.insert(c->name).second)
        fail(where + " (capture)", "the name " + shown(c->name) + " is used twice");
      if (names.size() > kMaxCaptures)
        fail(where + " (capture)",
             "a script has at most " + std::to_string(kMaxCaptures) + " captures");
    }
    if (std::holds_alternative<Resize>(s.steps.back()) && ++resizes > kMaxResizes)
      fail(where, "a script resizes the window at most " + std::to_string(kMaxResizes) + " times");
    count.add(s.steps.back());
    if (count.total(s.idle_tick_ms) > kMaxEvents)
      fail(where, "the script asks for more than " + std::to_string(static_cast<long>(kMaxEvents)) +
                      " events (key presses, mouse events, idle calls, idle ticks waited; "
                      "docs/script.md)");
  }
  // The runner reads the normalised copy under the same bound: it must fit too, or the run
  // would end as the grader's fault after the host accepted the script.
  if (const size_t n = to_json(s).dump().size(); n > kMaxScriptBytes)
    fail("script", "its normalised form is larger than " + std::to_string(kMaxScriptBytes) +
                       " bytes (" + std::to_string(n) + ")");
  return s;
}

Script parse_text(const std::string& text) {
  if (text.size() > kMaxScriptBytes)
    throw std::invalid_argument("script: larger than " + std::to_string(kMaxScriptBytes) +
                                " bytes (" + std::to_string(text.size()) + ")");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // Its "last read" token can be most of the text.
    std::string why = e.what();
    if (why.size() > 200) why = why.substr(0, 200) + "...";
    throw std::invalid_argument("script: not valid JSON: " + why);
  }
  return parse(j);
}

Script default_script() {
  Script s;
  s.steps.push_back(Capture{"initial", std::nullopt});
  return s;
}

double events(const Script& s) {
  EventCount count;
  for (const Step& st : s.steps) count.add(st);
  return count.total(s.idle_tick_ms);
}

json to_json(const Script& s) {
  json j;
  if (s.window_width) j["window"] = {{"width", *s.window_width}, {"height", *s.window_height}};
  j["idle_tick_ms"] = s.idle_tick_ms;
  json steps = json::array();
  for (const Step& st : s.steps) {
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, Capture>) {
            json c = {{"capture", v.name}};
            if (v.at_ms) c["at_ms"] = *v.at_ms;
            steps.push_back(c);
          } else if constexpr (std::is_same_v<T, Key>) {
            steps.push_back({{"key", v.name}, {"repeat", v.repeat}});
          } else if constexpr (std::is_same_v<T, Mouse>) {
            steps.push_back({{"mouse", v.down ? "down" : "up"},
                             {"button", button_name(v.button)},
                             {"x", v.x},
                             {"y", v.y}});
          } else if constexpr (std::is_same_v<T, Drag>) {
            steps.push_back({{"drag",
                              {{"button", button_name(v.button)},
                               {"from", {v.from_x, v.from_y}},
                               {"to", {v.to_x, v.to_y}},
                               {"steps", v.steps}}}});
          } else if constexpr (std::is_same_v<T, Idle>) {
            steps.push_back({{"idle", v.calls}});
          } else if constexpr (std::is_same_v<T, Wait>) {
            steps.push_back({{"wait_ms", v.ms}});
          } else if constexpr (std::is_same_v<T, Settle>) {
            steps.push_back({{"settle", {{"max_ms", v.max_ms}}}});
          } else {
            steps.push_back({{"resize", {v.width, v.height}}});
          }
        },
        st);
  }
  j["steps"] = steps;
  return j;
}

}  // namespace glgrade::script
