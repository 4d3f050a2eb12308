#include "ddsbot_common/pty_link.hpp"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>

namespace ddsbot {

bool is_pty_name(const std::string& target) {
  const std::string prefix = "/dev/pts/";
  if (target.size() <= prefix.size() || target.compare(0, prefix.size(), prefix) != 0) {
    return false;
  }
  return target.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
}

PtyLinkCheck check_pty_link(const std::string& path) {
  struct stat info {};
  if (lstat(path.c_str(), &info) != 0) {
    if (errno == ENOENT) return {PtyLinkState::absent, ""};
    return {PtyLinkState::not_a_link, std::string("cannot inspect it: ") + std::strerror(errno)};
  }
  if (!S_ISLNK(info.st_mode)) {
    const char* kind = S_ISREG(info.st_mode)    ? "a regular file"
                       : S_ISDIR(info.st_mode)  ? "a folder"
                       : S_ISCHR(info.st_mode)  ? "a character device"
                       : S_ISBLK(info.st_mode)  ? "a block device"
                       : S_ISFIFO(info.st_mode) ? "a named pipe"
                                                : "a socket";
    return {PtyLinkState::not_a_link, std::string("it is ") + kind};
  }
  char target[4096];
  const ssize_t n = readlink(path.c_str(), target, sizeof target - 1);
  if (n < 0) return {PtyLinkState::not_a_link, std::string("readlink: ") + std::strerror(errno)};
  target[n] = '\0';
  if (!is_pty_name(target)) {
    return {PtyLinkState::not_a_link,
            std::string("it is a link to ") + target + ", not to a pseudo-terminal"};
  }
  return {PtyLinkState::own_link, ""};
}

namespace {

// The claim's name: the absolute path, hashed to fit sun_path (108 bytes).
std::string claim_name(const std::string& port_path) {
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(port_path, ec).lexically_normal().string();
  return "ddsbot-simavr-port:" + std::to_string(std::hash<std::string>{}(absolute));
}

}  // namespace

PortClaim::PortClaim(const std::string& port_path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string name = claim_name(port_path);
  // A leading NUL: the abstract namespace, no file on disk.
  std::memcpy(address.sun_path + 1, name.data(), name.size());
  const auto length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size());
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), length) != 0) {
    close(fd);
    return;
  }
  fd_ = fd;
}

PortClaim::~PortClaim() {
  if (fd_ >= 0) close(fd_);
}

bool port_claimed_elsewhere(const std::string& port_path) {
  return !PortClaim(port_path).claimed();
}

}  // namespace ddsbot
