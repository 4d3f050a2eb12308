#include "launch_harness.hpp"

#include "scratch_dir.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ddsbot::testing {

bool LaunchResult::has_line(const std::string& fragment) const {
  for (const std::string& line : lines) {
    if (line.find(fragment) != std::string::npos) return true;
  }
  return false;
}

std::string LaunchResult::text() const {
  std::string all;
  for (const std::string& line : lines) all += line + "\n";
  return all;
}

LaunchResult run_program(const std::vector<std::string>& argv, std::chrono::seconds timeout,
                         const LineHook& hook) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> storage = argv;
  std::vector<char*> args;
  for (std::string& arg : storage) args.push_back(arg.data());
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);

  LaunchResult result;
  const std::regex started(R"(\[launch\] started (\S+) \(pid (\d+)\))");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string partial;
  char buffer[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      result.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    if (poll(&pfd, 1, static_cast<int>(left.count())) <= 0) continue;
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    partial.append(buffer, static_cast<std::size_t>(n));
    for (std::size_t newline; (newline = partial.find('\n')) != std::string::npos;) {
      std::string line = partial.substr(0, newline);
      partial.erase(0, newline + 1);
      std::smatch match;
      if (std::regex_search(line, match, started)) {
        result.pids[match[1]].push_back(static_cast<pid_t>(std::stol(match[2])));
      }
      result.lines.push_back(line);
      if (hook) hook(line, pid, result.pids);
    }
  }
  if (!partial.empty()) result.lines.push_back(partial);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

LaunchResult run_launch(const std::string& config_path, int domain_id,
                        const std::vector<std::string>& extra, std::chrono::seconds timeout,
                        const LineHook& hook) {
  std::vector<std::string> argv{bin_path("ddsbot"), "launch", config_path, "--domain",
                                std::to_string(domain_id)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run_launch_argv(argv, timeout, hook);
}

LaunchResult run_launch_argv(std::vector<std::string> argv, std::chrono::seconds timeout,
                             const LineHook& hook) {
  static std::atomic<int> calls{0};
  const std::string summary_path = (std::filesystem::path(::testing::TempDir()) /
                                    ("ddsbot_summary_" + std::to_string(getpid()) + "_" +
                                     std::to_string(++calls) + ".json"))
                                       .string();
  argv.push_back("--summary-json");
  argv.push_back(summary_path);
  LaunchResult result = run_program(argv, timeout, hook);
  std::ifstream in(summary_path);
  if (in) {
    try {
      result.summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      ADD_FAILURE() << summary_path << ": " << e.what();
    }
  }
  std::error_code ignored;
  std::filesystem::remove(summary_path, ignored);
  return result;
}

std::string LaunchResult::verdict() const {
  return summary.is_object() && summary.contains("verdict") ? summary["verdict"].get<std::string>()
                                                            : "";
}

bool LaunchResult::has_problem(const std::string& fragment) const {
  if (!summary.is_object()) return false;
  for (const char* key : {"problems", "failures"}) {
    for (const auto& text : summary[key]) {
      if (text.get<std::string>().find(fragment) != std::string::npos) return true;
    }
  }
  return false;
}

double LaunchResult::segment_mean(int number, const std::string& wheel) const {
  if (!summary.is_object()) return NAN;
  for (const auto& segment : summary["segments"]) {
    if (segment["number"] == number) {
      const auto& mean = segment["wheels"][wheel]["mean_rad_s"];
      return mean.is_number() ? mean.get<double>() : NAN;
    }
  }
  return NAN;
}

nlohmann::json LaunchResult::service(const std::string& name) const {
  if (!summary.is_object()) return nullptr;
  for (const auto& entry : summary["services"]) {
    if (entry["name"] == name) return entry;
  }
  return nullptr;
}

std::string bin_path(const std::string& program) {
  // DDSBOT_TEST_BIN_DIR runs the tests against other executables (an older
  // build, to see a test fail before its fix).
  const char* other = std::getenv("DDSBOT_TEST_BIN_DIR");
  return std::string(other != nullptr && *other != '\0' ? other : DDSBOT_BIN_DIR) + "/" + program;
}

std::string source_path(const std::string& relative) {
  return std::string(DDSBOT_SOURCE_DIR) + "/" + relative;
}

std::string make_test_dir(const std::string& name) { return scratch_dir(name); }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string default_services(const std::string& controller_restart, double backoff_s) {
  std::ostringstream s;
  s << "services:\n"
    << "  - { name: plant, executable: ddsbot-plant, clock: true }\n";
  for (const char* wheel : {"left", "right"}) {
    s << "  - { name: controller_" << wheel
      << ", executable: ddsbot-wheel-controller, args: [--wheel, " << wheel
      << "], restart: " << controller_restart << ", max_restarts: 3, backoff_s: " << backoff_s
      << " }\n";
  }
  s << "  - { name: odometry, executable: ddsbot-odometry }\n"
    << "  - { name: scenario, executable: ddsbot-scenario }\n";
  return s.str();
}

std::string graph_config(const std::string& sections) {
  return "robot: " + source_path("config/robot.yaml") + "\n" + sections;
}

std::string write_graph(const std::string& dir, const std::string& sections) {
  const std::string path = dir + "/graph.yaml";
  write_file(path, graph_config(sections));
  return path;
}

void write_robot(const std::string& dir, const RobotChanges& changes) {
  std::string robot = read_file(source_path("config/robot.yaml"));
  const auto change = [&](const std::string& key, const std::string& value) {
    if (value.empty()) return;
    const std::size_t at = robot.find(key);
    if (at == std::string::npos) throw std::runtime_error("config/robot.yaml has no " + key);
    const std::size_t end = robot.find_first_of(" \n", at + key.size() + 1);
    robot.replace(at, end - at, key + " " + value);
  };
  // Keys at the start of their line, so that no comment matches.
  change("\nsample_period_s:", changes.sample_period_s);
  change("\n  port:", changes.port);
  change("\n  baud:", changes.baud);
  write_file(dir + "/robot.yaml", robot);
}

void write_robot_with_period(const std::string& dir, const std::string& period_s) {
  write_robot(dir, RobotChanges{period_s, "", ""});
}

const char* const kNoisyLockstepPath = R"(
plant:
  clock: lockstep
  noise: { enabled: true, power: 1.0e-4, sample_time_s: 0.01, seed: 7 }
scenario:
  segments:
    - { type: step, duration_s: 1.0, velocity_rad_s: 1.0 }
    - { type: arc, duration_s: 1.0, speed_m_s: 0.03, angular_rad_s: 0.3 }
    - { type: spin, duration_s: 1.0, angular_rad_s: 0.5 }
)";

std::string realtime_graph(const std::string& dir, const std::string& sections) {
  return write_graph(dir, sections + R"(
plant: { clock: realtime }
scenario:
  segments:
    - { type: step, duration_s: 600.0, velocity_rad_s: 1.0 }
)" + default_services("never", 0.2));
}

LineHook signal_service_at(const std::string& service, const std::string& when, int signal_number) {
  return [service, when, signal_number, done = false](
             const std::string& line, pid_t,
             const std::map<std::string, std::vector<pid_t>>& pids) mutable {
    if (done || line.find(when) == std::string::npos) return;
    done = true;
    kill(pids.at(service).back(), signal_number);
  };
}

LineHook kill_service_at(const std::string& service, const std::string& when) {
  return signal_service_at(service, when, SIGKILL);
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw std::out_of_range("no column " + name);
}

CsvTable read_csv(const std::string& path) {
  CsvTable table;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty or missing " + path);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) table.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    table.rows.push_back(std::move(row));
  }
  return table;
}

pid_t find_process(const std::vector<std::string>& fragments) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline;
    try {
      cmdline = read_file((entry.path() / "cmdline").string());
    } catch (const std::exception&) {
      continue;  // it ended meanwhile
    }
    bool all = true;
    for (const std::string& fragment : fragments) all = all && cmdline.find(fragment) != std::string::npos;
    if (all) return static_cast<pid_t>(std::stoi(name));
  }
  return 0;
}

bool wait_until_gone(pid_t pid, std::chrono::milliseconds timeout) {
  const int fd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  if (fd < 0) return !process_alive(pid);
  pollfd pfd{fd, POLLIN, 0};
  const int ready = poll(&pfd, 1, static_cast<int>(timeout.count()));
  close(fd);
  return ready > 0 || !process_alive(pid);
}

std::vector<std::string> shm_files_of(const std::map<std::string, std::vector<pid_t>>& pids) {
  const std::string shm = "/dev/shm/";
  std::set<std::string> names;
  const auto note = [&](const std::string& path) {
    if (path.rfind(shm, 0) == 0) names.insert(path.substr(shm.size()));
  };
  for (const auto& [service, service_pids] : pids) {
    for (pid_t pid : service_pids) {
      const std::string proc = "/proc/" + std::to_string(pid);
      // A maps line ends in the mapped file's path (" (deleted)" once unlinked).
      std::ifstream maps(proc + "/maps");
      for (std::string line; std::getline(maps, line);) {
        const std::size_t at = line.find(shm);
        if (at != std::string::npos) note(line.substr(at, line.find(' ', at) - at));
      }
      std::error_code ec;
      for (const auto& fd : std::filesystem::directory_iterator(proc + "/fd", ec)) {
        note(std::filesystem::read_symlink(fd.path(), ec).string());
      }
    }
  }
  return {names.begin(), names.end()};
}

bool process_alive(pid_t pid) {
  // A zombie waiting for init to reap it is as dead as it gets.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const std::size_t close_paren = text.rfind(')');
  return close_paren == std::string::npos || close_paren + 2 >= text.size() ||
         text[close_paren + 2] != 'Z';
}

}  // namespace ddsbot::testing
