// The launcher as a user meets it: stopping on signals without orphans or
// leftovers, refusing bad configs before starting anything, and --help.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

class StopSignal : public ::testing::TestWithParam<int> {};

TEST_P(StopSignal, StopsEveryServiceWithinTwoSecondsAndLeavesNothingBehind) {
  const int signal_number = GetParam();
  const std::string dir = make_test_dir("stop_signal_" + std::to_string(signal_number));
  std::chrono::steady_clock::time_point signalled;
  std::vector<std::string> shm_files;  // the run's own, over shared memory
  const LaunchResult run = run_launch(realtime_graph(dir, "dds: { transport: automatic }\n"),
                                      140 + signal_number % 10,
                                      {"--duration", "0"}, std::chrono::seconds(60),
                                      [&](const std::string& line, pid_t launcher,
                                          const std::map<std::string, std::vector<pid_t>>& pids) {
                                        if (line.find("[plant] t=1.0 s") != std::string::npos) {
                                          shm_files = shm_files_of(pids);
                                          signalled = std::chrono::steady_clock::now();
                                          kill(launcher, signal_number);
                                        }
                                      });
  const auto stop_time = std::chrono::steady_clock::now() - signalled;
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 128 + signal_number) << run.text();
  EXPECT_LT(stop_time, std::chrono::seconds(2));
  EXPECT_EQ(run.verdict(), "stopped") << run.text();
  // Each service stopped on its own, cleanly, on the launcher's SIGTERM
  // (exit 128 + 15): none had to be killed, none failed.
  ASSERT_EQ(run.summary["services"].size(), 5u) << run.text();
  for (const auto& service : run.summary["services"]) {
    ASSERT_EQ(service["exits"].size(), 1u) << service.dump();
    const auto& exit = service["exits"][0];
    EXPECT_TRUE(exit["while_stopping"].get<bool>()) << service.dump();
    EXPECT_FALSE(exit["signaled"].get<bool>()) << service.dump();
    EXPECT_EQ(exit["code"], 128 + SIGTERM) << service.dump();
  }
  EXPECT_TRUE(run.summary["problems"].empty()) << run.text();
  // The realtime clock's statistics, even when stopped by a signal.
  EXPECT_TRUE(run.has_line("[plant] realtime clock: ")) << run.text();
  ASSERT_EQ(run.pids.size(), 5u);
  for (const auto& [service, pids] : run.pids) {
    for (pid_t pid : pids) EXPECT_FALSE(process_alive(pid)) << service;
  }
  // Shared memory between the services, and every segment, port and lock of
  // theirs gone with them. Other tests' runs may have theirs in /dev/shm
  // meanwhile.
  EXPECT_FALSE(shm_files.empty());
  for (const std::string& name : shm_files) {
    EXPECT_FALSE(std::filesystem::exists("/dev/shm/" + name)) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(IntAndTerm, StopSignal, ::testing::Values(SIGINT, SIGTERM));

TEST(KilledLauncher, TakesItsServicesWithIt) {
  const std::string dir = make_test_dir("killed_launcher");
  std::map<std::string, std::vector<pid_t>> children;
  const LaunchResult run =
      run_launch(realtime_graph(dir), 143, {"--duration", "0"}, std::chrono::seconds(60),
                 [&](const std::string& line, pid_t launcher,
                     const std::map<std::string, std::vector<pid_t>>& pids) {
                   if (line.find("[plant] t=1.0 s") != std::string::npos) {
                     children = pids;
                     kill(launcher, SIGKILL);
                   }
                 });
  EXPECT_EQ(run.exit_code, 128 + SIGKILL);
  ASSERT_EQ(children.size(), 5u);
  // PR_SET_PDEATHSIG sends each child SIGTERM; they shut down on their own.
  for (const auto& [service, pids] : children) {
    for (pid_t pid : pids) EXPECT_TRUE(wait_until_gone(pid, std::chrono::seconds(3))) << service;
  }
}

TEST(BadConfig, ExitsTwoNamesTheSpotAndStartsNothing) {
  const std::string dir = make_test_dir("bad_config");
  const std::string config = write_graph(dir, R"(
controller:
  kp_v_s_per_rd: 2.0
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)");
  const LaunchResult run = run_launch(config, 144, {}, std::chrono::seconds(30));
  EXPECT_EQ(run.exit_code, 2) << run.text();
  // graph_config puts the robot line first, so `controller:` is line 3.
  EXPECT_TRUE(
      run.has_line(config +
                   ":4:3: controller.kp_v_s_per_rd: unknown key 'kp_v_s_per_rd'; did you mean "
                   "'kp_v_s_per_rad'?"))
      << run.text();
  EXPECT_TRUE(run.pids.empty()) << run.text();
}

TEST(BadConfig, EachServiceRefusesItToo) {
  const std::string dir = make_test_dir("bad_config_service");
  const std::string config =
      write_graph(dir,
                  "plant: { clock: sometimes }\nservices:\n  - { name: plant, "
                  "executable: ddsbot-plant, clock: true }\n");
  const LaunchResult run =
      run_program({bin_path("ddsbot-plant"), "--config", config}, std::chrono::seconds(30));
  EXPECT_EQ(run.exit_code, 2) << run.text();
  EXPECT_TRUE(run.has_line("plant.clock: expected one of: lockstep, realtime (got 'sometimes')"))
      << run.text();
}

TEST(BadConfig, MissingProgramIsReportedBeforeAnythingStarts) {
  const std::string dir = make_test_dir("missing_program");
  const std::string config = write_graph(dir, R"(
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: helper, executable: ddsbot-no-such-program }
)");
  const LaunchResult run = run_launch(config, 145, {}, std::chrono::seconds(30));
  EXPECT_EQ(run.exit_code, 2) << run.text();
  EXPECT_TRUE(run.has_line("services[1].executable: program 'ddsbot-no-such-program' not found"))
      << run.text();
  EXPECT_TRUE(run.pids.empty()) << run.text();
}

TEST(CommandLine, HelpAndCheck) {
  for (const char* program : {"ddsbot", "ddsbot-plant", "ddsbot-wheel-controller",
                              "ddsbot-odometry", "ddsbot-scenario"}) {
    const LaunchResult help = run_program({bin_path(program), "--help"}, std::chrono::seconds(10));
    EXPECT_EQ(help.exit_code, 0) << program << "\n" << help.text();
    EXPECT_TRUE(help.has_line("--help")) << program;
  }
  const LaunchResult check = run_program(
      {bin_path("ddsbot"), "check", source_path("config/sim.yaml")}, std::chrono::seconds(10));
  EXPECT_EQ(check.exit_code, 0) << check.text();
  EXPECT_TRUE(check.has_line("ok (5 services in mode simulated)")) << check.text();
}

TEST(CommandLine, HardwareModeIsOneFlagAway) {
  // The default config swaps the plant for the serial gateway in hardware
  // mode, and the gateway becomes the clock.
  const LaunchResult check =
      run_program({bin_path("ddsbot"), "check", source_path("config/sim.yaml"), "--mode",
                   "hardware", "--effective"},
                  std::chrono::seconds(30));
  EXPECT_EQ(check.exit_code, 0) << check.text();
  EXPECT_TRUE(check.has_line("mode: hardware")) << check.text();
  EXPECT_TRUE(check.has_line("ok (5 services in mode hardware)")) << check.text();
  EXPECT_TRUE(check.has_line("    port: \"/dev/ttyACM0\"")) << check.text();
}

TEST(CommandLine, ADiscoveryServerThatIsNotRunningIsNamed) {
  // Every participant waits for the server to introduce it: with none
  // running, nobody hears anybody, and the launcher once named only the
  // services that never said READY.
  const std::string dir = make_test_dir("no_discovery_server");
  const std::string config = write_graph(dir, R"(
dds: { discovery_server: "127.0.0.1:11999" }
run: { startup_timeout_s: 2.0 }
)" + default_services("never", 0.2));
  const LaunchResult run = run_launch(config, 213, {"--duration", "1"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(run.has_problem("no service was heard at all: is the discovery server "
                              "127.0.0.1:11999 running and reachable?"))
      << run.text();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ddsbot::testing
