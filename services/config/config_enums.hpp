// The file spellings of the configuration enumerations, shared by the parser
// and the public to_string() functions so the two cannot drift apart.
#pragma once

#include <string>
#include <vector>

#include "config/config.hpp"

namespace ddsbot::config {

// names[i] is the spelling of the enumerator whose value is i.
template <class Enum>
const std::vector<std::string>& enum_names();

template <>
const std::vector<std::string>& enum_names<Mode>();
template <>
const std::vector<std::string>& enum_names<PlantClock>();
template <>
const std::vector<std::string>& enum_names<RestartPolicy>();
template <>
const std::vector<std::string>& enum_names<OdometryMethod>();
template <>
const std::vector<std::string>& enum_names<SegmentType>();
template <>
const std::vector<std::string>& enum_names<SetpointSource>();

}  // namespace ddsbot::config
