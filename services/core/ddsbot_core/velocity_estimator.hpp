// Wheel speed from encoder positions. An interface, so that a better estimator
// (a tracking loop, a Kalman filter) can replace the seed's difference quotient.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace ddsbot::core {

class VelocityEstimator {
 public:
  virtual ~VelocityEstimator() = default;
  // One sample per tick. nullopt means "no valid estimate for this tick".
  virtual std::optional<double> update(std::uint64_t seq, std::int64_t stamp_ns,
                                       double position_rad) = 0;
  virtual void reset() = 0;
};

// Seed 3.3: (position - previous position) / sample time. It answers only for
// consecutive sequence numbers: after a missing state there is no honest
// estimate, and the controller then commands 0 V for that tick.
class DifferenceQuotientEstimator final : public VelocityEstimator {
 public:
  std::optional<double> update(std::uint64_t seq, std::int64_t stamp_ns,
                               double position_rad) override;
  void reset() override { has_previous_ = false; }

 private:
  bool has_previous_ = false;
  std::uint64_t previous_seq_ = 0;
  std::int64_t previous_stamp_ns_ = 0;
  double previous_position_rad_ = 0.0;
};

// nullptr for an unknown name; the config validator lists the known ones.
std::unique_ptr<VelocityEstimator> make_velocity_estimator(const std::string& name);

}  // namespace ddsbot::core
