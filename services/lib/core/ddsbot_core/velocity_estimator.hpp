// Wheel speed from encoder samples. An interface, so that better estimators
// can replace the course's difference quotient: here, edge timing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "ddsbot_core/stamp.hpp"
#include "ddsbot_core/wheel_sample.hpp"

namespace ddsbot::core {

class VelocityEstimator {
 public:
  virtual ~VelocityEstimator() = default;
  // One sample per tick. nullopt means "no valid estimate for this tick".
  virtual std::optional<double> update(const WheelStateSample& sample) = 0;
};

// Course §3.3: (position - previous position) / sample time. It answers only for
// consecutive sequence numbers: after a missing state there is no honest
// estimate, and the controller then commands 0 V for that tick.
class DifferenceQuotientEstimator final : public VelocityEstimator {
 public:
  std::optional<double> update(const WheelStateSample& sample) override;

 private:
  bool has_previous_ = false;
  std::uint64_t previous_seq_ = 0;
  double previous_position_rad_ = 0.0;
  StampInterval interval_;
};

// Speed from the times of encoder edges rather than from counts per tick,
// which are quantized to one count per tick (0.196 rad/s at 3200 counts and
// 10 ms). It measures between two edges a whole number of quadrature cycles
// (4 counts) apart, so that the phase error between the two channels
// cancels. When no edge comes, the speed can be at most the distance to the
// next edge (a count and a half at most) over the time since the last one:
// the estimate decays to that bound, and to 0 once the wheel has been still
// for `still_after_s`.
class EdgeTimingEstimator final : public VelocityEstimator {
 public:
  EdgeTimingEstimator(int counts_per_rev, double still_after_s = 0.25);
  std::optional<double> update(const WheelStateSample& sample) override;

 private:
  struct Edge {
    std::int64_t counts;
    std::int64_t stamp_ns;
  };
  static constexpr std::size_t kHistory = 32;

  double count_rad_;
  std::int64_t still_after_ns_;
  Edge history_[kHistory] = {};
  std::size_t size_ = 0;  // edges held
  std::size_t next_ = 0;  // where the next goes
  bool started_ = false;
  double estimate_rad_s_ = 0.0;
};

// The estimators there are; the config names them. `automatic` is edge
// timing in hardware mode and the difference quotient in simulated mode,
// which keeps the course's numbers there.
enum class VelocityEstimatorKind { difference, edge_timing, automatic };

// `automatic` must be resolved first (it is the difference quotient here).
std::unique_ptr<VelocityEstimator> make_velocity_estimator(VelocityEstimatorKind kind,
                                                           int counts_per_rev);

}  // namespace ddsbot::core
