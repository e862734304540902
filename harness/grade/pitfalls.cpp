#include "pitfalls.h"

#include <algorithm>
#include <map>
#include <set>

namespace glgrade::grade {
using nlohmann::json;

namespace {

struct Pitfall {
  Text rule;
};

const std::map<std::string, Pitfall>& catalogue() {
  static const std::map<std::string, Pitfall> c = {
      {"transform_order",
       {{"Atenție la ordinea transformărilor: ordinea în care se apelează funcțiile de "
         "transformare este inversă ordinii logice în care se aplică (ultima apelată se aplică "
         "prima obiectului).",
         "Mind the order of transformations: the functions are called in the reverse of the "
         "logical order in which they apply (the last one called is applied to the object "
         "first)."}}},
      {"begin_end",
       {{"Între glBegin și glEnd au efect numai glVertex, glColor, glNormal și glTexCoord "
         "(și câteva asemenea lor): transformările și glEnable se apelează în afara lor.",
         "Only glVertex, glColor, glNormal and glTexCoord (and a few like them) act between "
         "glBegin and glEnd: call transformations and glEnable outside them."}}},
      {"view_volume_depth",
       {{"Volumul de vizualizare trebuie să fie suficient de adânc pe axa z (glOrtho/"
         "glFrustum/gluPerspective), altfel obiectele sunt decupate.",
         "The view volume must be deep enough along z (glOrtho/glFrustum/gluPerspective), or "
         "objects are clipped."}}},
      {"depth_test",
       {{"Testul de adâncime cere trei pași: AUX_DEPTH în auxInitDisplayMode, "
         "glEnable(GL_DEPTH_TEST) și golirea bufferului de adâncime cu "
         "glClear(... | GL_DEPTH_BUFFER_BIT) la fiecare cadru.",
         "Depth testing needs three steps: AUX_DEPTH in auxInitDisplayMode, "
         "glEnable(GL_DEPTH_TEST), and clearing the depth buffer with "
         "glClear(... | GL_DEPTH_BUFFER_BIT) every frame."}}},
      {"color_material",
       {{"Sub iluminare glColor nu are efect decât dacă este activat GL_COLOR_MATERIAL "
         "(glEnable(GL_COLOR_MATERIAL), glColorMaterial).",
         "Under lighting glColor has no effect unless GL_COLOR_MATERIAL is enabled "
         "(glEnable(GL_COLOR_MATERIAL), glColorMaterial)."}}},
      {"normals",
       {{"Iluminarea are nevoie de normale: dați glNormal pentru fețele construite cu glBegin.",
         "Lighting needs normals: give glNormal for faces built with glBegin."}}},
      {"texture_pow2",
       {{"Dimensiunile unei texturi trebuie să fie puteri ale lui 2 (64, 128, 256...).",
         "Texture sizes must be powers of two (64, 128, 256...)."}}},
  };
  return c;
}

// What all the runs together show.
struct Seen {
  std::set<std::string> enabled;  // at any capture
  std::map<std::string, long long> calls, clear_bits;
  bool depth_window = false, window_known = false;
  std::set<std::string> errors;  // GL error flags seen at captures
  std::vector<std::pair<int, int>> textures;  // (width, height) of bound 2D textures
  bool any_capture = false;
};

Seen seen(const std::vector<const json*>& runs) {
  Seen s;
  auto add_counts = [](std::map<std::string, long long>& to, const json& from) {
    if (!from.is_object()) return;
    for (auto it = from.begin(); it != from.end(); ++it)
      to[it.key()] = std::max(to[it.key()], it->get<long long>());
  };
  for (const json* r : runs) {
    if (!r) continue;
    if (r->contains("trace")) {
      add_counts(s.calls, (*r)["trace"].value("calls", json::object()));
      add_counts(s.clear_bits, (*r)["trace"].value("clear_bits", json::object()));
    }
    if (r->contains("window") && (*r)["window"].contains("display_mode")) {
      s.window_known = true;
      s.depth_window = s.depth_window || (*r)["window"]["display_mode"].value("depth", false);
    }
    for (const json& c : r->value("captures", json::array())) {
      if (!c.contains("state")) continue;
      const json& st = c["state"];
      s.any_capture = true;
      for (const json& e : st.value("enabled", json::array())) s.enabled.insert(e.get<std::string>());
      const std::string err = st.value("error", "GL_NO_ERROR");
      if (err != "GL_NO_ERROR") s.errors.insert(err);
      if (st.contains("texture") && st["texture"].value("binding_2d", 0) >= 0) {
        const int w = st["texture"].value("width", 0), h = st["texture"].value("height", 0);
        if (w > 0 || h > 0) s.textures.emplace_back(w, h);
      }
    }
  }
  return s;
}

long long called(const Seen& s, std::initializer_list<const char*> prefixes) {
  long long n = 0;
  for (const auto& [name, count] : s.calls)
    for (const char* p : prefixes)
      if (name.rfind(p, 0) == 0) n += count;
  return n;
}

bool pow2(int v) { return v > 0 && (v & (v - 1)) == 0; }

std::optional<Text> depth_test(const Seen& s) {
  Text missing;
  if (s.window_known && !s.depth_window)
    missing = Text::join(missing, {"fereastra nu are buffer de adâncime: lipsește AUX_DEPTH din "
                                   "auxInitDisplayMode",
                                   "the window has no depth buffer: AUX_DEPTH is missing from "
                                   "auxInitDisplayMode"}, "; ");
  if (s.any_capture && !s.enabled.count("GL_DEPTH_TEST"))
    missing = Text::join(missing, {"GL_DEPTH_TEST nu este activat niciodată (glEnable)",
                                   "GL_DEPTH_TEST is never enabled (glEnable)"}, "; ");
  if (!s.clear_bits.count("GL_DEPTH_BUFFER_BIT"))
    missing = Text::join(missing, {"bufferul de adâncime nu este golit niciodată (glClear fără "
                                   "GL_DEPTH_BUFFER_BIT)",
                                   "the depth buffer is never cleared (glClear without "
                                   "GL_DEPTH_BUFFER_BIT)"}, "; ");
  if (missing.empty()) return std::nullopt;
  return Text{"Testul de adâncime: " + missing.ro + ".", "Depth test: " + missing.en + "."};
}

std::optional<Text> color_material(const Seen& s) {
  if (!s.enabled.count("GL_LIGHTING")) return std::nullopt;
  if (s.enabled.count("GL_COLOR_MATERIAL")) return std::nullopt;
  if (called(s, {"glColor"}) == 0) return std::nullopt;
  return Text{"Culorile date cu glColor nu se schimbă sub iluminare: activați "
              "GL_COLOR_MATERIAL (glEnable(GL_COLOR_MATERIAL)) sau folosiți glMaterial.",
              "Colours given with glColor do not change under lighting: enable "
              "GL_COLOR_MATERIAL (glEnable(GL_COLOR_MATERIAL)) or use glMaterial."};
}

std::optional<Text> normals(const Seen& s) {
  if (!s.enabled.count("GL_LIGHTING")) return std::nullopt;
  if (called(s, {"glNormal"}) > 0) return std::nullopt;
  if (called(s, {"glVertex", "glEvalMesh", "glEvalCoord"}) == 0) return std::nullopt;
  return Text{"Iluminarea este activată, dar programul nu dă nicio normală (glNormal): fețele "
              "construite cu glBegin apar uniform luminate.",
              "Lighting is on, but the program gives no normal (glNormal): faces built with "
              "glBegin look evenly lit."};
}

std::optional<Text> texture_pow2(const Seen& s) {
  for (const auto& [w, h] : s.textures)
    if (!pow2(w) || !pow2(h))
      return Text{"Textura are " + std::to_string(w) + "×" + std::to_string(h) +
                      " texeli: dimensiunile trebuie să fie puteri ale lui 2.",
                  "The texture is " + std::to_string(w) + "×" + std::to_string(h) +
                      " texels: its sizes must be powers of two."};
  return std::nullopt;
}

std::optional<Text> begin_end(const Seen& s) {
  if (!s.errors.count("GL_INVALID_OPERATION")) return std::nullopt;
  return Text{"GL a semnalat GL_INVALID_OPERATION: de obicei o funcție apelată între glBegin și "
              "glEnd unde nu are voie (o transformare, glEnable...).",
              "GL reported GL_INVALID_OPERATION: usually a function called between glBegin and "
              "glEnd where it is not allowed (a transformation, glEnable...)."};
}

}  // namespace

bool pitfall_known(const std::string& name) { return catalogue().count(name) > 0; }

std::string pitfall_names() {
  std::string s;
  for (const auto& [k, v] : catalogue()) s += (s.empty() ? "" : ", ") + k;
  return s;
}

Text pitfall_rule(const std::string& name) {
  auto it = catalogue().find(name);
  return it == catalogue().end() ? Text{} : it->second.rule;
}

std::optional<Text> pitfall_feedback(const std::string& name, const std::vector<const json*>& runs) {
  const Seen s = seen(runs);
  if (name == "depth_test") return depth_test(s);
  if (name == "color_material") return color_material(s);
  if (name == "normals") return normals(s);
  if (name == "texture_pow2") {
    if (s.textures.empty()) return pitfall_rule(name);
    return texture_pow2(s);
  }
  if (name == "begin_end") {
    if (auto t = begin_end(s)) return t;
    return pitfall_rule(name);
  }
  return pitfall_rule(name);  // transform_order, view_volume_depth: the trace cannot tell
}

std::vector<std::pair<std::string, Text>> proven_pitfalls(const std::vector<const json*>& runs) {
  const Seen s = seen(runs);
  std::vector<std::pair<std::string, Text>> out;
  if (auto t = begin_end(s)) out.emplace_back("begin_end", *t);
  if (auto t = color_material(s)) out.emplace_back("color_material", *t);
  if (auto t = normals(s)) out.emplace_back("normals", *t);
  if (auto t = texture_pow2(s)) out.emplace_back("texture_pow2", *t);
  return out;
}

}  // namespace glgrade::grade
