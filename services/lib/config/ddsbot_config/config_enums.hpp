// The file spellings of the enumerations the config uses, shared by the
// parser, the reference and to_string(), so that they cannot drift apart.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"

namespace ddsbot::config {

// names[i] is the spelling of the enumerator whose value is i.
template <class Enum>
const std::vector<std::string>& enum_names();

template <>
const std::vector<std::string>& enum_names<Mode>();
template <>
const std::vector<std::string>& enum_names<PlantClock>();
template <>
const std::vector<std::string>& enum_names<Ros2Discovery>();
template <>
const std::vector<std::string>& enum_names<DdsTransport>();
template <>
const std::vector<std::string>& enum_names<RestartPolicy>();
template <>
const std::vector<std::string>& enum_names<OdometryInput>();
template <>
const std::vector<std::string>& enum_names<core::IntegrationMethod>();
template <>
const std::vector<std::string>& enum_names<core::SegmentKind>();
template <>
const std::vector<std::string>& enum_names<core::ReferenceSource>();
template <>
const std::vector<std::string>& enum_names<core::VelocityEstimatorKind>();
template <>
const std::vector<std::string>& enum_names<FaultKind>();

// The spelling used in the configuration file, e.g. "on-failure".
template <class Enum>
const char* to_string(Enum value) {
  const auto& names = enum_names<Enum>();
  const auto index = static_cast<std::size_t>(value);
  return index < names.size() ? names[index].c_str() : "?";
}

// The enumerator spelt `text` in the configuration file; nullopt if none is.
template <class Enum>
std::optional<Enum> enum_from(const std::string& text) {
  const auto& names = enum_names<Enum>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == text) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

}  // namespace ddsbot::config
