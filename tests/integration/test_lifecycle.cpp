// The service lifecycle, seen from the launcher: a node that throws reports
// FAILED and exits non-zero, in a reaction to time or to a sample; a node that never becomes ready
// is named.
#include <gtest/gtest.h>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

// The line that starts with `prefix`, or "".
std::string line_starting(const LaunchResult& run, const std::string& prefix) {
  for (const std::string& line : run.lines) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return "";
}

std::string graph_with(const std::string& dir, const std::string& test_node_args) {
  return write_graph(dir, "run: { startup_timeout_s: 3.0 }\n" + default_services("never", 0.2) +
                              "  - { name: faulty, executable: ddsbot-test-node, args: [" +
                              test_node_args + "] }\n");
}

TEST(Lifecycle, ANodeThatThrowsWhileBuiltReportsFailed) {
  const std::string dir = make_test_dir("lifecycle_construct");
  const LaunchResult run = run_launch(graph_with(dir, "--fail-at, construct"), 165, {"-d", "5"},
                                      std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  // It may die before its FAILED status is out: its own log says why.
  EXPECT_TRUE(run.has_line("[faulty] error: test node: thrown in construction")) << run.text();
  EXPECT_EQ(run.service("faulty")["exits"][0]["code"], 3) << run.text();
}

// A long run (600 s) that the faulty node ends, with `why` as the failure it
// reported to the launcher.
void expect_failure_while_running(const std::string& dir_name, const std::string& fail_at,
                                  int domain_id, const std::string& why) {
  const std::string dir = make_test_dir(dir_name);
  const LaunchResult run = run_launch(graph_with(dir, "--fail-at, " + fail_at), domain_id,
                                      {"-d", "600"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_EQ(run.service("faulty")["exits"][0]["code"], 3) << run.text();
  EXPECT_TRUE(run.has_problem("faulty: " + why)) << run.text();
}

// The node fails half a second in, well before the end.
TEST(Lifecycle, ANodeThatThrowsWhileRunningReportsFailed) {
  expect_failure_while_running("lifecycle_react", "react", 166, "test node: thrown in react");
}

// A sample's reaction runs in Fast DDS's receive thread: what it throws must
// end the run the same way, not take the process down from inside Fast DDS.
TEST(Lifecycle, ANodeThatThrowsOnASampleReportsFailed) {
  expect_failure_while_running("lifecycle_sample", "sample", 187, "test node: thrown on a sample");
}

// A deadline that a sample's reaction set (in the receive thread) wakes the
// service's thread when due, not at its next heartbeat. The plant ticks once
// a second, so no later sample wakes the node in time either.
TEST(Lifecycle, ADeadlineSetOnASampleWakesTheServiceInTime) {
  const std::string dir = make_test_dir("lifecycle_deadline");
  write_robot_with_period(dir, "1.0");
  write_file(dir + "/graph.yaml", "robot: robot.yaml\nplant: { clock: realtime }\n" +
                                      default_services("never", 0.2) +
                                      "  - { name: faulty, executable: ddsbot-test-node, "
                                      "args: [--fail-at, deadline] }\n");
  const LaunchResult run =
      run_launch(dir + "/graph.yaml", 189, {"-d", "600"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  // Its own log line: it fails so soon after start that its FAILED status
  // may be gone with it before the launcher has matched its writer.
  const std::string prefix = "[faulty] error: test node: woken for its deadline ";
  const std::string line = line_starting(run, prefix);
  ASSERT_FALSE(line.empty()) << run.text();
  // Due 50 ms after the sample. Woken only by the heartbeat (once a second)
  // or the next tick, it is up to 1000 ms late: without the re-look in
  // Lifecycle::step it was 818-906 ms late in four runs out of four. 400 ms
  // leaves a loaded machine its margin.
  EXPECT_LT(std::stoi(line.substr(prefix.size())), 400) << line;
}

// A batched node with a react interval (the bridge in lockstep) is woken by
// its samples at most once per interval and takes what came in between
// together. A lockstep run writes thousands of wheel states a second, so
// without the interval the node would react to nearly every one: gaps far
// under 20 ms, a state or two a reaction. The gaps can only grow on a
// loaded machine.
TEST(Lifecycle, ABatchedNodeWithAReactIntervalIsWokenByItsSamplesAtMostOncePerInterval) {
  const std::string dir = make_test_dir("lifecycle_react_interval");
  const std::string config = write_graph(
      dir, default_services("never", 0.2) +
               "  - { name: paced, executable: ddsbot-test-node, args: [--react-interval-ms, 20] }\n");
  const LaunchResult run = run_launch(config, 194, {"-d", "100", "--trace-dir", dir + "/traces"},
                                      std::chrono::seconds(120));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const CsvTable reactions = read_csv(dir + "/traces/paced.csv");
  ASSERT_GE(reactions.rows.size(), 3u) << run.text();
  const std::size_t when = reactions.column("react_ns");
  const std::size_t states = reactions.column("states");
  double taken = 0;
  for (std::size_t i = 0; i < reactions.rows.size(); ++i) {
    taken += reactions.rows[i][states];
    if (i == 0) continue;
    EXPECT_GE(reactions.rows[i][when] - reactions.rows[i - 1][when], 20e6) << "reaction " << i;
  }
  // Its reader keeps the newest 100 (dds::kStreamDepth), and more than that
  // may come in 20 ms of a fast run: the interval, not the depth, is tested.
  EXPECT_GE(taken / static_cast<double>(reactions.rows.size()), 5.0) << reactions.rows.size();
}

TEST(Lifecycle, ANodeThatNeverBecomesReadyIsNamed) {
  const std::string dir = make_test_dir("lifecycle_never_ready");
  const LaunchResult run =
      run_launch(graph_with(dir, "--never-ready"), 167, {"-d", "5"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  // The clock gives up, and the launcher names who kept it waiting (on a
  // loaded machine others may not have made it in time either).
  EXPECT_NE(
      line_starting(run, "[plant] error: startup: no READY within 3.0 s from: ").find("faulty"),
      std::string::npos)
      << run.text();
  EXPECT_NE(line_starting(run, "[launch] never said READY: ").find("faulty"), std::string::npos)
      << run.text();
}

}  // namespace
}  // namespace ddsbot::testing
