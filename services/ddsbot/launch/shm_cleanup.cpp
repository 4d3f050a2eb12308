#include "launch/shm_cleanup.hpp"

#include <chrono>
#include <filesystem>
#include <vector>

#include "launch/child_process.hpp"

namespace ddsbot::launcher {
namespace {

constexpr auto kCleanerTimeout = std::chrono::seconds(20);

bool fastdds_shm_in_use() {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", ec)) {
    if (entry.path().filename().string().rfind("fastrtps_", 0) == 0) return true;
  }
  return false;
}

// "3 zombie segments cleaned" in the cleaner's lines: 3; 0 when absent.
int count_in(const std::vector<std::string>& lines, const std::string& what) {
  for (const std::string& line : lines) {
    const std::size_t at = line.find(" " + what);
    if (at == std::string::npos) continue;
    try {
      return std::stoi(line.substr(0, at));
    } catch (const std::exception&) {
      return 0;
    }
  }
  return 0;
}

}  // namespace

std::optional<ShmCleanup> clean_fastdds_shm() {
  if (!fastdds_shm_in_use()) return std::nullopt;
  ShmCleanup result;
  const std::optional<std::string> tool = find_executable("fastdds");
  if (!tool) {
    result.problem = "fastdds (Debian: fastdds-tools) not found";
    return result;
  }
  const FinishedProgram cleaner = run_to_end(*tool, {"shm", "clean"}, kCleanerTimeout);
  if (cleaner.timed_out) {
    result.problem = "fastdds shm clean took longer than 20 s";
  } else if (cleaner.exit.failed()) {
    result.problem = "fastdds shm clean " + cleaner.exit.describe();
  }
  result.zombie_segments = count_in(cleaner.lines, "zombie segments cleaned");
  result.zombie_ports = count_in(cleaner.lines, "zombie ports cleaned");
  return result;
}

}  // namespace ddsbot::launcher
