#include "trace.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "trace_table.h"

namespace glgrade::trace {
namespace detail {
namespace {

// glBegin's valid modes are the consecutive values GL_POINTS (0) .. GL_POLYGON (9).
constexpr const char* kModeNames[] = {
    "GL_POINTS",         "GL_LINES",        "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",     "GL_QUAD_STRIP", "GL_POLYGON",
};
constexpr unsigned kModeCount = std::size(kModeNames);
std::uint64_t g_mode_counts[kModeCount];
// glClear's buffer bits, counted per bit: "the depth buffer is never cleared" is a lab pitfall.
constexpr struct {
  unsigned bit;
  const char* name;
} kClearBits[] = {{0x4000, "GL_COLOR_BUFFER_BIT"},
                  {0x0100, "GL_DEPTH_BUFFER_BIT"},
                  {0x0200, "GL_ACCUM_BUFFER_BIT"},
                  {0x0400, "GL_STENCIL_BUFFER_BIT"}};
std::uint64_t g_clear_counts[std::size(kClearBits)];
// Invalid modes are rare (a student passing GL_QUAD or a count by mistake): a map is fine here.
std::map<unsigned, std::uint64_t> g_other_modes;

// Each distinct GLU quadric call (kind and shape arguments), in the order first drawn. A lab
// program draws a few dozen shapes, each again at every redraw: a short list, searched linearly.
// Beyond kMaxQuadrics distinct calls (a program drawing shapes of ever-changing sizes) further
// new shapes are only flagged, so the trace stays small.
struct QuadricCall {
  Quadric kind;
  double r1, r2, height;
  int slices, rings;
  double start, sweep;
  std::uint64_t count;
};
constexpr std::size_t kMaxQuadrics = 64;
std::vector<QuadricCall> g_quadrics;
bool g_quadrics_truncated = false;

}  // namespace

void note_quadric(Quadric kind, double r1, double r2, double height, int slices, int rings,
                  double start, double sweep) {
  for (QuadricCall& q : g_quadrics)
    if (q.kind == kind && q.r1 == r1 && q.r2 == r2 && q.height == height && q.slices == slices &&
        q.rings == rings && q.start == start && q.sweep == sweep) {
      ++q.count;
      return;
    }
  if (g_quadrics.size() >= kMaxQuadrics) {
    g_quadrics_truncated = true;
    return;
  }
  g_quadrics.push_back({kind, r1, r2, height, slices, rings, start, sweep, 1});
}

void note_begin(unsigned mode) {
  if (mode < kModeCount) {
    ++g_mode_counts[mode];
  } else {
    ++g_other_modes[mode];
  }
}

void note_clear(unsigned mask) {
  for (std::size_t i = 0; i < std::size(kClearBits); ++i)
    if (mask & kClearBits[i].bit) ++g_clear_counts[i];
}

}  // namespace detail

nlohmann::json calls_json() {
  using namespace detail;
  std::map<std::string, std::uint64_t> by_name;
  for (std::size_t i = 0; i < kFunctionCount; ++i) {
    if (g_counts[i] != 0) by_name[kFunctions[i].reported] += g_counts[i];
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, count] : by_name) out[name] = count;
  return out;
}

nlohmann::json begin_modes_json() {
  using namespace detail;
  nlohmann::json out = nlohmann::json::object();
  for (unsigned m = 0; m < kModeCount; ++m) {
    if (g_mode_counts[m] != 0) out[kModeNames[m]] = g_mode_counts[m];
  }
  for (const auto& [mode, count] : g_other_modes) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", mode);
    out[hex] = count;
  }
  return out;
}

nlohmann::json clear_bits_json() {
  using namespace detail;
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < std::size(kClearBits); ++i)
    if (g_clear_counts[i] != 0) out[kClearBits[i].name] = g_clear_counts[i];
  return out;
}

nlohmann::json quadrics_json() {
  using namespace detail;
  nlohmann::json out = nlohmann::json::array();
  for (const QuadricCall& q : g_quadrics) {
    nlohmann::json j;
    switch (q.kind) {
      case Quadric::sphere:
        j = {{"call", "gluSphere"}, {"radius", q.r1}, {"slices", q.slices}, {"stacks", q.rings}};
        break;
      case Quadric::cylinder:
        j = {{"call", "gluCylinder"}, {"base", q.r1},        {"top", q.r2},
             {"height", q.height},    {"slices", q.slices}, {"stacks", q.rings}};
        break;
      case Quadric::disk:
        j = {{"call", "gluDisk"}, {"inner", q.r1}, {"outer", q.r2}, {"slices", q.slices},
             {"loops", q.rings}};
        break;
      case Quadric::partial_disk:
        j = {{"call", "gluPartialDisk"}, {"inner", q.r1},     {"outer", q.r2},
             {"slices", q.slices},       {"loops", q.rings}, {"start", q.start},
             {"sweep", q.sweep}};
        break;
    }
    j["count"] = q.count;
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json summary_json() {
  nlohmann::json j = {{"calls", calls_json()}, {"begin_modes", begin_modes_json()},
                      {"clear_bits", clear_bits_json()}, {"quadrics", quadrics_json()}};
  if (detail::g_quadrics_truncated) j["quadrics_truncated"] = true;
  return j;
}

void reset() {
  using namespace detail;
  std::fill(std::begin(g_clear_counts), std::end(g_clear_counts), 0);
  std::fill(std::begin(g_counts), std::end(g_counts), 0);
  std::fill(std::begin(g_mode_counts), std::end(g_mode_counts), 0);
  g_other_modes.clear();
  g_quadrics.clear();
  g_quadrics_truncated = false;
}

std::vector<std::string> unexported_wrappers() {
  std::vector<std::string> missing;
  for (const auto& f : detail::kFunctions) {
    std::string symbol = std::string("__wrap_") + f.symbol;
    if (dlsym(RTLD_DEFAULT, symbol.c_str()) == nullptr) missing.push_back(f.symbol);
  }
  return missing;
}

}  // namespace glgrade::trace
