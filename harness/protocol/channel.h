// The results channel from a sandboxed process (runner or VRML renderer) to the host.
//
// The child never writes result files for the host to open: everything the host keeps arrives
// through this one pipe (descriptor kResultFd inside the child) as a stream of messages:
//   u32 little-endian header length | header (UTF-8 JSON object) | payload
// where the payload is header["payload_bytes"] raw bytes (absent means 0). The host bounds every
// length it reads (see harness/run/results.cpp), so a hostile child can only lie, not overflow.
//
// Message types (header["type"]), all written by the child:
//   "window"      {title, width, height, display_mode:{double, depth, depth_bits, stencil, accum,
//                  alpha, raw}}                                       when the window opens
//   "frame"       {name, width, height, virtual_ms, frame, state, trace, payload_bytes}
//                 payload: width*height*4 bytes RGBA8, rows top-down  at each capture
//   "log"         {message}                                           runtime remarks
//   "script_done" {virtual_ms, frames_presented}                      every step was executed
//   "end"         {virtual_ms, frames_presented, trace}               the program is ending
//   "fault"       {who: "program"|"grader", message}                  the run cannot go on
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

namespace glgrade::protocol {

inline constexpr int kResultFd = 3;
inline constexpr int kControlFd = 0;  // host -> runner: one line "program {json}\n"

// Writes one message; returns false if the host went away. Blocking, retries short writes.
inline bool write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

inline bool send(int fd, nlohmann::json header, const void* payload = nullptr,
                 size_t payload_bytes = 0) {
  if (payload_bytes) header["payload_bytes"] = payload_bytes;
  std::string h = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  uint32_t len = static_cast<uint32_t>(h.size());
  unsigned char le[4] = {static_cast<unsigned char>(len), static_cast<unsigned char>(len >> 8),
                         static_cast<unsigned char>(len >> 16),
                         static_cast<unsigned char>(len >> 24)};
  return write_all(fd, le, 4) && write_all(fd, h.data(), h.size()) &&
         (payload_bytes == 0 || write_all(fd, payload, payload_bytes));
}

}  // namespace glgrade::protocol
