#include "ddsbot_node/path_claim.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <functional>

namespace ddsbot {

namespace {

// The claim's name: the absolute path, hashed to fit sun_path (108 bytes).
std::string claim_name(const std::string& kind, const std::string& path) {
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(path, ec).lexically_normal().string();
  return "ddsbot-" + kind + ":" + std::to_string(std::hash<std::string>{}(absolute));
}

}  // namespace

PathClaim::PathClaim(const std::string& kind, const std::string& path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string name = claim_name(kind, path);
  // A leading NUL: the abstract namespace, no file on disk.
  std::memcpy(address.sun_path + 1, name.data(), name.size());
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size());
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), length) != 0) {
    close(fd);
    return;
  }
  fd_ = fd;
}

PathClaim::~PathClaim() {
  if (fd_ >= 0) close(fd_);
}

bool claimed_elsewhere(const std::string& kind, const std::string& path) {
  return !PathClaim(kind, path).claimed();
}

}  // namespace ddsbot
