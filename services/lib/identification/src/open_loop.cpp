#include "ddsbot_identification/open_loop.hpp"

namespace ddsbot::sysid {

OpenLoopResponse simulate_response(const core::MotorParams& motor, double delay_s,
                                   const std::vector<double>& t_s,
                                   const std::vector<double>& voltage_v) {
  const std::size_t n = t_s.size();
  OpenLoopResponse out;
  out.position_rad.resize(n);
  out.velocity_rad_s.resize(n);
  if (n == 0) return out;
  core::MotorState state{motor.gain_rad_per_v_s * voltage_v[0], 0.0};
  double now_s = t_s[0];
  double input_v = voltage_v[0];
  std::size_t next = 1;  // voltage_v[next] starts at t_s[next - 1] + delay_s
  out.position_rad[0] = 0.0;
  out.velocity_rad_s[0] = state.velocity_rad_s;
  for (std::size_t i = 1; i < n; ++i) {
    // Every voltage switch before t_s[i]; with a delay of more than a sample
    // there can be several in one interval, with none there can be none.
    while (next < n && t_s[next - 1] + delay_s < t_s[i]) {
      const double switch_s = t_s[next - 1] + delay_s;
      if (switch_s > now_s) {
        state = core::advance_zoh(state, motor, input_v, switch_s - now_s);
        now_s = switch_s;
      }
      input_v = voltage_v[next++];
    }
    state = core::advance_zoh(state, motor, input_v, t_s[i] - now_s);
    now_s = t_s[i];
    out.position_rad[i] = state.position_rad;
    out.velocity_rad_s[i] = state.velocity_rad_s;
  }
  return out;
}

std::vector<double> simulate_open_loop(const core::MotorParams& motor, double delay_s,
                                       const WheelSeries& series) {
  return simulate_response(motor, delay_s, series.t_s, series.voltage_v).velocity_rad_s;
}

}  // namespace ddsbot::sysid
