#include "ddsbot_core/velocity_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "ddsbot_core/encoder.hpp"

namespace ddsbot::core {

std::optional<double> DifferenceQuotientEstimator::update(const WheelStateSample& sample) {
  std::optional<double> estimate;
  const std::optional<double> dt_s = interval_.advance(sample.stamp_ns);
  if (has_previous_ && sample.seq == previous_seq_ + 1 && dt_s) {
    estimate = (sample.position_rad - previous_position_rad_) / *dt_s;
  }
  has_previous_ = true;
  previous_seq_ = sample.seq;
  previous_position_rad_ = sample.position_rad;
  return estimate;
}

EdgeTimingEstimator::EdgeTimingEstimator(int counts_per_rev, double still_after_s)
    : count_rad_(kTwoPi / static_cast<double>(counts_per_rev)),
      still_after_ns_(to_ns(still_after_s)) {}

std::optional<double> EdgeTimingEstimator::update(const WheelStateSample& sample) {
  const bool first = !started_;
  started_ = true;
  const Edge newest = size_ > 0 ? history_[(next_ + kHistory - 1) % kHistory] : Edge{0, 0};
  const bool new_edge =
      sample.edges > 0 && (size_ == 0 || sample.last_edge_stamp_ns != newest.stamp_ns);
  if (new_edge) {
    const Edge edge{sample.last_edge_counts, sample.last_edge_stamp_ns};
    // The newest earlier edge a whole number of cycles away, not too old;
    // failing that (just after a start), the newest at another count.
    const Edge* partner = nullptr;
    for (std::size_t i = 1; i <= size_; ++i) {
      const Edge& older = history_[(next_ + kHistory - i) % kHistory];
      const std::int64_t dcounts = edge.counts - older.counts;
      if (dcounts == 0 || edge.stamp_ns <= older.stamp_ns) continue;
      if (edge.stamp_ns - older.stamp_ns > still_after_ns_) break;
      if (partner == nullptr) partner = &older;
      if (dcounts % 4 == 0) {
        partner = &older;
        break;
      }
    }
    if (partner != nullptr) {
      estimate_rad_s_ = static_cast<double>(edge.counts - partner->counts) * count_rad_ /
                        to_s(edge.stamp_ns - partner->stamp_ns);
    }
    history_[next_] = edge;
    next_ = (next_ + 1) % kHistory;
    size_ = std::min(size_ + 1, kHistory);
  } else if (size_ > 0) {
    // No edge this tick: the next edge is at most a count away (1.5 with the
    // channels a quarter count out of phase), so the speed is below that
    // distance over the time since the last edge.
    const std::int64_t quiet_ns = sample.stamp_ns - newest.stamp_ns;
    if (quiet_ns >= still_after_ns_) {
      estimate_rad_s_ = 0.0;
    } else if (quiet_ns > 0) {
      const double bound = 1.5 * count_rad_ / to_s(quiet_ns);
      estimate_rad_s_ = std::copysign(std::min(std::fabs(estimate_rad_s_), bound), estimate_rad_s_);
    }
  }
  if (first) return std::nullopt;  // nothing to measure against yet
  return estimate_rad_s_;
}

std::unique_ptr<VelocityEstimator> make_velocity_estimator(VelocityEstimatorKind kind,
                                                           int counts_per_rev) {
  switch (kind) {
    case VelocityEstimatorKind::edge_timing:
      return std::make_unique<EdgeTimingEstimator>(counts_per_rev);
    case VelocityEstimatorKind::difference:
    case VelocityEstimatorKind::automatic:
      break;
  }
  return std::make_unique<DifferenceQuotientEstimator>();
}

}  // namespace ddsbot::core
