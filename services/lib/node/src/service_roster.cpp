#include "ddsbot_node/service_roster.hpp"

namespace ddsbot {

namespace {
// The program a service runs, as a path or a name on PATH.
std::string program_of(const config::ServiceSpec& spec) {
  const std::size_t slash = spec.executable.rfind('/');
  return slash == std::string::npos ? spec.executable : spec.executable.substr(slash + 1);
}
}  // namespace

std::vector<std::string> active_services(const config::Config& config) {
  std::vector<std::string> names;
  for (const config::ServiceSpec& spec : config.services) {
    if (config::runs_in_mode(spec, config.mode)) names.push_back(spec.name);
  }
  return names;
}

bool runs_program(const config::Config& config, const char* program) {
  for (const config::ServiceSpec& spec : config.services) {
    if (config::runs_in_mode(spec, config.mode) && program_of(spec) == program) return true;
  }
  return false;
}

bool has_recorder(const config::Config& config) { return runs_program(config, kRecorderProgram); }

GraphBatches graph_batches(const config::Config& config) {
  GraphBatches batches;
  if (!config.lockstep() || !config.dds.security.keys.empty()) return batches;
  for (const config::ServiceSpec& spec : config.services) {
    if (!config::runs_in_mode(spec, config.mode)) continue;
    if (program_of(spec) == kRecorderProgram) batches.for_recorder = true;
    if (program_of(spec) == kBridgeProgram) batches.for_live_view = true;
  }
  return batches;
}

namespace {

// The wheel a controller's arguments name, as its CLI reads them: "--wheel
// left", "-w left", "--wheel=left".
std::string wheel_argument(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if ((args[i] == "--wheel" || args[i] == "-w") && i + 1 < args.size()) return args[i + 1];
    if (args[i].rfind("--wheel=", 0) == 0) return args[i].substr(8);
  }
  return "";
}

}  // namespace

std::set<std::string> wheel_command_writers(const config::Config& config, core::Side side) {
  std::set<std::string> names;
  for (const config::ServiceSpec& spec : config.services) {
    if (!config::runs_in_mode(spec, config.mode)) continue;
    const std::string program = program_of(spec);
    if ((program == kWheelControllerProgram && wheel_argument(spec.args) == core::name(side)) ||
        program == kReplayProgram) {
      names.insert(spec.name);
    }
  }
  return names;
}

}  // namespace ddsbot
