#include "launch/shm_cleanup.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <system_error>
#include <thread>

#include "launch/fastdds_shm_names.hpp"

// Fast DDS's files (fastdds_shm_names.hpp): a lock that flock(LOCK_EX |
// LOCK_NB) takes is held by no living process; that is Fast DDS's own test
// (RobustExclusiveLock::is_locked).
//
// That test is not enough, and so this is written here rather than left to
// `fastdds shm clean` (Fast DDS 2.9.1, Debian 12), which makes only it:
// - A process that writes to a dead listener's port makes the test and,
//   finding the lock free, deletes the lock file; the port and its
//   semaphore are then left with no lock at all, which the tool never sees.
// - Those writers still map the port. Were it deleted while a restarted
//   listener (a service the launcher brought back) takes over its number,
//   they would keep writing into the deleted file. So nothing that a living
//   process maps is removed, lock or none.
// - The tool's pattern for `_sl` never matches, so the discovery port a
//   killed `transport: shm` run leaves would stay for ever.
// - It costs a quarter of a second of Python start-up (docs/performance.md),
//   too much for every launch of a sweep.
//
// A process making a file creates it, then locks it: a file made within the
// last second may be unlocked only because its maker is between the two, and
// is left alone. A lock file's time says when it was made (a lock does not
// touch it); a segment's says when it was last written, so a segment with a
// lock goes by its lock's. Every file a killed run left was made before its
// graph started.

namespace ddsbot::launcher {
namespace {

namespace fs = std::filesystem;
using namespace fastdds_shm;

constexpr auto kYoungestZombie = std::chrono::seconds(1);

// The names in `dir` that some process maps, from every /proc/PID/maps this
// process may read (its user's processes; root: all).
std::set<std::string> mapped_names(const std::string& dir) {
  const std::string prefix = fs::path(dir).lexically_normal().string() + "/";
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || pid[0] < '0' || pid[0] > '9') continue;
    std::ifstream maps(entry.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const std::size_t at = line.find(prefix);
      if (at == std::string::npos) continue;
      const std::size_t from = at + prefix.size();
      names.insert(line.substr(from, line.find(' ', from) - from));
    }
  }
  return names;
}

// How long until the file at `path` is old enough to be a dead process's:
// zero if it is; none if it cannot be dated (gone meanwhile), which counts
// as young and is not waited for.
std::optional<std::chrono::nanoseconds> youth_left(const fs::path& path) {
  std::error_code ec;
  const auto made = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  const auto age = fs::file_time_type::clock::now() - made;
  if (age >= kYoungestZombie) return std::chrono::nanoseconds(0);
  return std::chrono::duration_cast<std::chrono::nanoseconds>(kYoungestZombie - age);
}

// True if the file at `path` is to be left for its age; one that can be
// dated is counted, with how long it must still wait.
bool left_young(ShmCleanup& result, const fs::path& path) {
  const auto left = youth_left(path);
  if (left && left->count() == 0) return false;
  if (left) {
    ++result.young;
    result.young_for = std::max(result.young_for, std::chrono::ceil<std::chrono::milliseconds>(*left));
  }
  return true;
}

// Held until destroyed: the lock at `path`, if nobody else holds it.
class FreeLock {
 public:
  explicit FreeLock(const fs::path& path)
      : fd_(open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW)) {
    if (fd_ >= 0 && flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      close(fd_);
      fd_ = -1;
    }
  }
  ~FreeLock() {
    if (fd_ >= 0) close(fd_);
  }
  FreeLock(const FreeLock&) = delete;
  FreeLock& operator=(const FreeLock&) = delete;
  bool taken() const { return fd_ >= 0; }

 private:
  int fd_;
};

void remove_quietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

}  // namespace

ShmCleanup clean_fastdds_shm(const std::string& dir) {
  ShmCleanup result;
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (starts_with(name, kPrefix) || starts_with(name, kSemaphorePrefix)) names.insert(name);
  }
  if (ec) {
    result.problem = "cannot read " + dir + ": " + ec.message();
    return result;
  }
  if (names.empty()) return result;
  const std::set<std::string> mapped = mapped_names(dir);
  const auto path = [&](const std::string& name) { return fs::path(dir) / name; };

  for (const std::string& object : names) {
    if (!starts_with(object, kPrefix) || is_lock(object)) continue;
    const bool port = starts_with(object, kPortPrefix);
    const std::string semaphore = semaphore_of(object);
    const std::string exclusive = object + std::string(kExclusiveLock);
    const std::string shared = object + std::string(kSharedLock);
    const std::string lock = names.count(exclusive) ? exclusive
                             : names.count(shared)  ? shared
                                                    : std::string();
    if (mapped.count(object) || mapped.count(semaphore)) {
      ++result.in_use;
      continue;
    }
    // A segment's time is its last write; its lock's, when it was made.
    if (left_young(result, path(lock.empty() ? object : lock))) {
      ++result.in_use;
      continue;
    }
    if (!lock.empty()) {
      FreeLock free(path(lock));
      if (!free.taken()) {
        ++result.in_use;
        continue;
      }
      remove_quietly(path(lock));
    }
    remove_quietly(path(object));
    if (port) remove_quietly(path(semaphore));
    ++(port ? result.zombie_ports : result.zombie_segments);
  }
  // What is left of an object already gone: a free lock, an unmapped semaphore.
  for (const std::string& name : names) {
    const std::string port = port_of_semaphore(name);
    const bool stray = is_lock(name) ? !fs::exists(path(object_of_lock(name)), ec)
                       : !port.empty() ? !fs::exists(path(port), ec)
                                       : false;
    if (!stray || !fs::exists(path(name), ec) || mapped.count(name)) continue;
    if (left_young(result, path(name))) continue;
    if (is_lock(name)) {
      FreeLock free(path(name));
      if (!free.taken()) continue;
    }
    remove_quietly(path(name));
    ++result.stray_files;
  }
  return result;
}

ShmCleanup clean_fastdds_shm_at_end(const std::string& dir) {
  const ShmCleanup first = clean_fastdds_shm(dir);
  if (first.young == 0 || !first.problem.empty()) return first;
  std::this_thread::sleep_for(first.young_for);
  ShmCleanup second = clean_fastdds_shm(dir);
  second.zombie_segments += first.zombie_segments;
  second.zombie_ports += first.zombie_ports;
  second.stray_files += first.stray_files;
  return second;
}

}  // namespace ddsbot::launcher
