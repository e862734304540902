// Cost of the call-trace wrapper: glVertex3f through __wrap_glVertex3f vs. direct, in the same
// run, on an OSMesa context (the student's hottest call in immediate mode).
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "trace.h"
#include "trace_wrap_gl.h"

extern "C" void glgrade_rt_on_flush(int) {}
extern "C" void glgrade_rt_on_color_mask(void) {}
extern "C" void glgrade_rt_clear(unsigned mask) {
  glClear(mask);
}

namespace {
constexpr int kVertices = 300000;
constexpr int kReps = 21;

template <typename F>
double median_ns_per_call(F draw) {
  std::vector<double> t;
  for (int r = 0; r < kReps; ++r) {
    auto a = std::chrono::steady_clock::now();
    draw();
    glFinish();
    auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::nano>(b - a).count() / kVertices);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

int main() {
  std::vector<unsigned char> buf(64 * 64 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 64, 64);
  auto direct = [] {
    glBegin(GL_POINTS);
    for (int i = 0; i < kVertices; ++i) glVertex3f(2.f, 2.f, 2.f);  // clipped: measures calls
    glEnd();
  };
  auto wrapped = [] {
    __wrap_glBegin(GL_POINTS);
    for (int i = 0; i < kVertices; ++i) __wrap_glVertex3f(2.f, 2.f, 2.f);
    __wrap_glEnd();
  };
  for (int warm = 0; warm < 3; ++warm) direct(), wrapped();
  // Interleave so drift (frequency, cache) affects both alike.
  double d = 0, w = 0;
  std::vector<double> ds, ws;
  for (int round = 0; round < 5; ++round) {
    ds.push_back(median_ns_per_call(direct));
    ws.push_back(median_ns_per_call(wrapped));
  }
  std::sort(ds.begin(), ds.end());
  std::sort(ws.begin(), ws.end());
  d = ds[2];
  w = ws[2];
  std::printf("glVertex3f direct  : %.2f ns/call (median)\n", d);
  std::printf("glVertex3f wrapped : %.2f ns/call (median)\n", w);
  std::printf("ratio wrapped/direct: %.3f, overhead %.2f ns/call\n", w / d, w - d);
  std::printf("calls counted: %s\n", glgrade::trace::calls_json()["glVertex3f"].dump().c_str());
  OSMesaDestroyContext(ctx);
}
