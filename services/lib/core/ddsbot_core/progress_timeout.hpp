// A timeout on waiting for progress, measured in the waiter's own waking
// time. The waiter wakes at least every slice; a wake-up that comes much later
// than that (its process was stopped, by Ctrl-Z say) counts only as one
// slice. So pausing the whole graph and resuming it later does not look like
// a peer that went silent, while a peer that is silent for `timeout` of the
// waiter's running time still is one.
#pragma once

#include <algorithm>
#include <cstdint>

namespace ddsbot::core {

// The slice every waiter of the graph uses: it checks its timeouts at least
// this often, so a pause of the whole graph (Ctrl-Z, or a virtual machine
// the host stopped for a second) costs at most this much of any timeout.
inline constexpr std::int64_t kTimeoutSliceNs = 100'000'000;

// A clock of a process's own waking time: the wall clock's advance, at most
// a slice per reading.
class OwnClock {
 public:
  std::int64_t advance(std::int64_t now_ns) {
    if (any_) own_ns_ += std::clamp<std::int64_t>(now_ns - seen_ns_, 0, kTimeoutSliceNs);
    seen_ns_ = now_ns;
    any_ = true;
    return own_ns_;
  }
  std::int64_t now() const { return own_ns_; }

 private:
  bool any_ = false;
  std::int64_t seen_ns_ = 0;
  std::int64_t own_ns_ = 0;
};

class ProgressTimeout {
 public:
  ProgressTimeout(std::int64_t timeout_ns, std::int64_t slice_ns)
      : timeout_ns_(timeout_ns), slice_ns_(slice_ns) {}

  // The awaited progress happened: count from zero again.
  void progress(std::int64_t now_ns) {
    last_ns_ = now_ns;
    waited_ns_ = 0;
  }
  // A wake-up without progress: the time since the last one, at most a slice.
  void observe(std::int64_t now_ns) {
    waited_ns_ += std::clamp<std::int64_t>(now_ns - last_ns_, 0, slice_ns_);
    last_ns_ = now_ns;
  }
  bool expired() const { return waited_ns_ >= timeout_ns_; }
  std::int64_t waited_ns() const { return waited_ns_; }
  // Wake no later than this, so that no more than a slice goes uncounted.
  std::int64_t next_check_ns() const {
    return last_ns_ + std::min(slice_ns_, std::max<std::int64_t>(timeout_ns_ - waited_ns_, 0));
  }

 private:
  std::int64_t timeout_ns_;
  std::int64_t slice_ns_;
  std::int64_t last_ns_ = 0;
  std::int64_t waited_ns_ = 0;
};

}  // namespace ddsbot::core
