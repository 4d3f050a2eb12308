// The validated, effective config handed to every service of a run, restarts
// included, as one YAML document in an anonymous in-memory file: the user's
// files are read once per run, so editing them mid-run changes nothing, and
// nothing is left on disk. Children inherit the descriptor and read it as
// /proc/self/fd/N.
#pragma once

#include <string>

#include "ddsbot_config/config.hpp"

namespace ddsbot::launcher {

class ConfigHandoff {
 public:
  // Throws std::runtime_error if the memory file cannot be made.
  explicit ConfigHandoff(const config::Config& config);
  ~ConfigHandoff();
  ConfigHandoff(const ConfigHandoff&) = delete;
  ConfigHandoff& operator=(const ConfigHandoff&) = delete;

  // The path a child passes to --config.
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }
  int fd() const { return fd_; }  // for the child to inherit

 private:
  int fd_ = -1;
};

}  // namespace ddsbot::launcher
