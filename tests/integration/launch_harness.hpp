// Runs the real `ddsbot launch` as a child process for integration tests:
// each test writes its own config, uses its own DDS domain and trace folder,
// and waits on the launcher's output lines (never on sleeps), with a timeout.
#pragma once

#include <sys/types.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ddsbot::testing {

struct LaunchResult {
  int exit_code = -1;  // 128 + signal if the launcher was killed
  bool timed_out = false;
  std::vector<std::string> lines;
  std::map<std::string, std::vector<pid_t>> pids;  // service -> every pid it had
  // What `ddsbot launch --summary-json` wrote (run_launch asks for it); null
  // when it wrote none (a config refused before anything started).
  nlohmann::json summary;

  bool has_line(const std::string& fragment) const;
  std::string text() const;

  // From the summary: the verdict ("complete", "failed", "stopped").
  std::string verdict() const;
  // A problem the launcher found, or a failure a service reported, that
  // contains `fragment`.
  bool has_problem(const std::string& fragment) const;
  // Segment `number`'s mean speed of `wheel` ("left", "right"); NaN if absent.
  double segment_mean(int number, const std::string& wheel) const;
  // The summary's entry of service `name` (pids, restarts, exits); null if none.
  nlohmann::json service(const std::string& name) const;
};

// Called for each output line; the launcher's pid lets a test signal it.
using LineHook = std::function<void(const std::string& line, pid_t launcher_pid,
                                    const std::map<std::string, std::vector<pid_t>>& pids)>;

LaunchResult run_program(const std::vector<std::string>& argv, std::chrono::seconds timeout,
                         const LineHook& hook = {});

// bin/ddsbot launch CONFIG --domain N [extra...], and its --summary-json.
LaunchResult run_launch(const std::string& config_path, int domain_id,
                        const std::vector<std::string>& extra, std::chrono::seconds timeout,
                        const LineHook& hook = {});
// The same for any command line that ends in `ddsbot launch ...` options
// (under `ip netns exec`, say): --summary-json is appended.
LaunchResult run_launch_argv(std::vector<std::string> argv, std::chrono::seconds timeout,
                             const LineHook& hook = {});

std::string bin_path(const std::string& program);
std::string source_path(const std::string& relative);

// A fresh folder for one test's files, removed when the test ends.
std::string make_test_dir(const std::string& name);
void write_file(const std::string& path, const std::string& text);
std::string read_file(const std::string& path);

// A graph config: the default services and robot, with the given YAML
// sections (plant:, controller:, scenario:, services: ...) replacing defaults.
std::string graph_config(const std::string& sections);
// The default five services; restart policy and backoff for the controllers.
std::string default_services(const std::string& controller_restart, double backoff_s);
// Writes graph_config(sections) to dir/graph.yaml and returns that path.
std::string write_graph(const std::string& dir, const std::string& sections);
// Writes dir/robot.yaml: config/robot.yaml with some values changed (as YAML
// text, such as "0.002"; empty: as it is). A graph in `dir` uses it as
// `robot: robot.yaml`.
struct RobotChanges {
  std::string sample_period_s;
  std::string port;  // hardware.port
  std::string baud;  // hardware.baud
};
void write_robot(const std::string& dir, const RobotChanges& changes);
// The same with another sample period only.
void write_robot_with_period(const std::string& dir, const std::string& period_s);

// Lockstep sections with seeded noise and every kind of reference, so that
// nothing in two runs' outputs is trivially equal.
extern const char* const kNoisyLockstepPath;

// The default services with a realtime plant, stepping to 1 rad/s for 600 s:
// a graph that runs until stopped. Written into `dir`; returns its path.
std::string realtime_graph(const std::string& dir, const std::string& sections = "");

// A hook that sends `signal_number` to the newest process of `service` once a
// line containing `when` appears (once).
LineHook signal_service_at(const std::string& service, const std::string& when, int signal_number);
// The same with SIGKILL.
LineHook kill_service_at(const std::string& service, const std::string& when);

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const;
};
CsvTable read_csv(const std::string& path);

bool process_alive(pid_t pid);
// Waits on the process itself (pidfd), bounded: true once it is gone.
bool wait_until_gone(pid_t pid, std::chrono::milliseconds timeout);
// The files in /dev/shm (names) that the processes map or hold open: their
// shared-memory segments, ports, semaphores and locks, and no other run's.
std::vector<std::string> shm_files_of(const std::map<std::string, std::vector<pid_t>>& pids);
// The pid of a process whose command line holds every one of `fragments`
// (argv joined by NULs, so "launch" + '\0' matches the whole argument), or 0.
pid_t find_process(const std::vector<std::string>& fragments);

}  // namespace ddsbot::testing
