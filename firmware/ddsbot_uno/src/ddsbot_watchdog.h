// The command watchdog: without a valid command for `timeout_ms`, both
// motors get 0 and the trip is counted; the next valid command resumes. The
// time arithmetic is modulo 2^32 microseconds, so micros() wrapping every
// 71 minutes changes nothing.
#ifndef DDSBOT_WATCHDOG_H
#define DDSBOT_WATCHDOG_H

#include <stdint.h>

namespace ddsbot {
namespace firmware {

class CommandWatchdog {
 public:
  CommandWatchdog() : timeout_us_(200000UL), last_us_(0), fed_(false), tripped_(true), trips_(0) {}

  void set_timeout_ms(uint16_t timeout_ms) {
    timeout_us_ = static_cast<uint32_t>(timeout_ms) * 1000UL;
  }

  void feed(uint32_t now_us) {
    last_us_ = now_us;
    fed_ = true;
    tripped_ = false;
  }

  // True while commands may be applied. Counts each transition to tripped.
  bool check(uint32_t now_us) {
    if (!fed_) return false;  // nothing to apply yet: not a trip
    if (!tripped_ && static_cast<uint32_t>(now_us - last_us_) > timeout_us_) {
      tripped_ = true;
      ++trips_;
    }
    return !tripped_;
  }

  bool tripped() const { return tripped_; }
  uint16_t trips() const { return trips_; }

 private:
  uint32_t timeout_us_;
  uint32_t last_us_;
  bool fed_;
  bool tripped_;
  uint16_t trips_;
};

}  // namespace firmware
}  // namespace ddsbot

#endif
