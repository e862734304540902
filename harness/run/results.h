// Reading the results channel (harness/protocol/channel.h) on the host: bounded, never trusting
// the child. A malformed stream ends the parse with an error; what was read before it is kept,
// so frames captured before a crash survive.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace glgrade::run {

struct Frame {
  std::string name;
  int width = 0, height = 0;
  double virtual_ms = 0, presented_ms = 0;
  long frame = 0;
  nlohmann::json state, trace;
  std::vector<uint8_t> rgba;  // top-down
};

struct Results {
  std::optional<nlohmann::json> window;  // the "window" message
  std::vector<Frame> frames;
  std::vector<std::string> logs;
  std::optional<nlohmann::json> script_done, end, stuck;
  // "compiled" / "compile_failed" of a runner compiling with tcc: only as the stream's first message, which
  // the runner writes before any of the student's code has run (later ones are ignored).
  std::optional<nlohmann::json> compile;
  std::vector<nlohmann::json> faults;
  std::string error;  // why the stream could not be read to its end, if it could not
};

struct ResultLimits {
  size_t max_header_bytes = 1 << 20;
  int max_dimension = 4096;
  size_t max_frames = 256;
  size_t max_logs = 200;
};

Results parse_results(const std::string& stream, const ResultLimits& limits = {});

}  // namespace glgrade::run
