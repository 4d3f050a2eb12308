// A restarted service continues the run it is part of: its trace goes on in
// the same file, it reads the config the run started with (not the file as
// it is now), odometry resumes from its last estimate (over shared memory
// too, leaving nothing in /dev/shm), and the summary lists every restart. A
// service that fails on its configuration is not restarted.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(prefix, 0) == 0) ++n;
  return n;
}

TEST(Restart, AppendsTheTraceAndReadsTheConfigTheRunStartedWith) {
  const std::string dir = make_test_dir("restart_state");
  const std::string config = write_graph(dir, R"(
plant: { clock: lockstep, lockstep_timeout_s: 10.0 }
scenario:
  segments:
    - { type: step, duration_s: 60.0, velocity_rad_s: 1.0 }
)" + default_services("on-failure", 0.5));
  const LaunchResult run =
      run_launch(config, 160, {"--duration", "4", "--trace-dir", dir}, std::chrono::seconds(60),
                 [&, done = false](const std::string& line, pid_t,
                                   const std::map<std::string, std::vector<pid_t>>& pids) mutable {
                   if (done || line.find("[plant] t=2.0 s") == std::string::npos) return;
                   done = true;
                   // Whatever the file says now, the run goes on with what it said at launch.
                   write_file(config, "this: [is not a config\n");
                   kill(pids.at("controller_left").back(), SIGKILL);
                 });
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.pids.at("controller_left").size(), 2u);
  // One header, then the rows of both instances, the last answering tick 400.
  const std::string trace = read_file(dir + "/controller_left.csv");
  EXPECT_EQ(count_lines_starting(trace, "state_seq,"), 1u);
  const CsvTable table = read_csv(dir + "/controller_left.csv");
  // The states are best effort, with no history for a late joiner: the second
  // instance starts at the tick the plant waits on, which it re-sends. So the
  // ticks only go up, with a hole only where the killed instance's last rows
  // were still in its buffer (a few), and none answered twice.
  ASSERT_GT(table.rows.size(), 350u);
  const std::size_t seq = table.column("state_seq");
  for (std::size_t i = 1; i < table.rows.size(); ++i) {
    ASSERT_GT(table.rows[i][seq], table.rows[i - 1][seq]) << "row " << i;
  }
  EXPECT_EQ(table.rows.back()[seq], 400.0);
  // The summary lists the restart and what ended the previous instance.
  ASSERT_EQ(run.summary["restarts"].size(), 1u) << run.text();
  EXPECT_EQ(run.summary["restarts"][0]["service"], "controller_left");
  EXPECT_EQ(run.summary["restarts"][0]["why"], "killed by signal 9 (Killed)");
}

// Over every transport. Over shared memory the restarted odometry must not
// take its dead predecessor's port, into whose old segment the launcher
// would go on writing the one resume sample (port_tombstones.hpp).
class RestartOver : public ::testing::TestWithParam<const char*> {};

TEST_P(RestartOver, OdometryResumesFromItsLastEstimate) {
  const std::string transport = GetParam();
  // Straight ahead at 0.05 m/s for 4 s; odometry is killed at 1 s. Started
  // again from pose 0 it would end 0.05 m short; resumed, it ends where the
  // ground truth is, within the quantization bound of the path test (well
  // under a millimetre for 1 m straight). In real time, so that the restart
  // (0.1 s of backoff, then the process's start) lands well inside the run
  // however fast the machine: in lockstep it raced the run's end.
  const std::string dir = make_test_dir("restart_odometry_" + transport);
  const std::string config = write_graph(dir, "dds: { transport: " + transport + " }\n" + R"(
plant: { clock: realtime }
scenario:
  segments:
    - { type: straight, duration_s: 60.0, speed_m_s: 0.05 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }
  - { name: odometry, executable: ddsbot-odometry, restart: on-failure, backoff_s: 0.1 }
  - { name: scenario, executable: ddsbot-scenario }
)");
  // What the run's processes (the launcher's too) map or hold in /dev/shm,
  // the killed odometry's before the kill and its successor's later: once
  // the launcher has ended, none of it may be left, though the dead one's
  // ports never lose a user and Fast DDS never removes them.
  std::set<std::string> files;
  const LineHook kill = kill_service_at("odometry", "[plant] t=1.0 s");
  const auto note_files = [&](pid_t launcher, const std::map<std::string, std::vector<pid_t>>& pids) {
    auto all = pids;
    all["launcher"] = {launcher};
    for (const std::string& name : shm_files_of(all)) files.insert(name);
  };
  const LaunchResult run = run_launch(
      config, transport == "udp" ? 161 : transport == "automatic" ? 163 : 164,
      {"--duration", "4", "--trace-dir", dir}, std::chrono::seconds(60),
      [&](const std::string& line, pid_t launcher, const std::map<std::string, std::vector<pid_t>>& pids) {
        if (line.rfind("[plant] t=1.0 s", 0) == 0 || line.rfind("[plant] t=3.0 s", 0) == 0) {
          note_files(launcher, pids);
        }
        kill(line, launcher, pids);
      });
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(files.empty(), transport == "udp") << run.text();
  for (const std::string& name : files) EXPECT_FALSE(fs::exists("/dev/shm/" + name)) << name;
  EXPECT_TRUE(run.has_line("[odometry] restarted: resuming from the estimate of tick"))
      << run.text();
  EXPECT_LT(1e3 * run.summary["pose"]["position_error_m"].get<double>(), 1.0) << run.text();
  EXPECT_EQ(count_lines_starting(read_file(dir + "/odometry.csv"), "seq,"), 1u);
}

INSTANTIATE_TEST_SUITE_P(Restart, RestartOver, ::testing::Values("udp", "automatic", "shm"));

TEST(Restart, NotForAServiceWhoseConfigurationIsBad) {
  // "--wheel middle" is refused with exit code 2: restarting cannot help.
  const std::string dir = make_test_dir("restart_bad_config");
  const std::string config = write_graph(dir, R"(
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, middle],
      restart: on-failure, max_restarts: 3, backoff_s: 0.1 }
)");
  const LaunchResult run = run_launch(config, 162, {"--duration", "5"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(
      run.has_problem("controller_left failed (bad configuration: it would fail "
                      "the same way again): stopping everything"))
      << run.text();
  EXPECT_EQ(run.service("controller_left")["pids"].size(), 1u);
  EXPECT_EQ(run.service("controller_left")["exits"][0]["code"], 2);
}

}  // namespace
}  // namespace ddsbot::testing
