// A program outside the graph, written from idl/ and Fast DDS's defaults only
// (ddsbot-outside-client), joins a running graph with the shipped profile
// config/fastdds_client.xml and the partition from the launcher's first line;
// with Fast DDS's default transport instead it matches nothing.
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <unistd.h>

#include <cstdio>
#include <regex>
#include <thread>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

constexpr int kDomain = 137;
constexpr int kSamples = 50;  // half a second of left wheel states at 100 Hz

// Whether this host has an IPv4 interface besides loopback that is up.
bool has_non_loopback_ipv4() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return false;
  bool found = false;
  for (const ifaddrs* entry = list; entry != nullptr; entry = entry->ifa_next) {
    if (entry->ifa_addr != nullptr && entry->ifa_addr->sa_family == AF_INET &&
        (entry->ifa_flags & IFF_UP) != 0 && (entry->ifa_flags & IFF_LOOPBACK) == 0) {
      found = true;
    }
  }
  freeifaddrs(list);
  return found;
}

// Fast DDS's default transport and discovery (UDPv4 on every interface,
// multicast discovery), without its shared-memory transport and data sharing:
// those put fastrtps_* and fast_datasharing_* files in /dev/shm while the
// client runs, and tests running beside this one (ctest -j) check that no run
// leaves any there. The graph has neither, so they change nothing about what
// this participant can match; a stock participant with no profile at all,
// tried by hand, matches nothing either.
const char* const kStockUdpProfile = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>stock_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="stock_udp" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>stock_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <data_reader profile_name="no_data_sharing" is_default_profile="true">
      <qos><data_sharing><kind>OFF</kind></data_sharing></qos>
    </data_reader>
  </profiles>
</dds>
)";

// The client through env(1), so the profile variable is set in the client's
// environment only; run in the test's folder, where no
// DEFAULT_FASTRTPS_PROFILES.xml can be picked up instead.
std::vector<std::string> client_command(const std::string& dir, const std::string& profile,
                                        const std::string& partition, int count, double timeout_s) {
  return {"/usr/bin/env",
          "-C",
          dir,
          "FASTRTPS_DEFAULT_PROFILES_FILE=" + profile,
          bin_path("ddsbot-outside-client"),
          "--domain",
          std::to_string(kDomain),
          "--partition",
          partition,
          "--topic",
          "ddsbot/wheel/left/state",
          "--count",
          std::to_string(count),
          "--timeout-s",
          std::to_string(timeout_s)};
}

// The sequence numbers the client printed, in order.
std::vector<unsigned long long> printed_seqs(const LaunchResult& client) {
  std::vector<unsigned long long> seqs;
  const std::regex sample(R"(^seq=(\d+) stamp_ns=(-?\d+)$)");
  for (const std::string& line : client.lines) {
    std::smatch match;
    if (std::regex_match(line, match, sample)) seqs.push_back(std::stoull(match[1]));
  }
  return seqs;
}

TEST(OutsideClient, JoinsARunningGraphWithTheShippedProfileAndNotWithFastDdsDefaults) {
  // Its own folder and run id (the partition), should this test run twice at
  // once on domain 137 from two build folders: two plants in one partition
  // fail the run.
  const std::string run_id = "outside-client-" + std::to_string(getpid());
  const std::string dir = make_test_dir(run_id);
  const std::string shipped_profile = source_path("config/fastdds_client.xml");
  const std::string stock_profile = dir + "/stock_udp.xml";
  write_file(stock_profile, kStockUdpProfile);
  const std::string config = realtime_graph(dir);

  // Both clients start at t = 1 s of a 5 s run, so the stock one has its
  // whole 3 s to find the graph while the graph is publishing.
  std::string partition;
  LaunchResult shipped;
  LaunchResult stock;
  std::thread shipped_thread;
  std::thread stock_thread;
  const std::regex first_line(R"(\[launch\] run (\S+): DDS domain (\d+), partition (\S+))");
  const LaunchResult run = run_launch(
      config, kDomain, {"--duration", "5", "--run-id", run_id}, std::chrono::seconds(60),
      [&](const std::string& line, pid_t, const std::map<std::string, std::vector<pid_t>>&) {
        std::smatch match;
        if (partition.empty() && std::regex_search(line, match, first_line)) partition = match[3];
        if (shipped_thread.joinable() || line.find("[plant] t=1.0 s") == std::string::npos) return;
        // Threads, so that the launcher's output keeps being read meanwhile.
        shipped_thread = std::thread([&, p = partition] {
          shipped = run_program(client_command(dir, shipped_profile, p, kSamples, 10.0),
                                std::chrono::seconds(30));
        });
        stock_thread = std::thread([&, p = partition] {
          stock =
              run_program(client_command(dir, stock_profile, p, 1, 3.0), std::chrono::seconds(30));
        });
      });
  if (shipped_thread.joinable()) shipped_thread.join();
  if (stock_thread.joinable()) stock_thread.join();

  ASSERT_FALSE(run.timed_out) << run.text();
  EXPECT_EQ(run.exit_code, 0) << run.text();
  // The partition a user reads off the launcher's first line.
  EXPECT_EQ(partition, "ddsbot-run-" + run_id) << run.text();
  ASSERT_FALSE(shipped.lines.empty()) << "the client never ran:\n" << run.text();

  // With the shipped profile: every sample it asked for, in order.
  EXPECT_EQ(shipped.exit_code, 0) << shipped.text();
  const std::vector<unsigned long long> seqs = printed_seqs(shipped);
  ASSERT_EQ(seqs.size(), static_cast<std::size_t>(kSamples)) << shipped.text();
  for (std::size_t i = 1; i < seqs.size(); ++i) {
    EXPECT_GT(seqs[i], seqs[i - 1]) << shipped.text();
  }
  // Samples published after t = 1 s (100 ticks at 10 ms), not a backlog.
  EXPECT_GE(seqs.front(), 100u) << shipped.text();

  // With Fast DDS's default UDPv4 transport instead: nothing. That
  // participant announces its host's non-loopback addresses, which the
  // graph's loopback-only transport never sends to. It hears the graph's
  // announcements (they go to every participant id's port on 127.0.0.1, and
  // it listens on every interface) but is never told of a writer. On a host
  // whose only IPv4 interface is loopback Fast DDS announces 127.0.0.1
  // instead and such a participant may well match: there is nothing to check.
  if (!has_non_loopback_ipv4()) {
    std::printf("no IPv4 interface besides loopback: the stock client is not checked\n");
    return;
  }
  EXPECT_EQ(stock.exit_code, 1) << stock.text();
  EXPECT_EQ(printed_seqs(stock), std::vector<unsigned long long>{}) << stock.text();
}

}  // namespace
}  // namespace ddsbot::testing
