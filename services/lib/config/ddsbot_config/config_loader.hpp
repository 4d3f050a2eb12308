// Loading and validating the ddsbot YAML configuration (config/sim.yaml and
// the robot constants file it names). Every process of a graph loads it at
// start-up, so a mistake is reported the same way everywhere, with all
// problems listed at once rather than one per run.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ddsbot_config/config.hpp"

namespace ddsbot::config {

// One problem in a configuration file.
struct ConfigError {
  std::string file;      // the file the offending node came from (main or robot file)
  int line = 0;          // 1-based; 0 when no position is known (e.g. unreadable file)
  int column = 0;        // 1-based; 0 when no position is known
  std::string key_path;  // e.g. "scenario.segments[2].speed_m_s"; relative to `file`
  std::string message;

  // "file:line:column: key_path: message", the form editors and IDEs jump to.
  // The "key_path: " part is left out when key_path is empty.
  std::string to_string() const;
};

// Thrown by load_config(); what() has one to_string() line per error, up to
// kMaxListedErrors of them and then how many more there are.
class ConfigErrors : public std::runtime_error {
 public:
  explicit ConfigErrors(std::vector<ConfigError> errors);
  const std::vector<ConfigError>& errors() const;

 private:
  std::vector<ConfigError> errors_;
};
inline constexpr std::size_t kMaxListedErrors = 50;

// Configs are small: anything bigger is a mistake (a wrong path, a log file)
// and is refused before it costs time and memory.
inline constexpr std::size_t kMaxConfigBytes = 1 << 20;

// What the command line sets over the file; checked with the graph.
struct Overrides {
  std::optional<Mode> mode;
};

// Loads `path` and the robot constants file its `robot:` key names (relative
// to the directory of `path`). Keys left out take their declared defaults.
// With the mode settled, checks the graph: exactly one clock service in that
// mode, and no clock that would be restarted. Throws ConfigErrors, and
// nothing else, if anything is wrong.
Config load_config(const std::string& path, const Overrides& overrides = {});

// The whole effective config as one YAML document, robot constants inline:
// loading it gives the same Config. The launcher hands it to every service,
// restarts included, so the file on disk is read once per run.
std::string to_yaml(const Config& config);

}  // namespace ddsbot::config
