#include "ddsbot_node/service_roster.hpp"

namespace ddsbot {

std::vector<std::string> active_services(const config::Config& config) {
  std::vector<std::string> names;
  for (const config::ServiceSpec& spec : config.services) {
    if (config::runs_in_mode(spec, config.mode)) names.push_back(spec.name);
  }
  return names;
}

std::string join(const std::vector<std::string>& names, const char* separator) {
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text += separator;
    text += name;
  }
  return text;
}

bool has_recorder(const config::Config& config) {
  for (const config::ServiceSpec& spec : config.services) {
    if (config::runs_in_mode(spec, config.mode) && spec.executable == kRecorderProgram) return true;
  }
  return false;
}

}  // namespace ddsbot
