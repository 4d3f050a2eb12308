#include "config/config_enums.hpp"

#include <cstddef>

#include "config/config_loader.hpp"

namespace ddsbot::config {
namespace {

template <class Enum>
const char* name_of(Enum value) {
  const auto& names = enum_names<Enum>();
  const auto index = static_cast<std::size_t>(value);
  return index < names.size() ? names[index].c_str() : "?";
}

}  // namespace

template <>
const std::vector<std::string>& enum_names<Mode>() {
  static const std::vector<std::string> names{"simulated", "hardware"};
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
const std::vector<std::string>& enum_names<OdometryMethod>() {
  static const std::vector<std::string> names{"exact", "euler"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<SegmentType>() {
  static const std::vector<std::string> names{"hold",     "step", "ramp", "square",
                                              "straight", "arc",  "spin", "stop"};
  return names;
}

template <>
const std::vector<std::string>& enum_names<SetpointSource>() {
  static const std::vector<std::string> names{"any", "wheel", "body"};
  return names;
}

const char* to_string(Mode mode) { return name_of(mode); }
const char* to_string(PlantClock clock) { return name_of(clock); }
const char* to_string(RestartPolicy policy) { return name_of(policy); }
const char* to_string(OdometryMethod method) { return name_of(method); }
const char* to_string(SegmentType type) { return name_of(type); }
const char* to_string(SetpointSource source) { return name_of(source); }

}  // namespace ddsbot::config
