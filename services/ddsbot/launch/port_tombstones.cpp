#include "launch/port_tombstones.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "launch/fastdds_shm_names.hpp"

namespace ddsbot::launcher {
namespace {

namespace fs = std::filesystem;
using namespace fastdds_shm;

bool is_port_lock(const fs::path& path) {
  const std::string name = path.filename().string();
  return path.parent_path() == kDir && starts_with(name, kPortPrefix) &&
         ends_with(name, kExclusiveLock);
}

}  // namespace

std::vector<std::string> port_locks_held_by(pid_t pid) {
  std::vector<std::string> locks;
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const fs::path target = fs::read_symlink(fd.path(), ec);
    if (!ec && is_port_lock(target)) locks.push_back(target.string());
  }
  return locks;
}

void PortTombstones::hold(const std::set<std::string>& lock_paths) {
  for (const std::string& path : lock_paths) {
    // A port its owner closed on its way out is gone, and nobody's to take.
    std::error_code ec;
    if (!fs::exists(object_of_lock(path), ec)) continue;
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

PortTombstones::~PortTombstones() { release(); }

void PortTombstones::release() {
  for (const Held& held : held_) {
    const fs::path port = object_of_lock(held.lock_path);
    std::error_code ignored;
    fs::remove(port, ignored);
    fs::remove(port.parent_path() / semaphore_of(port.filename().string()), ignored);
    fs::remove(held.lock_path, ignored);
    close(held.fd);
  }
  held_.clear();
}

}  // namespace ddsbot::launcher
