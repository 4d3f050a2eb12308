#include "ddsbot_node/log.hpp"

#include <cstdarg>
#include <cstdio>

namespace ddsbot::log {

namespace {

void emit(const char* level, const char* format, std::va_list args) {
  char line[1024];
  std::vsnprintf(line, sizeof line, format, args);
  std::fprintf(stderr, "%s%s\n", level, line);
  std::fflush(stderr);
}
}  // namespace

void info(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  emit("", format, args);
  va_end(args);
}

void warn(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  emit("warning: ", format, args);
  va_end(args);
}

void error(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  emit("error: ", format, args);
  va_end(args);
}

bool Throttle::allow() {
  const auto now = std::chrono::steady_clock::now();
  if (!any_ || now - last_ >= period_) {
    any_ = true;
    last_ = now;
    reported_suppressed_ = suppressed_;
    suppressed_ = 0;
    return true;
  }
  ++suppressed_;
  return false;
}

}  // namespace ddsbot::log
