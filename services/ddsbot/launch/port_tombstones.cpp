#include "launch/port_tombstones.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace ddsbot::launcher {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPortLockPrefix = "/dev/shm/fastrtps_port";
constexpr std::string_view kExclusiveLock = "_el";

bool is_port_lock(const std::string& path) {
  return path.compare(0, kPortLockPrefix.size(), kPortLockPrefix) == 0 &&
         path.size() > kPortLockPrefix.size() + kExclusiveLock.size() &&
         path.compare(path.size() - kExclusiveLock.size(), kExclusiveLock.size(), kExclusiveLock) == 0;
}

}  // namespace

std::vector<std::string> port_locks_held_by(pid_t pid) {
  std::vector<std::string> locks;
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (!ec && is_port_lock(target)) locks.push_back(target);
  }
  return locks;
}

void PortTombstones::hold(const std::vector<std::string>& lock_paths) {
  for (const std::string& path : lock_paths) {
    // A port its owner closed on its way out is gone, and nobody's to take.
    std::error_code ec;
    if (!fs::exists(path.substr(0, path.size() - kExclusiveLock.size()), ec)) continue;
    // 0666, as Fast DDS makes its locks, so that any user's process may test it.
    const mode_t old_mask = umask(0);
    const int fd = open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    umask(old_mask);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      close(fd);
      continue;
    }
    held_.push_back({path, fd});
  }
}

PortTombstones::~PortTombstones() {
  for (const Held& held : held_) {
    const std::string port = held.lock_path.substr(0, held.lock_path.size() - kExclusiveLock.size());
    const std::string name = fs::path(port).filename().string();
    std::error_code ignored;
    fs::remove(port, ignored);
    fs::remove(fs::path(port).parent_path() / ("sem." + name + "_mutex"), ignored);
    fs::remove(held.lock_path, ignored);
    close(held.fd);
  }
}

}  // namespace ddsbot::launcher
