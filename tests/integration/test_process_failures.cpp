// A controller killed mid-run: its wheel gets no voltage (the lockstep plant
// refuses to go on; the realtime plant applies 0 V by timeout), and the
// launcher follows that service's restart policy.
#include <gtest/gtest.h>
#include <signal.h>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

const char* const kLongStep = R"(
scenario:
  segments:
    - { type: step, duration_s: 60.0, velocity_rad_s: 1.0 }
)";

TEST(KilledController, IsRestartedUnderOnFailureAndTheRunGoesOn) {
  const std::string dir = make_test_dir("kill_restart");
  const std::string config =
      write_graph(dir, std::string("plant: { clock: lockstep, lockstep_timeout_s: 10.0 }\n") +
                           kLongStep + default_services("on-failure", 1.0));
  const LaunchResult run =
      run_launch(config, 130, {"--duration", "6", "--trace-dir", dir}, std::chrono::seconds(60),
                 kill_service_at("controller_left", "[plant] t=2.0 s"));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  const nlohmann::json controller = run.service("controller_left");
  ASSERT_TRUE(controller.is_object()) << run.text();
  EXPECT_EQ(controller["restarts"], 1);
  EXPECT_EQ(controller["pids"].size(), 2u);
  EXPECT_TRUE(controller["exits"][0]["signaled"].get<bool>());
  EXPECT_EQ(controller["exits"][0]["code"], 9);  // SIGKILL, as sent
  ASSERT_EQ(run.summary["restarts"].size(), 1u);
  EXPECT_EQ(run.summary["restarts"][0]["why"].get<std::string>().rfind("killed by signal 9", 0), 0u);
  EXPECT_EQ(run.verdict(), "complete") << run.text();
  // Every tick up to the end was stepped exactly once.
  const CsvTable plant = read_csv(dir + "/plant.csv");
  ASSERT_EQ(plant.rows.size(), 601u);
  for (std::size_t i = 0; i < plant.rows.size(); ++i) {
    ASSERT_EQ(plant.rows[i][plant.column("tick")], static_cast<double>(i));
  }
}

TEST(KilledController, StopsEverythingUnderPolicyNever) {
  const std::string dir = make_test_dir("kill_never");
  const std::string config = write_graph(dir, std::string("plant: { clock: lockstep }\n") +
                                                  kLongStep + default_services("never", 0.2));
  const LaunchResult run = run_launch(config, 131, {"--duration", "60"}, std::chrono::seconds(60),
                                      kill_service_at("controller_left", "[plant] t=1.0 s"));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(run.has_problem(
      "controller_left failed (restart policy is 'never'): stopping everything"))
      << run.text();
  EXPECT_EQ(run.verdict(), "failed") << run.text();
  for (const auto& [service, pids] : run.pids) {
    for (pid_t pid : pids) EXPECT_FALSE(process_alive(pid)) << service << " pid " << pid;
  }
}

// A realtime run over `transport` whose left controller is SIGKILLed at
// t = 1.0 s and restarted after 0.5 s; its traces in `dir`.
LaunchResult kill_left_controller(const std::string& dir, const std::string& transport,
                                  int domain, const char* duration_s) {
  const std::string config =
      write_graph(dir, "dds: { transport: " + transport + " }\n" +
                           "plant: { clock: realtime, command_timeout_s: 0.05 }\n" + kLongStep +
                           default_services("on-failure", 0.5));
  return run_launch(config, domain, {"--duration", duration_s, "--trace-dir", dir},
                    std::chrono::seconds(60),
                    kill_service_at("controller_left", "[plant] t=1.0 s"));
}

// Over UDP: a dead writer holds nothing of the plant's, so the right wheel
// keeps its voltage throughout (shared memory: the next test).
TEST(KilledController, RealtimePlantAppliesZeroVoltsOnceTheCommandIsStale) {
  const std::string dir = make_test_dir("kill_realtime");
  const LaunchResult run = kill_left_controller(dir, "udp", 132, "3");
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();

  // Under P control at 1 rad/s the left wheel is powered (~0.43 V) before the
  // kill; after it, once the last command is 50 ms old, exactly 0 V, for about
  // the 0.5 s backoff plus the restart; then powered again.
  const CsvTable plant = read_csv(dir + "/plant.csv");
  const std::size_t t_col = plant.column("t_s");
  const std::size_t v_col = plant.column("left_applied_v");
  const std::size_t right_col = plant.column("right_applied_v");
  std::size_t longest_zero_run = 0;
  std::size_t run_length = 0;
  bool powered_after_zero_run = false;
  for (const auto& row : plant.rows) {
    if (row[t_col] < 0.5) continue;  // past the start transient
    if (row[v_col] == 0.0) {
      ++run_length;
      longest_zero_run = std::max(longest_zero_run, run_length);
      EXPECT_NE(row[right_col], 0.0) << "the right wheel keeps its controller, t=" << row[t_col];
    } else {
      if (longest_zero_run >= 40) powered_after_zero_run = true;
      run_length = 0;
    }
  }
  // 0.5 s backoff - 0.05 s timeout = 45 ticks at least without voltage.
  EXPECT_GE(longest_zero_run, 45u);
  EXPECT_TRUE(powered_after_zero_run) << "the restarted controller drives the wheel again";
  if (::testing::Test::HasFailure()) ADD_FAILURE() << run.text();
}

// Over shared memory the controller may die holding the lock of a port, its
// own or the plant's: Fast DDS 2.9.1's lock does not survive its holder, and
// whoever uses that port stalls for the lock's timeout (1 s) before making it
// anew: the plant then hears no wheel (0 V on both) or is itself held up, and
// skips ticks. So no tick-by-tick voltage here. What must hold: the restarted
// controller drives its wheel again, and the run completes with every tick in
// the launcher's summary, which hears the graph over UDP.
TEST(KilledController, OverSharedMemoryTheRestartedControllerDrivesAgain) {
  const std::string dir = make_test_dir("kill_realtime_shm");
  const LaunchResult run = kill_left_controller(dir, "automatic", 195, "6");
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.verdict(), "complete") << run.text();
  EXPECT_EQ(run.service("controller_left")["restarts"], 1) << run.text();
  // The 0.5 s backoff, a start and a lock timeout or two, all well inside the
  // 5 s after the kill: driven in the last second.
  const CsvTable plant = read_csv(dir + "/plant.csv");
  const std::size_t t_col = plant.column("t_s");
  const std::size_t v_col = plant.column("left_applied_v");
  std::size_t driven_late = 0;
  for (const auto& row : plant.rows) {
    if (row[t_col] >= 5.0 && row[v_col] != 0.0) ++driven_late;
  }
  EXPECT_GT(driven_late, 0u) << run.text();
}

TEST(SilentWheel, LockstepPlantNamesItAndTheRunFails) {
  const std::string dir = make_test_dir("silent_wheel");
  const std::string config = write_graph(dir, R"(
plant: { clock: lockstep, lockstep_timeout_s: 0.5 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }
  - { name: scenario, executable: ddsbot-scenario }
)");
  const LaunchResult run = run_launch(config, 133, {"--duration", "5"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(
      run.has_problem("lockstep: no command from wheel left for tick 0 (t=0.00 s) within 0.5 s"))
      << run.text();
  EXPECT_EQ(run.service("plant")["exits"][0]["code"], 3) << run.text();
}

}  // namespace
}  // namespace ddsbot::testing

namespace ddsbot::testing {
namespace {

TEST(KilledScenario, ControllersCommandZeroOnceTheSetpointIsHalfASecondOld) {
  const std::string dir = make_test_dir("kill_scenario");
  const std::string config = write_graph(dir, std::string(R"(
plant: { clock: realtime }
controller: { setpoint_timeout_s: 0.5 }
)") + kLongStep + R"(
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }
  - { name: scenario, executable: ddsbot-scenario, restart: on-failure, backoff_s: 2.0 }
)");
  const LaunchResult run =
      run_launch(config, 134, {"--duration", "4", "--trace-dir", dir}, std::chrono::seconds(60),
                 kill_service_at("scenario", "[plant] t=1.0 s"));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();

  // The last setpoint keeps the wheels under control for 0.5 s of message
  // time, then both get exactly 0 V until the restarted scenario (2 s backoff)
  // speaks again: at least 2.0 - 0.5 = 1.5 s, 150 ticks, minus scheduling slack.
  const CsvTable plant = read_csv(dir + "/plant.csv");
  const std::size_t left = plant.column("left_applied_v");
  const std::size_t right = plant.column("right_applied_v");
  std::size_t longest = 0;
  std::size_t current = 0;
  for (const auto& row : plant.rows) {
    if (row[plant.column("t_s")] < 0.5) continue;  // past the start transient
    current = row[left] == 0.0 && row[right] == 0.0 ? current + 1 : 0;
    longest = std::max(longest, current);
  }
  EXPECT_GE(longest, 140u);
  EXPECT_LE(longest, 250u) << "the restarted scenario brings control back";
}

}  // namespace
}  // namespace ddsbot::testing
