// The service lifecycle, seen from the launcher: a node that throws reports
// FAILED and exits non-zero; a node that never becomes ready is named.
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
  EXPECT_TRUE(run.has_line("[faulty] error: test node: thrown in construction")) << run.text();
  EXPECT_TRUE(run.has_line("[launch] faulty exited with code 3")) << run.text();
}

TEST(Lifecycle, ANodeThatThrowsWhileRunningReportsFailed) {
  const std::string dir = make_test_dir("lifecycle_react");
  // A long run: the node fails half a second in, well before the end.
  const LaunchResult run =
      run_launch(graph_with(dir, "--fail-at, react"), 166, {"-d", "600"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(run.has_line("[launch] faulty exited with code 3")) << run.text();
  EXPECT_TRUE(run.has_line("[launch] reported failure: faulty: test node: thrown in react"))
      << run.text();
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
