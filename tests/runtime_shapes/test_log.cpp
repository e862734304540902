#include "test_log.h"

#include <cstdarg>
#include <cstdio>

#include "rt_log.h"

std::vector<std::string>& CapturedLog() {
  static std::vector<std::string> lines;
  return lines;
}

bool LogMentions(const std::string& needle) {
  for (const auto& line : CapturedLog())
    if (line.find(needle) != std::string::npos) return true;
  return false;
}

extern "C" void glgrade_rt_log(const char* fmt, ...) {
  char buf[2048];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  CapturedLog().push_back(buf);
}
