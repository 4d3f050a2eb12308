#include "launch/config_handoff.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "ddsbot_config/config_loader.hpp"

namespace ddsbot::launcher {

ConfigHandoff::ConfigHandoff(const config::Config& config) {
  // Without MFD_CLOEXEC: every child inherits it across exec.
  fd_ = memfd_create("ddsbot-effective-config", 0);
  if (fd_ < 0) throw std::runtime_error(std::string("memfd_create: ") + std::strerror(errno));
  const std::string text = "# ddsbot: the effective config of this run\n" + config::to_yaml(config);
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error(std::string("writing the config: ") + std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
}

ConfigHandoff::~ConfigHandoff() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace ddsbot::launcher
