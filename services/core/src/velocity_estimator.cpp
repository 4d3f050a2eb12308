#include "ddsbot_core/velocity_estimator.hpp"

#include "ddsbot_core/stamp.hpp"

namespace ddsbot::core {

std::optional<double> DifferenceQuotientEstimator::update(std::uint64_t seq, std::int64_t stamp_ns,
                                                          double position_rad) {
  std::optional<double> estimate;
  if (has_previous_ && seq == previous_seq_ + 1 && stamp_ns > previous_stamp_ns_) {
    const double dt_s = to_s(stamp_ns - previous_stamp_ns_);
    estimate = (position_rad - previous_position_rad_) / dt_s;
  }
  has_previous_ = true;
  previous_seq_ = seq;
  previous_stamp_ns_ = stamp_ns;
  previous_position_rad_ = position_rad;
  return estimate;
}

std::unique_ptr<VelocityEstimator> make_velocity_estimator(const std::string& name) {
  if (name == "difference") return std::make_unique<DifferenceQuotientEstimator>();
  return nullptr;
}

}  // namespace ddsbot::core
