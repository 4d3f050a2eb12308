// How Fast DDS 2.x names its files in /dev/shm, said once for the launcher's
// cleaner (shm_cleanup) and its hold on dead services' ports
// (port_tombstones): `fastrtps_<16 hex>` a segment, `fastrtps_port<N>` a
// port; beside each a lock, `_el` (held exclusive by its owner) or `_sl`
// (held shared by every reader of a shared port); a port's semaphore is
// `sem.fastrtps_port<N>_mutex`.
#pragma once

#include <string>
#include <string_view>

namespace ddsbot::launcher::fastdds_shm {

inline constexpr const char* kDir = "/dev/shm";
inline constexpr std::string_view kPrefix = "fastrtps_";
inline constexpr std::string_view kPortPrefix = "fastrtps_port";
inline constexpr std::string_view kSemaphorePrefix = "sem.fastrtps_";
inline constexpr std::string_view kExclusiveLock = "_el";
inline constexpr std::string_view kSharedLock = "_sl";
inline constexpr std::size_t kLockSuffixSize = 3;  // either lock's

inline bool starts_with(const std::string& text, std::string_view start) {
  return text.compare(0, start.size(), start) == 0;
}

inline bool ends_with(const std::string& text, std::string_view end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

inline bool is_lock(const std::string& name) {
  return ends_with(name, kExclusiveLock) || ends_with(name, kSharedLock);
}

// The segment or port a lock file is beside.
inline std::string object_of_lock(const std::string& lock) {
  return lock.substr(0, lock.size() - kLockSuffixSize);
}

// A port's semaphore, and the port a semaphore is of ("" if it is none).
inline std::string semaphore_of(const std::string& port) { return "sem." + port + "_mutex"; }
inline std::string port_of_semaphore(const std::string& name) {
  constexpr std::string_view kSuffix = "_mutex";
  if (!starts_with(name, kSemaphorePrefix) || !ends_with(name, kSuffix)) return {};
  return name.substr(4, name.size() - 4 - kSuffix.size());
}

}  // namespace ddsbot::launcher::fastdds_shm
