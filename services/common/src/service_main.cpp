#include "ddsbot_common/service_main.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "config/config_loader.hpp"
#include "ddsbot_common/log.hpp"

namespace ddsbot {

std::optional<int> domain_id_from_environment() {
  const char* text = std::getenv("DDSBOT_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 0 || value > 232) {
    throw std::invalid_argument(std::string("DDSBOT_DOMAIN_ID must be an integer 0..232, got '") +
                                text + "'");
  }
  return static_cast<int>(value);
}

config::Config load_effective_config(const std::string& path,
                                     const std::optional<std::string>& mode_override,
                                     std::optional<int> domain_override) {
  config::Config config = config::load_config(path);
  if (mode_override) {
    config.mode = *mode_override == "hardware" ? config::Mode::hardware : config::Mode::simulated;
  }
  const std::optional<int> env_domain = domain_id_from_environment();
  config.domain_id = domain_override ? *domain_override
                     : env_domain    ? *env_domain
                                     : config.domain_id;
  return config;
}

ServiceMain::ServiceMain(const std::string& description, const std::string& default_name)
    : app_(description), name_(default_name) {
  app_.add_option("-c,--config", config_path_, "graph config file (YAML)")->required();
  app_.add_option("-n,--name", name_, "service name, as in the config's services list")
      ->capture_default_str();
  app_.add_option("--domain", domain_override_,
                  "DDS domain id (default: DDSBOT_DOMAIN_ID, else the config's dds.domain_id)");
  app_.add_option("--mode", mode_override_, "override the config's mode")
      ->check(CLI::IsMember({"simulated", "hardware"}));
  app_.add_option("--trace-dir", trace_dir_, "write a CSV trace into this folder");
}

std::optional<int> ServiceMain::start(int argc, char** argv) {
  // Lines reach the launcher's pipe as they are written.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app_.exit(e);
    return code == 0 ? 0 : kExitConfigError;
  }
  log::set_service_name(name_);
  try {
    config_ = load_effective_config(config_path_, mode_override_, domain_override_);
    domain_id_ = config_.domain_id;
  } catch (const config::ConfigErrors& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfigError;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  }
  if (trace_dir_.empty()) trace_dir_ = config_.run.trace_dir;
  return std::nullopt;
}

}  // namespace ddsbot
