#include "ddsbot_config/config_enums.hpp"

namespace ddsbot::config {

template <>
const std::vector<std::string>& enum_names<Mode>() {
  static const std::vector<std::string> names{"simulated", "hardware"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<Ros2Discovery>() {
  static const std::vector<std::string> names{"subnet", "localhost"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<DdsTransport>() {
  static const std::vector<std::string> names{"udp", "automatic", "shm"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<PlantClock>() {
  static const std::vector<std::string> names{"lockstep", "realtime"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<RestartPolicy>() {
  static const std::vector<std::string> names{"never", "on-failure"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<OdometryInput>() {
  static const std::vector<std::string> names{"automatic", "wheel-states"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<core::IntegrationMethod>() {
  static const std::vector<std::string> names{"exact", "euler"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<core::SegmentKind>() {
  static const std::vector<std::string> names{"hold", "step", "ramp", "square", "straight",
                                              "arc",  "spin", "stop", "voltage"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<core::ReferenceSource>() {
  static const std::vector<std::string> names{"any", "wheel", "body"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<core::VelocityEstimatorKind>() {
  static const std::vector<std::string> names{"difference", "edge-timing", "automatic"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<FaultKind>() {
  static const std::vector<std::string> names{"unplug", "reset", "garbage", "drop", "driver"};
  return names;
}

}  // namespace ddsbot::config
