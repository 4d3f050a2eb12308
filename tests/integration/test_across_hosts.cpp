// One graph over two machines: two network namespaces joined by a veth pair
// stand in for the robot's computer (plant and controllers) and a laptop
// (odometry and scenario), each with its own `ddsbot launch --host`, talking
// over the pair's addresses (dds.peers): by unicast discovery, or through a
// Fast DDS discovery server that the robot's launcher starts. Lockstep makes the
// outcome exact, so it must equal the same graph's on one host, to the digit.
// Creating namespaces needs root (CI is); without it the test says why and
// is skipped, not passed. The same split by service names (`--only`) on one
// machine needs no namespaces.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <future>
#include <iostream>
#include <string>
#include <vector>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

// Two namespaces with a veth pair between them, removed again at the end.
class TwoHosts {
 public:
  TwoHosts() {
    const std::string id = std::to_string(getpid() % 100000);
    const int subnet = 1 + getpid() % 250;
    robot_ = "ddsbot-robot-" + id;
    laptop_ = "ddsbot-laptop-" + id;
    robot_ip_ = "10.231." + std::to_string(subnet) + ".1";
    laptop_ip_ = "10.231." + std::to_string(subnet) + ".2";
    const std::string a = "dbr" + id;  // interface names: at most 15 characters
    const std::string b = "dbl" + id;
    for (const std::string& command :
         {"ip netns add " + robot_, "ip netns add " + laptop_,
          "ip link add " + a + " type veth peer name " + b, "ip link set " + a + " netns " + robot_,
          "ip link set " + b + " netns " + laptop_,
          "ip -n " + robot_ + " addr add " + robot_ip_ + "/24 dev " + a,
          "ip -n " + laptop_ + " addr add " + laptop_ip_ + "/24 dev " + b,
          "ip -n " + robot_ + " link set " + a + " up",
          "ip -n " + laptop_ + " link set " + b + " up", "ip -n " + robot_ + " link set lo up",
          "ip -n " + laptop_ + " link set lo up"}) {
      if (std::system((command + " 2>/dev/null").c_str()) != 0) {
        problem_ = "`" + command + "` failed (network namespaces need root or CAP_NET_ADMIN)";
        return;
      }
    }
  }
  ~TwoHosts() {
    // Deleting a namespace deletes the veth end inside it, and so the pair.
    (void)!std::system(("ip netns del " + robot_ + " 2>/dev/null").c_str());
    (void)!std::system(("ip netns del " + laptop_ + " 2>/dev/null").c_str());
  }

  const std::string& problem() const { return problem_; }
  std::vector<std::string> in(const std::string& host, std::vector<std::string> argv) const {
    argv.insert(argv.begin(),
                {"/usr/sbin/ip", "netns", "exec", host == "robot" ? robot_ : laptop_});
    return argv;
  }
  std::string peers() const { return "[" + robot_ip_ + ", " + laptop_ip_ + "]"; }
  const std::string& robot_ip() const { return robot_ip_; }

 private:
  std::string robot_, laptop_, robot_ip_, laptop_ip_, problem_;
};

const char* const kSplitGraph = R"(
plant: { clock: lockstep }
scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }
    - { type: straight, duration_s: 2.0, speed_m_s: 0.03 }
    - { type: arc, duration_s: 2.0, speed_m_s: 0.03, angular_rad_s: 0.3 }
run: { duration_s: 8.0 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true, host: robot }
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left], host: robot }
  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right], host: robot }
  - { name: odometry, executable: ddsbot-odometry, host: laptop }
  - { name: scenario, executable: ddsbot-scenario, host: laptop }
)";

// The summary's numbers: the segment table and the poses.
std::vector<std::string> summary_numbers(const LaunchResult& run) {
  std::vector<std::string> out;
  bool in_summary = false;
  for (const std::string& line : run.lines) {
    if (line == "== ddsbot run summary ==") in_summary = true;
    if (line.rfind("sim time", 0) == 0) in_summary = false;
    if (in_summary) out.push_back(line);
  }
  return out;
}

// kSplitGraph on one host with one launcher: the summary every split run
// must print, to the digit.
std::vector<std::string> one_launcher_summary(const std::string& name, int domain_id) {
  const std::string dir = make_test_dir(name);
  const LaunchResult one =
      run_launch(write_graph(dir, kSplitGraph), domain_id, {}, std::chrono::seconds(60));
  EXPECT_EQ(one.exit_code, 0) << one.text();
  std::vector<std::string> expected = summary_numbers(one);
  EXPECT_GT(expected.size(), 8u) << one.text();
  return expected;
}

// Runs kSplitGraph with `dds` over the two hosts, and the same graph on one
// host, and checks both machines' summaries equal the one host's.
void expect_same_as_one_host(const TwoHosts& hosts, const std::string& name,
                             const std::string& dds) {
  const std::string dir = make_test_dir("across_hosts_" + name);
  const std::string split = write_graph(dir, dds + kSplitGraph);
  const std::string run_id = "across-" + name + "-" + std::to_string(getpid());
  const auto launch_on = [&](const std::string& host) {
    return run_launch_argv(hosts.in(host, {bin_path("ddsbot"), "launch", split, "--domain", "138",
                                       "--host", host, "--run-id", run_id}),
                       std::chrono::seconds(90));
  };
  auto laptop = std::async(std::launch::async, launch_on, "laptop");
  const LaunchResult robot = launch_on("robot");
  const LaunchResult laptop_run = laptop.get();
  ASSERT_FALSE(robot.timed_out) << robot.text();
  ASSERT_EQ(robot.exit_code, 0) << robot.text();
  ASSERT_EQ(laptop_run.exit_code, 0) << laptop_run.text();
  EXPECT_TRUE(robot.service("plant").is_object()) << robot.text();
  EXPECT_TRUE(robot.service("odometry").is_null()) << robot.text();
  EXPECT_TRUE(laptop_run.service("odometry").is_object()) << laptop_run.text();

  // The same graph on one host, over loopback.
  const std::vector<std::string> expected = one_launcher_summary("across_hosts_one_" + name, 138);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(summary_numbers(robot), expected) << robot.text();
  EXPECT_EQ(summary_numbers(laptop_run), expected) << laptop_run.text();
  // For the record (not asserted): the speed over the pair.
  for (const std::string& line : robot.lines) {
    if (line.rfind("sim time", 0) == 0 || line.rfind("graph matched", 0) == 0) {
      std::cout << name << ", two hosts: " << line << "\n";
    }
  }
}

TEST(AcrossHosts, UnicastPeersGiveTheSameNumbersAsOneHost) {
  const TwoHosts hosts;
  if (!hosts.problem().empty()) GTEST_SKIP() << hosts.problem();
  expect_same_as_one_host(hosts, "peers", "dds:\n  peers: " + hosts.peers() + "\n");
}

// The robot's launcher starts a Fast DDS discovery server on its address;
// every participant on both machines is its client.
TEST(AcrossHosts, ADiscoveryServerGivesTheSameNumbersAsOneHost) {
  const TwoHosts hosts;
  if (!hosts.problem().empty()) GTEST_SKIP() << hosts.problem();
  expect_same_as_one_host(hosts, "server",
                          "dds:\n  peers: " + hosts.peers() + "\n  discovery_server: \"" +
                              hosts.robot_ip() + ":11811\"\n  start_discovery_server: true\n");
}

// One machine, two launchers: `--only` splits the same graph by service
// names, and both summaries equal one launcher's, to the digit.
TEST(SplitLaunch, TwoLaunchersWithOnlyGiveTheSameNumbersAsOne) {
  const std::string dir = make_test_dir("split_only");
  const std::string graph = write_graph(dir, kSplitGraph);
  const std::string run_id = "only-" + std::to_string(getpid());
  const auto launch_only = [&](const std::string& names) {
    return run_launch_argv({bin_path("ddsbot"), "launch", graph, "--domain", "139", "--only", names,
                        "--run-id", run_id},
                       std::chrono::seconds(90));
  };
  auto wheels =
      std::async(std::launch::async, launch_only, "controller_left,controller_right,odometry");
  const LaunchResult clock = launch_only("plant,scenario");
  const LaunchResult wheels_run = wheels.get();
  ASSERT_EQ(clock.exit_code, 0) << clock.text();
  ASSERT_EQ(wheels_run.exit_code, 0) << wheels_run.text();
  EXPECT_TRUE(clock.service("scenario").is_object()) << clock.text();
  EXPECT_TRUE(clock.service("odometry").is_null()) << clock.text();
  EXPECT_TRUE(wheels_run.service("controller_left").is_object()) << wheels_run.text();
  EXPECT_TRUE(wheels_run.service("plant").is_null()) << wheels_run.text();

  const std::vector<std::string> expected = one_launcher_summary("split_only_one", 139);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(summary_numbers(clock), expected) << clock.text();
  EXPECT_EQ(summary_numbers(wheels_run), expected) << wheels_run.text();
}

}  // namespace
}  // namespace ddsbot::testing
