#include "launch/shm_cleanup.hpp"

#include <poll.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "launch/child_process.hpp"

namespace ddsbot::launcher {
namespace {

constexpr auto kCleanerTimeout = std::chrono::seconds(20);

}  // namespace

bool fastdds_shm_in_use() {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm", ec)) {
    if (entry.path().filename().string().rfind("fastrtps_", 0) == 0) return true;
  }
  return false;
}

int count_in(const std::string& output, const std::string& what) {
  // Lines such as "3 zombie segments cleaned".
  const std::size_t at = output.find(" " + what);
  if (at == std::string::npos) return 0;
  std::size_t start = output.rfind('\n', at);
  start = start == std::string::npos ? 0 : start + 1;
  try {
    return std::stoi(output.substr(start, at - start));
  } catch (const std::exception&) {
    return 0;
  }
}

std::optional<ShmCleanup> clean_fastdds_shm() {
  if (!fastdds_shm_in_use()) return std::nullopt;
  ShmCleanup result;
  const std::optional<std::string> tool = find_executable("fastdds");
  if (!tool) {
    result.problem = "fastdds (Debian: fastdds-tools) not found";
    return result;
  }
  ChildProcess cleaner(*tool, {"shm", "clean"});
  std::vector<std::string> lines;
  const auto deadline = std::chrono::steady_clock::now() + kCleanerTimeout;
  while (!cleaner.poll_exit()) {
    cleaner.read_output(lines);
    if (std::chrono::steady_clock::now() > deadline) {
      cleaner.send_signal(SIGKILL);
      result.problem = "fastdds shm clean took longer than 20 s";
    }
    pollfd pfd{cleaner.output_fd(), POLLIN, 0};
    poll(&pfd, 1, 20);
  }
  cleaner.read_output(lines);
  std::string output;
  for (const std::string& line : lines) output += line + "\n";
  const ExitInfo& exit = *cleaner.exit_info();
  if (result.problem.empty() && exit.failed()) result.problem = "fastdds shm clean " + exit.describe();
  result.zombie_segments = count_in(output, "zombie segments cleaned");
  result.zombie_ports = count_in(output, "zombie ports cleaned");
  return result;
}

}  // namespace ddsbot::launcher
