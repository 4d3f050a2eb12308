#include "ddsbot_config/effective_config.hpp"

#include <cstdlib>
#include <stdexcept>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"

namespace ddsbot::config {

namespace {

std::optional<int> domain_from(const char* variable) {
  const char* text = std::getenv(variable);
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > kMaxDomainId) {
    throw std::invalid_argument(std::string(variable) + " must be an integer 0.." +
                                std::to_string(kMaxDomainId) + ", got '" + text + "'");
  }
  return static_cast<int>(value);
}

}  // namespace

std::optional<int> domain_id_from_environment() { return domain_from("DDSBOT_DOMAIN_ID"); }

Config load_effective_config(const std::string& path, const std::optional<std::string>& mode,
                             std::optional<int> domain_override) {
  const std::optional<int> env_domain = domain_id_from_environment();
  Overrides overrides;
  if (mode) {
    overrides.mode = enum_from<Mode>(*mode);
    if (!overrides.mode) throw std::invalid_argument("--mode: no mode '" + *mode + "'");
  }
  // ROS 2's own variable, as every ROS 2 program reads it.
  const std::optional<int> ros_domain = domain_from("ROS_DOMAIN_ID");
  Config config = load_config(path, overrides);
  if (ros_domain) config.ros2.domain_id = *ros_domain;
  config.dds.domain_id = domain_override ? *domain_override
                         : env_domain    ? *env_domain
                                         : config.dds.domain_id;
  return config;
}

}  // namespace ddsbot::config
