// Line-oriented logging to stderr. Hand-written rather than spdlog: the
// launcher already prefixes every child line with its service name, so all a
// service needs is printf to stderr plus a throttle for loops.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace ddsbot::log {

[[gnu::format(printf, 1, 2)]] void info(const char* format, ...);
[[gnu::format(printf, 1, 2)]] void warn(const char* format, ...);
[[gnu::format(printf, 1, 2)]] void error(const char* format, ...);

// Lets a message through at most once per period; counts the ones it held back.
class Throttle {
 public:
  explicit Throttle(std::chrono::milliseconds period = std::chrono::seconds(1)) : period_(period) {}
  // True if this occurrence may be logged; suppressed() then tells how many were not.
  bool allow();
  std::uint64_t suppressed() const { return reported_suppressed_; }

 private:
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point last_{};
  bool any_ = false;
  std::uint64_t suppressed_ = 0;
  std::uint64_t reported_suppressed_ = 0;
};

}  // namespace ddsbot::log
