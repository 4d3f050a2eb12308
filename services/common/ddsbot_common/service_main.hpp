// The start-up every service shares: command line, config (validated once; any
// error exits 2 before anything starts), domain id, log name.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "config/config.hpp"

namespace ddsbot {

inline constexpr int kExitConfigError = 2;
inline constexpr int kExitRuntimeError = 3;

class ServiceMain {
 public:
  ServiceMain(const std::string& description, const std::string& default_name);

  // Add service-specific options before start().
  CLI::App& cli() { return app_; }
  // nullopt: go on; otherwise the exit code (0 after --help).
  std::optional<int> start(int argc, char** argv);

  const config::Config& config() const { return config_; }
  const std::string& name() const { return name_; }
  int domain_id() const { return domain_id_; }
  const std::string& trace_dir() const { return trace_dir_; }

 private:
  CLI::App app_;
  std::string config_path_;
  std::string name_;
  std::optional<int> domain_override_;
  std::optional<std::string> mode_override_;
  std::string trace_dir_;
  config::Config config_;
  int domain_id_ = 0;
};

// DDSBOT_DOMAIN_ID if set; nullopt if unset; throws std::invalid_argument if malformed.
std::optional<int> domain_id_from_environment();

// The config as every process of a graph must see it: the file, then the
// command line's --mode, and the domain from --domain, else DDSBOT_DOMAIN_ID,
// else the file. Throws config::ConfigErrors or std::invalid_argument.
config::Config load_effective_config(const std::string& path,
                                     const std::optional<std::string>& mode_override,
                                     std::optional<int> domain_override);

}  // namespace ddsbot
