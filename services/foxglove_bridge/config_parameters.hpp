// The effective config as the bridge's parameters: every leaf of its YAML,
// named by its dotted key (controller.kp_v_s_per_rad), its value in JSON
// (numbers, booleans, strings; a list as a JSON array).
#pragma once

#include <string>
#include <vector>

#include "ddsbot_foxglove/protocol.hpp"

namespace ddsbot::bridge {

std::vector<foxglove::Parameter> config_parameters(const std::string& effective_yaml);

}  // namespace ddsbot::bridge
