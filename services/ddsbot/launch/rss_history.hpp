// A service's resident memory over the run, for the summary's "RSS at 10 %"
// column, which shows whether memory stays flat: it must also work for a run
// of open length (--duration 0), whose tenth is known only at its end. So
// readings are kept, thinned by half whenever kCapacity is reached, and from
// then on only every other one is taken: bounded memory, evenly spaced.
#pragma once

#include <cstddef>
#include <vector>

namespace ddsbot::launcher {

class RssHistory {
 public:
  static constexpr std::size_t kCapacity = 512;

  void add(double sim_s, long rss_kib) {
    if (!readings_.empty() && sim_s <= readings_.back().sim_s) {
      readings_.back().rss_kib = rss_kib;  // no time passed: the newer reading
      return;
    }
    if (++skipped_ < stride_) return;
    skipped_ = 0;
    if (readings_.size() == kCapacity) {
      // Every other reading, the first kept: the spacing doubles, and so
      // does the stride, so that new readings come as far apart as the old.
      std::size_t kept = 0;
      for (std::size_t i = 0; i < readings_.size(); i += 2) readings_[kept++] = readings_[i];
      readings_.resize(kept);
      stride_ *= 2;
    }
    readings_.push_back({sim_s, rss_kib});
  }

  // The first reading at or after `sim_s` (the last one if none is); 0 without any.
  long at(double sim_s) const {
    for (const Reading& r : readings_) {
      if (r.sim_s >= sim_s) return r.rss_kib;
    }
    return readings_.empty() ? 0 : readings_.back().rss_kib;
  }

  double last_sim_s() const { return readings_.empty() ? 0.0 : readings_.back().sim_s; }
  std::size_t size() const { return readings_.size(); }

 private:
  struct Reading {
    double sim_s;
    long rss_kib;
  };
  std::vector<Reading> readings_;
  std::size_t stride_ = 1;   // take every stride-th reading
  std::size_t skipped_ = 0;  // readings since the last one taken
};

}  // namespace ddsbot::launcher
