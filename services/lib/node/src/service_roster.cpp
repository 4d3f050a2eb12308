#include "ddsbot_node/service_roster.hpp"

namespace ddsbot {

std::vector<std::string> active_services(const config::Config& config) {
  std::vector<std::string> names;
  for (const config::ServiceSpec& spec : config.services) {
    if (config::runs_in_mode(spec, config.mode)) names.push_back(spec.name);
  }
  return names;
}

bool has_recorder(const config::Config& config) {
  for (const config::ServiceSpec& spec : config.services) {
    if (config::runs_in_mode(spec, config.mode) && spec.executable == kRecorderProgram) return true;
  }
  return false;
}

}  // namespace ddsbot
