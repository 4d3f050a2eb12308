#include "ddsbot_core/velocity_estimator.hpp"

namespace ddsbot::core {

std::optional<double> DifferenceQuotientEstimator::update(std::uint64_t seq, std::int64_t stamp_ns,
                                                          double position_rad) {
  std::optional<double> estimate;
  const std::optional<double> dt_s = interval_.advance(stamp_ns);
  if (has_previous_ && seq == previous_seq_ + 1 && dt_s) {
    estimate = (position_rad - previous_position_rad_) / *dt_s;
  }
  has_previous_ = true;
  previous_seq_ = seq;
  previous_position_rad_ = position_rad;
  return estimate;
}

std::unique_ptr<VelocityEstimator> make_velocity_estimator(VelocityEstimatorKind kind) {
  switch (kind) {
    case VelocityEstimatorKind::difference:
      break;
  }
  // Every kind has an estimator: a new enumerator without one fails to
  // compile here (-Wswitch), so this never returns null.
  return std::make_unique<DifferenceQuotientEstimator>();
}

}  // namespace ddsbot::core
