// Wheel speed from encoder positions. An interface, so that a better estimator
// (a tracking loop, a Kalman filter) can replace the seed's difference quotient.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "ddsbot_core/stamp.hpp"

namespace ddsbot::core {

class VelocityEstimator {
 public:
  virtual ~VelocityEstimator() = default;
  // One sample per tick. nullopt means "no valid estimate for this tick".
  virtual std::optional<double> update(std::uint64_t seq, std::int64_t stamp_ns,
                                       double position_rad) = 0;
};

// Seed 3.3: (position - previous position) / sample time. It answers only for
// consecutive sequence numbers: after a missing state there is no honest
// estimate, and the controller then commands 0 V for that tick.
class DifferenceQuotientEstimator final : public VelocityEstimator {
 public:
  std::optional<double> update(std::uint64_t seq, std::int64_t stamp_ns,
                               double position_rad) override;

 private:
  bool has_previous_ = false;
  std::uint64_t previous_seq_ = 0;
  double previous_position_rad_ = 0.0;
  StampInterval interval_;
};

// The estimators there are; the config names them.
enum class VelocityEstimatorKind { difference };

std::unique_ptr<VelocityEstimator> make_velocity_estimator(VelocityEstimatorKind kind);

}  // namespace ddsbot::core
