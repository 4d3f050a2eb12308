#include "ddsbot_config/effective_config.hpp"

#include <cstdlib>
#include <stdexcept>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"

namespace ddsbot::config {

std::optional<int> domain_id_from_environment() {
  const char* text = std::getenv("DDSBOT_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > kMaxDomainId) {
    throw std::invalid_argument("DDSBOT_DOMAIN_ID must be an integer 0.." +
                                std::to_string(kMaxDomainId) + ", got '" + text + "'");
  }
  return static_cast<int>(value);
}

Config load_effective_config(const std::string& path, const std::optional<std::string>& mode,
                             std::optional<int> domain_override) {
  const std::optional<int> env_domain = domain_id_from_environment();
  Overrides overrides;
  if (mode) {
    overrides.mode = enum_from<Mode>(*mode);
    if (!overrides.mode) throw std::invalid_argument("--mode: no mode '" + *mode + "'");
  }
  Config config = load_config(path, overrides);
  config.dds.domain_id = domain_override ? *domain_override
                         : env_domain    ? *env_domain
                                         : config.dds.domain_id;
  return config;
}

}  // namespace ddsbot::config
