// The cost of parse_text() on the largest script docs/script.md allows (10 000 steps, 256 of
// them captures), against the JSON parse of the same text alone, in the same run: the checks
// (bounds, unique names, the event budget) must stay linear, a small factor over reading JSON.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "script/script.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 21;
  json steps = json::array();
  for (size_t i = 0; i < glgrade::script::kMaxSteps; ++i) {
    if (i % (glgrade::script::kMaxSteps / glgrade::script::kMaxCaptures) == 0 &&
        i / (glgrade::script::kMaxSteps / glgrade::script::kMaxCaptures) <
            glgrade::script::kMaxCaptures)
      steps.push_back({{"capture", "capture_number_" + std::to_string(i)}});
    else
      steps.push_back({{"key", "LEFT"}, {"repeat", 2}});
  }
  const std::string text = json{{"steps", steps}}.dump();
  std::vector<double> json_ms, script_ms;
  size_t sink = 0;
  for (int r = 0; r < reps; ++r) {  // interleaved
    auto t0 = Clock::now();
    sink += json::parse(text).size();
    auto t1 = Clock::now();
    sink += glgrade::script::parse_text(text).steps.size();
    auto t2 = Clock::now();
    json_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    script_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  std::printf("script of %zu steps, %zu bytes, %d repetitions (%zu)\n", glgrade::script::kMaxSteps,
              text.size(), reps, sink);
  std::printf("json::parse           median %8.2f ms\n", median(json_ms));
  std::printf("script::parse_text    median %8.2f ms  (%.2fx)\n", median(script_ms),
              median(script_ms) / median(json_ms));
}
