#include "ddsbot_config/live_tunable.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

#include "ddsbot_config/tables.hpp"

namespace ddsbot::config {

namespace {

using Setter = std::function<void(core::ControllerSettings&, double)>;

void add_axis(std::map<std::string, Setter>& out, const std::string& prefix,
              core::AxisLimits core::TwistLimits::*axis) {
  out[prefix + ".max_speed"] = [axis](core::ControllerSettings& s, double v) { (s.limits.*axis).max_speed = v; };
  out[prefix + ".max_reverse_speed"] = [axis](core::ControllerSettings& s, double v) { (s.limits.*axis).max_reverse_speed = v; };
  out[prefix + ".max_acceleration"] = [axis](core::ControllerSettings& s, double v) { (s.limits.*axis).max_acceleration = v; };
  out[prefix + ".max_deceleration"] = [axis](core::ControllerSettings& s, double v) { (s.limits.*axis).max_deceleration = v; };
  out[prefix + ".max_jerk"] = [axis](core::ControllerSettings& s, double v) { (s.limits.*axis).max_jerk = v; };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = [] {
    std::map<std::string, Setter> t;
    t["controller.kp_v_s_per_rad"] = [](core::ControllerSettings& s, double v) { s.kp_v_s_per_rad = v; };
    t["controller.ki_v_per_rad"] = [](core::ControllerSettings& s, double v) { s.ki_v_per_rad = v; };
    t["controller.setpoint_timeout_s"] = [](core::ControllerSettings& s, double v) { s.setpoint_timeout_s = v; };
    add_axis(t, "controller.limits.linear", &core::TwistLimits::linear);
    add_axis(t, "controller.limits.angular", &core::TwistLimits::angular);
    return t;
  }();
  return table;
}

}  // namespace

const std::vector<std::string>& live_tunable_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const auto& [key, setter] : setters()) out.push_back(key);
    return out;
  }();
  return keys;
}

bool is_live_tunable(const std::string& key) { return setters().count(key) > 0; }

std::string check_live_value(const std::string& key, const std::string& text, double& out) {
  if (!is_live_tunable(key)) {
    return key + ": not live-tunable (these are: controller gains, setpoint timeout, "
                 "controller.limits; `ddsbot params` lists them)";
  }
  for (const ParamDoc& doc : graph_table().docs()) {
    if (doc.path != key) continue;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      return key + ": expected a finite number, got '" + text + "'";
    }
    if (doc.bounds && !doc.bounds->contains(value)) {
      return key + ": " + doc.bounds->describe() + " (got " + text + ")";
    }
    out = value;
    return "";
  }
  return key + ": not in the declaration tables";  // a live key the tables lost: a bug
}

bool apply_live_value(core::ControllerSettings& settings, const std::string& key, double value) {
  const auto it = setters().find(key);
  if (it == setters().end()) return false;
  it->second(settings, value);
  return true;
}

}  // namespace ddsbot::config
