// Fixed-period sampling on absolute deadlines in micros(): sample k is due at
// start + k*period, so the loop's own jitter never accumulates. A deadline
// missed by a whole period is skipped (and counted), not made up in a burst.
// All arithmetic is modulo 2^32 so that micros() may wrap.
#ifndef DDSBOT_SAMPLE_CLOCK_H
#define DDSBOT_SAMPLE_CLOCK_H

#include <stdint.h>

namespace ddsbot {
namespace firmware {

class SampleClock {
 public:
  SampleClock() : period_us_(10000UL), next_us_(0), running_(false), skipped_(0) {}

  void start(uint32_t now_us, uint32_t period_us) {
    period_us_ = period_us;
    next_us_ = now_us + period_us;
    running_ = true;
  }
  bool running() const { return running_; }
  uint32_t period_us() const { return period_us_; }

  // True once per period; the sample's nominal time is then deadline_us().
  bool due(uint32_t now_us) {
    if (!running_) return false;
    const uint32_t late = now_us - next_us_;
    if (late >= 0x80000000UL) return false;  // not yet (negative modulo 2^32)
    deadline_us_ = next_us_;
    next_us_ += period_us_;
    while (static_cast<uint32_t>(now_us - next_us_) < 0x80000000UL) {
      next_us_ += period_us_;  // a whole period late: skip it
      ++skipped_;
    }
    return true;
  }
  uint32_t deadline_us() const { return deadline_us_; }
  uint32_t skipped() const { return skipped_; }

 private:
  uint32_t period_us_;
  uint32_t next_us_;
  uint32_t deadline_us_ = 0;
  bool running_;
  uint32_t skipped_;
};

}  // namespace firmware
}  // namespace ddsbot

#endif
