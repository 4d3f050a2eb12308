// Loading and validating the ddsbot YAML configuration (config/sim.yaml and
// the robot constants file it names). Every service calls load_config() at
// start-up, so a mistake in the file is reported the same way everywhere,
// with all problems listed at once rather than one per run.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "config/config.hpp"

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

// Thrown by load_config(); what() has one to_string() line per error.
class ConfigErrors : public std::runtime_error {
 public:
  explicit ConfigErrors(std::vector<ConfigError> errors);
  const std::vector<ConfigError>& errors() const;

 private:
  std::vector<ConfigError> errors_;
};

// Loads `path` and the robot constants file its `robot:` key names (relative
// to the directory of `path`). Keys left out keep the defaults in config.hpp.
// Throws ConfigErrors, and nothing else, if anything is wrong.
Config load_config(const std::string& path);

// The spelling used in the configuration file, e.g. "on-failure".
const char* to_string(Mode mode);
const char* to_string(PlantClock clock);
const char* to_string(RestartPolicy policy);
const char* to_string(OdometryMethod method);
const char* to_string(SegmentType type);
const char* to_string(SetpointSource source);

}  // namespace ddsbot::config
