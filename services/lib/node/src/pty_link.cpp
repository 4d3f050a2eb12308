#include "ddsbot_node/pty_link.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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

}  // namespace ddsbot
