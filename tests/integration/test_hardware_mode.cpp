// Hardware mode end to end, against the real firmware binary on a simulated
// ATmega328P (ddsbot-simavr) whose serial port the gateway opens: the
// course's closed-loop step, a killed gateway, link faults, and the errors a
// user meets first. These run in real time, a few seconds each.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include <functional>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

// Hardware mode on the simulated Uno, its port in the test's folder; its
// right wheel is mirrored (simavr.mirrored_right's default), as on the robot,
// and the robot file (config/robot.yaml's, copied with that port) inverts it.
// The controllers and the scenario, whose references they need within
// setpoint_timeout_s, are the control path (launch --rt).
std::string hardware_graph(
    const std::string& dir, const std::string& sections,
    const std::string& gateway_entry =
        "  - { name: gateway, executable: ddsbot-serial-gateway, clock: "
        "true }\n",
    const std::string& simavr_entry = "  - { name: simavr, executable: ddsbot-simavr }\n",
    const std::string& period_s = "", const std::string& baud = "") {
  write_robot(dir, RobotChanges{period_s, dir + "/uno", baud});
  const std::string path = dir + "/graph.yaml";
  write_file(path, "robot: robot.yaml\n"
                   "mode: hardware\n" +
                       sections + "services:\n" + simavr_entry + gateway_entry +
                       "  - { name: controller_left, executable: ddsbot-wheel-controller, "
                       "args: [--wheel, left], control_path: true }\n"
                       "  - { name: controller_right, executable: ddsbot-wheel-controller, "
                       "args: [--wheel, right], control_path: true }\n"
                       "  - { name: odometry, executable: ddsbot-odometry }\n"
                       "  - { name: scenario, executable: ddsbot-scenario, control_path: true }\n");
  return path;
}

// The number after `label` in the summary line that has it.
double number_after(const LaunchResult& run, const std::string& label) {
  const std::regex pattern(std::regex_replace(label, std::regex(R"([\[\]().*+?])"), R"(\$&)") +
                           R"(\s*(-?\d+(\.\d+)?))");
  for (const std::string& line : run.lines) {
    std::smatch match;
    if (std::regex_search(line, match, pattern)) return std::stod(match[1]);
  }
  ADD_FAILURE() << "no '" << label << "' in\n" << run.text();
  return NAN;
}

const char* const kStep = R"(
scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }
)";

// Both wheels' means over the step segment's last second, in the summary,
// within `tolerance` of the P loop's K*Kp/(1+K*Kp) = 4.4/5.4.
void expect_p_steady_state(const LaunchResult& run, double tolerance) {
  for (const char* wheel : {"left", "right"}) {
    EXPECT_NEAR(run.segment_mean(2, wheel), 4.4 / 5.4, tolerance) << wheel << "\n" << run.text();
  }
}

// The summary's link health: a number of it.
double link_value(const LaunchResult& run, const char* key) {
  const auto& link = run.summary["link"];
  if (!link.is_object() || !link[key].is_number()) {
    ADD_FAILURE() << "no link." << key << " in the summary:\n" << run.text();
    return NAN;
  }
  return link[key].get<double>();
}

// A clean link: nothing lost on the way, no frame garbled.
void expect_clean_link(const LaunchResult& run) {
  for (const char* key : {"frames_lost", "crc_errors", "framing_errors", "version_errors"}) {
    EXPECT_EQ(link_value(run, key), 0.0) << key << "\n" << run.text();
  }
}

double position_error_mm(const LaunchResult& run) {
  const auto& pose = run.summary["pose"];
  return pose.is_object() ? 1e3 * pose["position_error_m"].get<double>() : NAN;
}

// The control path under SCHED_FIFO (launch --rt), as on the robot: a busy
// machine then cannot make the graph miss the gateway's 8 ms command
// deadline, which sends 0 V (the fail-safe) and lowers the step's mean. (A
// run without the permission is said and goes on without it.)
const char* const kRealtime = "--rt";

TEST(HardwareMode, TheCoursesClosedLoopStepOnTheSimulatedArduino) {
  const std::string dir = make_test_dir("hw_step");
  const LaunchResult run = run_launch(hardware_graph(dir, kStep), 175,
                                      {"--duration", "4", "--trace-dir", dir, kRealtime},
                                      std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  // As in simulated mode: K*Kp/(1+K*Kp) = 4.4/5.4 = 0.8148 rad/s. The mean
  // over the last second is counts/1 s, off by at most a count, 0.0020; the
  // loop settles between two PWM steps, half a step 7.8/255/2 V moving it by
  // K/(1+L)*0.0153 = 0.0062 rad/s; the sample delay has no static effect.
  // Edge timing measures the speed to 1e-4 rad/s. Sum: 0.0082, allowed 0.0094.
  expect_p_steady_state(run, 0.0094);
  // The link was clean, and odometry matches the simulated truth.
  expect_clean_link(run);
  EXPECT_LT(position_error_mm(run), 1.0) << run.text();
  // The firmware's work per sample stays below 20 % of the period.
  EXPECT_LT(number_after(run, "cycles, p99"), 0.2 * 160000) << run.text();
}

// The default hardware graph at 1 Mbaud, with the robot's sample period changed.
std::string at_one_megabaud(const std::string& dir, const std::string& period_s) {
  return hardware_graph(dir, kStep,
                        "  - { name: gateway, executable: ddsbot-serial-gateway, clock: true }\n",
                        "  - { name: simavr, executable: ddsbot-simavr }\n", period_s, "1000000");
}

TEST(HardwareMode, FiveHundredHertzOverOneMegabaud) {
  // A 55-byte frame is 0.55 ms at 1 Mbaud; the firmware's work per sample
  // (at most 26.4k cycles measured, 1.65 ms) fits in 2 ms.
  const std::string dir = make_test_dir("hw_500hz");
  const std::string path = at_one_megabaud(dir, "0.002");
  const LaunchResult run =
      run_launch(path, 174, {"--duration", "4", kRealtime}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  // The same static gain as at 100 Hz, within the same bound (the count is
  // the same 1/1 s; the PWM step the same): 0.8148 +- 0.0094.
  expect_p_steady_state(run, 0.0094);
  // 4 s at 2 ms: 2000 samples, every one either received or a deadline the
  // firmware skipped (which a busy machine can make it do: the deadlines
  // are a benchmark's, scripts/bench.sh), and none lost or garbled.
  EXPECT_GE(link_value(run, "frames_received") + link_value(run, "deadlines_missed"), 2000)
      << run.text();
  expect_clean_link(run);
}

TEST(HardwareMode, AFirmwareTooSlowForItsPeriodIsSaidAndItsSamplesStayTrue) {
  // At 1 ms the firmware needs 1.5-1.7 ms a sample: it skips deadlines. The
  // skipped ones keep their numbers, so stamps stay true, odometry keeps up,
  // and the gateway says so.
  const std::string dir = make_test_dir("hw_1khz");
  const std::string path = at_one_megabaud(dir, "0.001");
  const LaunchResult run = run_launch(path, 169, {"--duration", "4"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  EXPECT_GT(link_value(run, "deadlines_missed"), 100) << run.text();
  // A skipped deadline is no lost frame.
  expect_clean_link(run);
  EXPECT_LT(position_error_mm(run), 1.0) << run.text();
}

TEST(HardwareMode, AKilledGatewayLeavesTheMotorsAtZeroAndIsRestarted) {
  const std::string dir = make_test_dir("hw_kill");
  const std::string config =
      hardware_graph(dir, R"(
scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 1.0, velocity_rad_s: 1.0 }
    - { type: step, duration_s: 10.0, velocity_rad_s: 1.0 }
)",
                     "  - { name: gateway, executable: ddsbot-serial-gateway, "
                     "clock: true, restart: on-failure, backoff_s: 0.5 }\n");
  const LaunchResult run =
      run_launch(config, 176, {"--duration", "5", "--trace-dir", dir}, std::chrono::seconds(60),
                 kill_service_at("gateway", "[scenario] t=2.00 s: segment 3"));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.service("gateway")["restarts"], 1) << run.text();
  EXPECT_EQ(run.service("gateway")["pids"].size(), 2u);

  // The simulated Uno's trace, a row per firmware millisecond: the last
  // command before the outage is where command_seq stops changing for long.
  const CsvTable trace = read_csv(dir + "/simavr.csv");
  const std::size_t t = trace.column("t_s");
  const std::size_t seq = trace.column("command_seq");
  const std::size_t left = trace.column("left_pwm");
  const std::size_t right = trace.column("right_pwm");
  std::size_t stretch_start = 0;
  std::size_t best_start = 0;
  std::size_t best_length = 0;
  for (std::size_t i = 1; i < trace.rows.size(); ++i) {
    if (trace.rows[i][seq] != trace.rows[i - 1][seq]) stretch_start = i;
    if (i - stretch_start > best_length) {
      best_length = i - stretch_start;
      best_start = stretch_start;
    }
  }
  ASSERT_GT(best_length, 300u) << "an outage of at least the 0.5 s backoff";
  const double last_command_s = trace.rows[best_start][t];
  // Powered before it (a 1 rad/s step needs about 0.4 V)...
  EXPECT_NE(trace.rows[best_start][left], 0.0);
  // ...and both motors at 0 within 250 ms of firmware time after it: the
  // firmware's 200 ms command watchdog.
  bool zero = false;
  for (std::size_t i = best_start; i < best_start + best_length; ++i) {
    if (trace.rows[i][left] == 0.0 && trace.rows[i][right] == 0.0) {
      EXPECT_LE(trace.rows[i][t] - last_command_s, 0.25);
      zero = true;
      break;
    }
  }
  EXPECT_TRUE(zero) << "the motors were never stopped";
  // The restarted gateway drove them again (and stopped them at the end).
  bool driven_again = false;
  for (std::size_t i = best_start + best_length; i < trace.rows.size(); ++i) {
    driven_again = driven_again || trace.rows[i][left] != 0.0;
  }
  EXPECT_TRUE(driven_again);
  EXPECT_EQ(trace.rows.back()[left], 0.0);
}

TEST(HardwareMode, TheGatewayRidesOutUnplugResetAndGarbageWithoutARestart) {
  const std::string dir = make_test_dir("hw_faults");
  const LaunchResult run = run_launch(hardware_graph(dir, std::string(R"(
scenario:
  segments:
    - { type: step, duration_s: 30.0, velocity_rad_s: 1.0 }
simavr:
  mirrored_right: true
  faults:
    - { kind: unplug, at_s: 2.0, duration_s: 0.5 }
    - { kind: drop, at_s: 3.0, duration_s: 0.3 }
    - { kind: garbage, at_s: 3.7, bytes: 400 }
    - { kind: reset, at_s: 4.5 }
    - { kind: driver, at_s: 5.5, duration_s: 0.2 }
)")),
                                      177, {"--duration", "7"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.service("gateway")["restarts"], 0) << run.text();  // ridden out
  EXPECT_EQ(run.verdict(), "complete") << run.text();
  // 0.2 s of a faulted driver: 20 samples at 10 ms, give or take the edges.
  const double faulted = link_value(run, "driver_fault_samples");
  EXPECT_GE(faulted, 19) << run.text();
  EXPECT_LE(faulted, 21) << run.text();
  // The counters show each fault, and the link is up at the end.
  EXPECT_GE(link_value(run, "frames_received"), 500) << run.text();
  EXPECT_GE(link_value(run, "reconnects"), 1) << run.text();        // the unplug
  EXPECT_GT(link_value(run, "longest_outage_s"), 0.0) << run.text();
  EXPECT_EQ(link_value(run, "outage_s"), 0.0) << run.text();
  EXPECT_GE(link_value(run, "board_resets"), 1) << run.text();      // the reset
  EXPECT_GE(link_value(run, "frames_lost"), 1) << run.text();       // samples missed unplugged
  EXPECT_GE(link_value(run, "crc_errors") + link_value(run, "framing_errors"), 1)
      << run.text();                                                // garbage, dropped bytes
}

TEST(HardwareMode, AMissingPortIsSaidClearly) {
  const std::string dir = make_test_dir("hw_no_port");
  const LaunchResult run = run_launch(
      hardware_graph(dir, "run: { startup_timeout_s: 2.0 }\n" + std::string(kStep),
                     "  - { name: gateway, executable: ddsbot-serial-gateway, clock: true }\n", ""),
      178, {"--duration", "4"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  // Routine at first (a board being plugged in, a simulator starting)...
  EXPECT_TRUE(run.has_line("[gateway] link: cannot open " + dir +
                           "/uno: No such file or directory; waiting for it"))
      << run.text();
  // ...but the launcher says what it was waiting for.
  EXPECT_TRUE(run.has_problem("never said READY: gateway (port closed: cannot open " + dir +
                              "/uno: No such file or directory)"))
      << run.text();
}

TEST(HardwareMode, AFirmwareOfAnotherProtocolVersionIsRefusedClearly) {
  const std::string dir = make_test_dir("hw_version");
  const LaunchResult run = run_launch(
      hardware_graph(dir, "run: { startup_timeout_s: 3.0 }\n" + std::string(kStep),
                     "  - { name: gateway, executable: ddsbot-serial-gateway, clock: true }\n",
                     "  - { name: simavr, executable: ddsbot-simavr, args: [--firmware, " +
                         std::string(DDSBOT_BIN_DIR) +
                         "/../firmware/wrong_version/ddsbot_uno.elf] }\n"),
      179, {"--duration", "4"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(
      run.has_problem("the firmware speaks protocol version 2, this gateway 1: flash "
                      "firmware/ddsbot_uno from this tree"))
      << run.text();
}

// What is at a path, without following a link: "absent", "file", "link to X", ...
std::string what_is_at(const std::string& path) {
  struct stat info {};
  if (lstat(path.c_str(), &info) != 0) return "absent";
  if (S_ISLNK(info.st_mode)) return "link to " + std::filesystem::read_symlink(path).string();
  if (S_ISREG(info.st_mode)) return "file: " + read_file(path);
  if (S_ISFIFO(info.st_mode)) return "fifo";
  if (S_ISCHR(info.st_mode)) return "char device";
  return "other";
}

TEST(HardwareMode, TheSimulatedUnoNeverReplacesWhatIsAtItsPort) {
  // Whatever the user has at hardware.port (their data, /dev/ttyACM0 itself
  // as a device node, a link to a device) stays: `launch` refuses with exit
  // 2 before starting anything, and so does ddsbot-simavr started by hand.
  const std::string dir = make_test_dir("hw_port_refused");
  const std::string port = dir + "/uno";
  const std::string graph = hardware_graph(dir, kStep);
  struct Case {
    const char* name;
    std::function<void()> make;
    std::string expected;  // what_is_at(port) afterwards
    bool root_only;
  };
  const std::vector<Case> cases = {
      {"a file with data", [&] { write_file(port, "my data\n"); }, "file: my data\n", false},
      {"a named pipe", [&] { ASSERT_EQ(mkfifo(port.c_str(), 0600), 0); }, "fifo", false},
      {"a link to a file",
       [&] {
         write_file(dir + "/target", "x");
         std::filesystem::create_symlink(dir + "/target", port);
       },
       "link to " + dir + "/target", false},
      {"a device node (mknod, as /dev/ttyACM0 is)",
       [&] { ASSERT_EQ(mknod(port.c_str(), S_IFCHR | 0600, makedev(1, 3)), 0); }, "char device",
       true},
  };
  int domain = 204;
  for (const Case& c : cases) {
    if (c.root_only && geteuid() != 0) continue;
    std::filesystem::remove(port);
    c.make();
    const LaunchResult run = run_launch(graph, domain, {"--duration", "2"}, std::chrono::seconds(30));
    EXPECT_EQ(run.exit_code, 2) << c.name << "\n" << run.text();
    EXPECT_TRUE(run.pids.empty()) << c.name << "\n" << run.text();
    EXPECT_EQ(what_is_at(port), c.expected) << c.name;
    const LaunchResult simavr =
        run_program({bin_path("ddsbot-simavr"), "--config", graph, "--domain",
                     std::to_string(domain)},
                    std::chrono::seconds(30));
    EXPECT_EQ(simavr.exit_code, 2) << c.name << "\n" << simavr.text();
    EXPECT_EQ(what_is_at(port), c.expected) << c.name;
  }
  std::filesystem::remove_all(dir);
}

TEST(HardwareMode, AKilledSimulatedUnosLinkIsCleanedByTheNextRunAndRemovedAtItsEnd) {
  const std::string dir = make_test_dir("hw_port_stale");
  const std::string port = dir + "/uno";
  const std::string graph = hardware_graph(dir, kStep);
  // SIGKILL leaves the link behind, pointing at a pty that no longer exists.
  const LaunchResult killed =
      run_launch(graph, 205, {"--duration", "4"}, std::chrono::seconds(60),
                 kill_service_at("simavr", "[scenario] t=1.00 s"));
  ASSERT_FALSE(killed.timed_out) << killed.text();
  EXPECT_NE(killed.exit_code, 0) << killed.text();
  const std::string stale = what_is_at(port);
  ASSERT_EQ(stale.rfind("link to /dev/pts/", 0), 0u) << stale;
  EXPECT_FALSE(std::filesystem::exists(port)) << "the pty is gone with its master";
  // The next run recognises it as a simulated Uno's and replaces it...
  const LaunchResult next = run_launch(graph, 205, {"--duration", "2"}, std::chrono::seconds(60));
  ASSERT_FALSE(next.timed_out) << next.text();
  EXPECT_EQ(next.exit_code, 0) << next.text();
  // ...and removes its own link when it ends.
  EXPECT_EQ(what_is_at(port), "absent");
  std::filesystem::remove_all(dir);
}

TEST(HardwareMode, AResetDuringAnUnplugOrADropLeavesTheFaultsEndWhereTheyWere) {
  // A board reset clears the simulator's timers; the end of an unplug or a
  // drop under way must still come at its time, or the port never returns
  // (the clock stopped at 1.29 s and the run hung) or every hello is cut.
  const std::string dir = make_test_dir("hw_reset_in_fault");
  const LaunchResult run = run_launch(hardware_graph(dir, std::string(R"(
scenario:
  segments:
    - { type: step, duration_s: 30.0, velocity_rad_s: 1.0 }
simavr:
  faults:
    - { kind: unplug, at_s: 1.5, duration_s: 1.0 }
    - { kind: reset, at_s: 1.9 }
    - { kind: drop, at_s: 3.5, duration_s: 0.5 }
    - { kind: reset, at_s: 3.7 }
)")),
                                      206, {"--duration", "6"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  EXPECT_EQ(run.service("gateway")["restarts"], 0) << run.text();  // ridden out
  // Both outages ended: the link is up at the end.
  EXPECT_GT(link_value(run, "longest_outage_s"), 0.0) << run.text();
  EXPECT_EQ(link_value(run, "outage_s"), 0.0) << run.text();
  std::filesystem::remove_all(dir);
}

TEST(HardwareMode, ALinkDownLongerThanMaxOutageFailsTheRunNamingIt) {
  const std::string dir = make_test_dir("hw_max_outage");
  const LaunchResult run = run_launch(hardware_graph(dir, std::string(R"(
gateway: { max_outage_s: 2.0 }
scenario:
  segments:
    - { type: step, duration_s: 30.0, velocity_rad_s: 1.0 }
simavr:
  faults:
    - { kind: unplug, at_s: 1.5, duration_s: 60.0 }
)")),
                                      207, {"--duration", "20"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(run.has_problem("gateway: the link to " + dir + "/uno has been down for 2."))
      << run.text();
  std::filesystem::remove_all(dir);
}

TEST(HardwareMode, ASummaryAfterCtrlCDuringAnUnplugSaysTheLinkIsStillDown) {
  const std::string dir = make_test_dir("hw_outage_at_end");
  const LineHook interrupt = [fired = false](const std::string& line, pid_t launcher,
                                             const auto&) mutable {
    if (!fired && line.find("[gateway] warning: link: down for 2 s") != std::string::npos) {
      fired = true;
      kill(launcher, SIGINT);
    }
  };
  const LaunchResult run = run_launch(hardware_graph(dir, std::string(R"(
scenario:
  segments:
    - { type: step, duration_s: 30.0, velocity_rad_s: 1.0 }
simavr:
  faults:
    - { kind: unplug, at_s: 1.5, duration_s: 60.0 }
)")),
                                      208, {"--duration", "20"}, std::chrono::seconds(60),
                                      interrupt);
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 130) << run.text();
  // The outage under way is the longest, and is said to be still on.
  EXPECT_EQ(run.verdict(), "stopped");
  EXPECT_GE(link_value(run, "outage_s"), 1.5) << run.text();
  EXPECT_GE(link_value(run, "longest_outage_s"), link_value(run, "outage_s")) << run.text();
  std::filesystem::remove_all(dir);
}

// A recording made on the simulated Uno, replayed into simulated-mode
// odometry: with the run's own integration it gives the recorded odometry
// back bit for bit; with the other (Euler's) it gives the second estimate,
// which `plot --compare` draws beside the first.
TEST(HardwareMode, ARecordingReplaysIntoOdometryAndTheTwoEstimatesShareAPlot) {
  const std::string dir = make_test_dir("hw_replay");
  const LaunchResult run = run_launch(hardware_graph(dir, kStep), 176,
                                      {"--duration", "4", "--out", dir + "/rec", "--trace-dir",
                                       dir + "/hw", kRealtime},
                                      std::chrono::seconds(60));
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const std::string mcap = dir + "/rec/recording.mcap";
  const LaunchResult exact = run_program(
      {bin_path("ddsbot"), "replay", mcap, "--rate", "4", "--domain", "177", "--trace-dir",
       dir + "/exact"},
      std::chrono::seconds(60));
  ASSERT_EQ(exact.exit_code, 0) << exact.text();
  EXPECT_EQ(read_file(dir + "/exact/odometry.csv"), read_file(dir + "/hw/odometry.csv"));
  const LaunchResult euler = run_program(
      {bin_path("ddsbot"), "replay", mcap, "--rate", "4", "--odometry-method", "euler",
       "--domain", "177", "--trace-dir", dir + "/euler", "--out", dir + "/euler_rec"},
      std::chrono::seconds(60));
  ASSERT_EQ(euler.exit_code, 0) << euler.text();
  // The replayed run's own config says which integration it ran.
  EXPECT_NE(read_file(dir + "/euler_rec/config.yaml").find("method: euler"), std::string::npos);
  // The step drives both wheels alike, so the heading barely moves: Euler's
  // step and the arc differ by Δs·(1 − cos(Δφ/2)) a tick at most, far below
  // a millimetre over the run; the rows are the same ticks.
  const CsvTable a = read_csv(dir + "/hw/odometry.csv");
  const CsvTable b = read_csv(dir + "/euler/odometry.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const std::size_t x = a.column("x_m");
  EXPECT_NEAR(a.rows.back()[x], b.rows.back()[x], 1e-3);
  const LaunchResult plot = run_program(
      {bin_path("ddsbot"), "plot", dir + "/euler_rec", "--compare", dir + "/rec", "--no-animation"},
      std::chrono::seconds(60));
  ASSERT_EQ(plot.exit_code, 0) << plot.text();
  const std::string svg = read_file(dir + "/euler_rec/path.svg");
  EXPECT_NE(svg.find("compared odometry"), std::string::npos);
}

}  // namespace
}  // namespace ddsbot::testing
