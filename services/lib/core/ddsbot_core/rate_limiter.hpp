// How often a stream of messages goes on: a token bucket, at most rate_hz
// messages a second on average and `burst` at once. The Foxglove bridge
// limits each channel to its clients with it, and a lockstep graph's
// services each of their writers' copies in the live batches
// (ddsbot/live/batch) at the same rate. In real time a 100 Hz topic passes
// whole under a 200 Hz limit, jitter and all; a lockstep run, a hundred
// times faster than real time, would send a browser tens of thousands of
// messages a second, more than a live view can show and more than two cores
// can spare the graph (docs/performance.md). Time enters as nanoseconds of
// any monotonic clock. Written here: it is these few lines.
#pragma once

#include <algorithm>
#include <cstdint>

namespace ddsbot::core {

class RateLimiter {
 public:
  // rate_hz 0: every message passes.
  RateLimiter(double rate_hz, double burst)
      : rate_per_ns_(rate_hz * 1e-9), burst_(std::max(burst, 1.0)), tokens_(burst_) {}

  // In bursts of a tenth of a second's worth: a real-time stream's jitter
  // passes. The bridge's channels and the live batches' writers both.
  static RateLimiter for_stream(double rate_hz) { return RateLimiter(rate_hz, rate_hz * 0.1); }

  // Whether a message at now_ns may go; it takes one token if so.
  bool admit(std::int64_t now_ns) {
    if (rate_per_ns_ <= 0.0) return true;
    if (started_ && now_ns > last_ns_) {
      tokens_ = std::min(burst_, tokens_ + static_cast<double>(now_ns - last_ns_) * rate_per_ns_);
    }
    if (!started_ || now_ns > last_ns_) last_ns_ = now_ns;
    started_ = true;
    if (tokens_ < 1.0) return false;
    tokens_ -= 1.0;
    return true;
  }

 private:
  double rate_per_ns_;
  double burst_;
  double tokens_;
  bool started_ = false;
  std::int64_t last_ns_ = 0;
};

}  // namespace ddsbot::core
