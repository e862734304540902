#include "protocol/channel.h"

#include <cstdarg>
#include <cstdio>

#include "rt_log.h"
#include "runtime.h"

namespace glgrade::rt {

void send(const nlohmann::json& header, const void* payload, size_t bytes) {
  // If the host is gone there is nobody to report to; the run is over either way.
  if (!protocol::send(protocol::kResultFd, header, payload, bytes)) _exit(125);
}

void fault(const char* who, const std::string& message) {
  send({{"type", "fault"}, {"who", who}, {"message", message}});
}

}  // namespace glgrade::rt

extern "C" void glgrade_rt_log(const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  glgrade::rt::send({{"type", "log"}, {"message", buf}, {"virtual_ms", glgrade::rt::now_ms()}});
}
