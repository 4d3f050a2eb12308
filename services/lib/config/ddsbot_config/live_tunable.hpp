// The keys a running graph takes changes of (`ddsbot set`, the Foxglove
// bridge's setParameters): the controllers' gains, the setpoint timeout and
// the body-twist limits. Declared here once, with how each is applied to
// the controller's settings; validated against the key's own declaration
// (its range), with the message `ddsbot check` gives.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_core/wheel_control_loop.hpp"

namespace ddsbot::config {

// A change asked for now (`ddsbot set` without --at-s, the bridge) applies
// from this long, in message time, after the newest wheel state the asker
// has seen: enough to reach every controller before that tick comes, so
// that both wheels change at the same tick. In real time 0.2 s. A lockstep
// run goes 100-150 times faster (0.2 s would be 1.5 ms of wall time), and
// the bridge sees the run's time a tick digest late (up to 64 ticks): 5 s
// of message time is 30-50 ms of wall time there.
inline constexpr double kLiveChangeLeadS = 0.2;
inline constexpr double kLockstepLiveChangeLeadS = 5.0;
inline double live_change_lead_s(bool lockstep) {
  return lockstep ? kLockstepLiveChangeLeadS : kLiveChangeLeadS;
}

const std::vector<std::string>& live_tunable_keys();
bool is_live_tunable(const std::string& key);

// "" and `out` set when `text` is a number within `key`'s declared range;
// otherwise why not: "controller.kp_v_s_per_rad: must be >= 0 and <= 1000 (got 5000)".
std::string check_live_value(const std::string& key, const std::string& text, double& out);

// The settings with `key` set to `value`; false (settings untouched) for a
// key that is not live-tunable.
bool apply_live_value(core::ControllerSettings& settings, const std::string& key, double value);

}  // namespace ddsbot::config
