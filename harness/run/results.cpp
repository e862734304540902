#include "results.h"

namespace glgrade::run {

Results parse_results(const std::string& s, const ResultLimits& lim) {
  using nlohmann::json;
  Results r;
  size_t pos = 0;
  for (bool first = true; pos < s.size(); first = false) {
    if (s.size() - pos < 4) {
      r.error = "truncated message length";
      break;
    }
    const auto* p = reinterpret_cast<const unsigned char*>(s.data() + pos);
    size_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<size_t>(p[3]) << 24);
    pos += 4;
    if (len > lim.max_header_bytes || len > s.size() - pos) {
      r.error = "message header of " + std::to_string(len) + " bytes is too long or truncated";
      break;
    }
    json h = json::parse(s.begin() + static_cast<long>(pos),
                         s.begin() + static_cast<long>(pos + len), nullptr, false);
    pos += len;
    if (!h.is_object() || !h.contains("type") || !h["type"].is_string()) {
      r.error = "message header is not a typed JSON object";
      break;
    }
    size_t payload = 0;
    if (h.contains("payload_bytes")) {
      if (!h["payload_bytes"].is_number_unsigned()) {
        r.error = "bad payload_bytes";
        break;
      }
      payload = h["payload_bytes"].get<size_t>();
    }
    if (payload > s.size() - pos) {
      r.error = "payload truncated";
      break;
    }
    const std::string type = h["type"].get<std::string>();
    try {
      if (type == "frame") {
        Frame f;
        f.name = h.value("name", "");
        f.width = h.value("width", 0);
        f.height = h.value("height", 0);
        if (f.width <= 0 || f.height <= 0 || f.width > lim.max_dimension ||
            f.height > lim.max_dimension ||
            payload != static_cast<size_t>(f.width) * static_cast<size_t>(f.height) * 4) {
          r.error = "frame \"" + f.name + "\" has a bad size";
          break;
        }
        if (r.frames.size() >= lim.max_frames) {
          r.error = "more than " + std::to_string(lim.max_frames) + " captures";
          break;
        }
        f.virtual_ms = h.value("virtual_ms", 0.0);
        f.presented_ms = h.value("presented_ms", 0.0);
        f.frame = h.value("frame", 0L);
        f.state = h.value("state", json::object());
        f.trace = h.value("trace", json::object());
        f.rgba.assign(s.begin() + static_cast<long>(pos),
                      s.begin() + static_cast<long>(pos + payload));
        r.frames.push_back(std::move(f));
      } else if (type == "window") {
        r.window = h;
      } else if (type == "log") {
        if (r.logs.size() < lim.max_logs) r.logs.push_back(h.value("message", ""));
      } else if (type == "script_done") {
        r.script_done = h;
      } else if (type == "end") {
        r.end = h;
      } else if (type == "stuck") {
        r.stuck = h;
      } else if (type == "fault") {
        r.faults.push_back(h);
      } else if (type == "compiled" || type == "compile_failed") {
        if (first) r.compile = h;
      } else {
        r.error = "unknown message type \"" + type + "\"";
        break;
      }
    } catch (const json::exception& e) {
      r.error = "malformed \"" + type + "\" message: " + e.what();
      break;
    }
    pos += payload;
  }
  return r;
}

}  // namespace glgrade::run
