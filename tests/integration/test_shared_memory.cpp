// dds.transport: automatic, Fast DDS's shared memory between the processes of
// one host, and shm, shared memory alone with no UDP socket. The lockstep
// graph gives the traces it gives over UDP, byte for byte, while its segments
// are in /dev/shm; a clean end removes them; whatever a kill leaves (of the
// whole group, of one service, of the launcher alone) the next launch
// removes; two runs at once stay exact; `ddsbot bench --transport` measures
// over it. Its own executable, run alone: these tests look at the whole of
// /dev/shm, and their killed runs leave files there until their next launch.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

// Fast DDS's files in /dev/shm (segments, ports, their locks, the ports'
// semaphores).
std::set<std::string> fastdds_shm_files() {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0) names.insert(name);
  }
  return names;
}

std::string graph_over(const std::string& dir, const std::string& name, const std::string& transport,
                       const std::string& sections) {
  const std::string path = dir + "/" + name + ".yaml";
  write_file(path, graph_config("dds: { transport: " + transport + " }\n" + sections +
                                default_services("never", 0.2)));
  return path;
}

TEST(SharedMemory, TheLockstepGraphGivesTheTracesOfUdpAndLeavesNothingAtItsEnd) {
  const std::string dir = make_test_dir("shm_traces");
  const std::string sections = "run: { duration_s: 30 }\n";
  std::set<std::string> during;
  const LaunchResult shm = run_launch(
      graph_over(dir, "shm", "automatic", sections), 181, {"--trace-dir", dir + "/shm"},
      std::chrono::seconds(120),
      [&](const std::string& line, pid_t, const std::map<std::string, std::vector<pid_t>>& pids) {
        // This run's files only: a run killed just before leaves files that
        // are under a second old, which this launch's cleaner rightly leaves.
        if (!during.empty() || line.rfind("[plant] t=1.0 s", 0) != 0) return;
        for (const std::string& name : shm_files_of(pids)) during.insert(name);
      });
  ASSERT_EQ(shm.verdict(), "complete") << shm.text();
  // It did run over shared memory: the services' segments were there.
  EXPECT_FALSE(during.empty()) << shm.text();
  const LaunchResult udp = run_launch(graph_over(dir, "udp", "udp", sections), 181,
                                      {"--trace-dir", dir + "/udp"}, std::chrono::seconds(120));
  ASSERT_EQ(udp.verdict(), "complete") << udp.text();
  for (const char* trace : {"plant.csv", "controller_left.csv", "controller_right.csv", "odometry.csv"}) {
    EXPECT_EQ(read_file(dir + "/shm/" + trace), read_file(dir + "/udp/" + trace)) << trace;
  }
  // Every participant closed its segments as it ended.
  std::set<std::string> left;
  for (const std::string& name : during) {
    if (fs::exists("/dev/shm/" + name)) left.insert(name);
  }
  EXPECT_TRUE(left.empty()) << *left.begin();
}

// Killed over automatic (exclusive ports) and over shm (discovery's shared
// port too, which `fastdds shm clean` 2.9.1 would leave). The next launch is
// on another domain, so it reuses none of the dead run's ports: what goes,
// the launcher's cleaner removed.
class KilledRun : public ::testing::TestWithParam<const char*> {};

TEST_P(KilledRun, LeavesSegmentsAndPortsThatTheNextLaunchRemoves) {
  const std::string transport = GetParam();
  const std::string dir = make_test_dir("shm_killed_" + transport);
  std::set<std::string> during;
  const LaunchResult killed = run_launch(
      graph_over(dir, "killed", transport, "plant: { clock: realtime }\nrun: { duration_s: 0 }\n"),
      182, {}, std::chrono::seconds(60),
      [&](const std::string& line, pid_t launcher, const std::map<std::string, std::vector<pid_t>>& pids) {
        if (!during.empty() || line.rfind("[plant] t=1.0 s", 0) != 0) return;
        during = fastdds_shm_files();
        // The whole group at once, as the OOM killer or a power cut would.
        kill(launcher, SIGKILL);
        for (const auto& [service, service_pids] : pids) {
          for (pid_t pid : service_pids) kill(pid, SIGKILL);
        }
      });
  ASSERT_EQ(killed.exit_code, 128 + SIGKILL) << killed.text();
  ASSERT_FALSE(during.empty()) << killed.text();
  std::set<std::string> left;
  for (const std::string& name : during) {
    if (fs::exists("/dev/shm/" + name)) left.insert(name);
  }
  // Killed, nobody closed them: segments, ports, and their locks.
  ASSERT_FALSE(left.empty());
  const bool shared_port_left = std::any_of(left.begin(), left.end(), [](const std::string& name) {
    return name.size() > 3 && name.compare(name.size() - 3, 3, "_sl") == 0;
  });
  EXPECT_EQ(shared_port_left, transport == "shm");
  const LaunchResult next = run_launch(graph_over(dir, "next", transport, "run: { duration_s: 2 }\n"),
                                       188, {}, std::chrono::seconds(60));
  EXPECT_EQ(next.verdict(), "complete") << next.text();
  for (const std::string& name : left) EXPECT_FALSE(fs::exists("/dev/shm/" + name)) << name;
  EXPECT_TRUE(fastdds_shm_files().empty());
  // Five services, and under shm the launcher (under automatic its own
  // participant is on UDP): a segment and a port each, all found dead.
  const int processes = transport == "shm" ? 6 : 5;
  const auto& cleanup = next.summary["shm_cleanup"];
  EXPECT_EQ(cleanup["segments"], processes) << cleanup.dump();
  EXPECT_GE(cleanup["ports"], processes) << cleanup.dump();
  EXPECT_EQ(cleanup["in_use"], 0) << cleanup.dump();
  EXPECT_EQ(cleanup["problem"], "") << cleanup.dump();
}

INSTANTIATE_TEST_SUITE_P(SharedMemory, KilledRun, ::testing::Values("automatic", "shm"));

// The other kills over automatic: of one service (the scenario, which does
// not come back), and of the launcher alone (its services then stop on their
// own). Whatever the run's processes mapped or held in /dev/shm is gone once
// the run has ended, if its launcher lived to the end, or else once the next
// launch, on another domain, has run.
class AnyKill : public ::testing::TestWithParam<const char*> {};

TEST_P(AnyKill, LeavesNothingOnceTheRunOrTheNextLaunchHasEnded) {
  const std::string victim = GetParam();
  const std::string dir = make_test_dir("shm_any_kill_" + victim);
  std::vector<std::string> files;
  std::vector<pid_t> run_pids;
  const LaunchResult killed = run_launch(
      graph_over(dir, "killed", "automatic", "plant: { clock: realtime }\nrun: { duration_s: 3 }\n"),
      192, {}, std::chrono::seconds(60),
      [&](const std::string& line, pid_t launcher, const std::map<std::string, std::vector<pid_t>>& pids) {
        if (!files.empty() || line.rfind("[plant] t=1.0 s", 0) != 0) return;
        files = shm_files_of(pids);
        for (const auto& [service, service_pids] : pids) {
          run_pids.insert(run_pids.end(), service_pids.begin(), service_pids.end());
        }
        kill(victim == "launcher" ? launcher : pids.at(victim).back(), SIGKILL);
      });
  ASSERT_FALSE(killed.timed_out) << killed.text();
  ASSERT_FALSE(files.empty()) << killed.text();
  for (pid_t pid : run_pids) ASSERT_TRUE(wait_until_gone(pid, std::chrono::seconds(10))) << pid;
  if (victim != "launcher") {
    // The launcher outlived the scenario (and stopped the run: its policy is
    // never), and the run's end removed at least the dead process's own
    // segment and port.
    ASSERT_TRUE(killed.summary.is_object()) << killed.text();
    EXPECT_GE(killed.summary["shm_cleanup_at_end"]["segments"], 1) << killed.text();
    EXPECT_GE(killed.summary["shm_cleanup_at_end"]["ports"], 1) << killed.text();
    for (const std::string& name : files) EXPECT_FALSE(fs::exists("/dev/shm/" + name)) << name;
    return;
  }
  // Nobody outlived the launcher to clean: its services' files stay.
  ASSERT_TRUE(std::any_of(files.begin(), files.end(),
                          [](const std::string& name) { return fs::exists("/dev/shm/" + name); }));
  const LaunchResult next = run_launch(graph_over(dir, "next", "automatic", "run: { duration_s: 1 }\n"),
                                       193, {}, std::chrono::seconds(60));
  EXPECT_EQ(next.verdict(), "complete") << next.text();
  // At least the dead process's own segment and port.
  EXPECT_GE(next.summary["shm_cleanup"]["segments"], 1) << next.text();
  EXPECT_GE(next.summary["shm_cleanup"]["ports"], 1) << next.text();
  for (const std::string& name : files) EXPECT_FALSE(fs::exists("/dev/shm/" + name)) << name;
}

INSTANTIATE_TEST_SUITE_P(SharedMemory, AnyKill, ::testing::Values("scenario", "launcher"));

// Two runs on one domain at once, both over shared memory, each in its own
// partition: each gives the solo run's traces. The second launch's cleaner
// runs while the first run's segments are in use, and must leave them.
TEST(SharedMemory, TwoRunsAtOnceOnOneDomainStayIsolatedAndExact) {
  const std::string dir = make_test_dir("shm_two_runs");
  const std::string config = graph_over(dir, "graph", "automatic", "run: { duration_s: 20 }\n");
  const auto launch = [&](const std::string& name) {
    return run_launch(config, 183, {"--trace-dir", dir + "/" + name}, std::chrono::seconds(120));
  };
  const LaunchResult solo = launch("solo");
  ASSERT_EQ(solo.verdict(), "complete") << solo.text();
  LaunchResult second;
  std::thread other([&] { second = launch("b"); });
  const LaunchResult first = launch("a");
  other.join();
  ASSERT_EQ(first.verdict(), "complete") << first.text();
  ASSERT_EQ(second.verdict(), "complete") << second.text();
  for (const char* trace : {"plant.csv", "controller_left.csv", "controller_right.csv", "odometry.csv"}) {
    const std::string expected = read_file(dir + "/solo/" + trace);
    ASSERT_GT(expected.size(), 1000u) << trace;
    EXPECT_EQ(read_file(dir + "/a/" + trace), expected) << trace;
    EXPECT_EQ(read_file(dir + "/b/" + trace), expected) << trace;
  }
}

// How many UDP sockets (IPv4 or IPv6) process `pid` holds: its socket
// inodes that /proc/net/udp and udp6 list.
int udp_sockets_of(pid_t pid) {
  std::set<std::string> udp_inodes;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::istringstream lines(read_file(table));
    std::string line;
    std::getline(lines, line);  // the header
    while (std::getline(lines, line)) {
      std::istringstream fields(line);
      std::string field;
      for (int i = 0; i < 10 && fields >> field; ++i) {
      }
      udp_inodes.insert(field);  // the tenth column: the inode
    }
  }
  int count = 0;
  std::error_code gone;  // the process ended meanwhile: none
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", gone)) {
    std::error_code ec;
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (ec || target.rfind("socket:[", 0) != 0) continue;
    if (udp_inodes.count(target.substr(8, target.size() - 9)) > 0) ++count;
  }
  return count;
}

// dds.transport: shm, shared memory alone: discovery too goes over it, so
// the services hold no UDP socket at all (over udp the plant holds several),
// and the lockstep graph still gives the traces of UDP, byte for byte.
TEST(SharedMemory, OverSharedMemoryAloneNoServiceHoldsAUdpSocketAndTheTracesAreUdps) {
  const std::string dir = make_test_dir("shm_only");
  // Long enough (a few wall seconds) that the plant is still there when its
  // first simulated second is logged.
  const std::string sections = "run: { duration_s: 300 }\n";
  std::map<std::string, int> sockets;  // transport -> the plant's UDP sockets at t = 1 s
  const auto launch = [&](const std::string& transport) {
    return run_launch(
        graph_over(dir, transport, transport, sections), 184, {"--trace-dir", dir + "/" + transport},
        std::chrono::seconds(120),
        [&, transport](const std::string& line, pid_t, const std::map<std::string, std::vector<pid_t>>& pids) {
          if (sockets.count(transport) > 0 || line.rfind("[plant] t=1.0 s", 0) != 0) return;
          const auto plant = pids.find("plant");
          if (plant != pids.end() && !plant->second.empty()) {
            sockets[transport] = udp_sockets_of(plant->second.back());
          }
        });
  };
  const LaunchResult shm = launch("shm");
  ASSERT_EQ(shm.verdict(), "complete") << shm.text();
  const LaunchResult udp = launch("udp");
  ASSERT_EQ(udp.verdict(), "complete") << udp.text();
  ASSERT_EQ(sockets.count("shm"), 1u) << shm.text();
  ASSERT_EQ(sockets.count("udp"), 1u) << udp.text();
  EXPECT_EQ(sockets["shm"], 0);
  EXPECT_GT(sockets["udp"], 0);
  for (const char* trace : {"plant.csv", "controller_left.csv", "controller_right.csv", "odometry.csv"}) {
    EXPECT_EQ(read_file(dir + "/shm/" + trace), read_file(dir + "/udp/" + trace)) << trace;
  }
}

// The names Fast DDS created in /dev/shm while `argv` ran (inotify, read
// once it has ended: the kernel keeps the events until then).
std::set<std::string> shm_files_created_by(const std::vector<std::string>& argv, LaunchResult& run) {
  const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  EXPECT_GE(fd, 0);
  EXPECT_GE(inotify_add_watch(fd, "/dev/shm", IN_CREATE), 0);
  run = run_program(argv, std::chrono::seconds(110));
  std::set<std::string> created;
  alignas(inotify_event) char buffer[64 * 1024];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) {
    for (char* at = buffer; at < buffer + n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(at);
      const std::string name = event->len > 0 ? event->name : "";
      if (name.rfind("fastrtps_", 0) == 0) created.insert(name);
      at += sizeof(inotify_event) + event->len;
    }
  }
  close(fd);
  return created;
}

// `ddsbot bench --transport`: every run of it (the ping-pong's, the graph's)
// over the transport asked for. Over shared memory Fast DDS makes its
// segments in /dev/shm; over UDP it makes none. The round trips it reports
// are its own two figures divided.
TEST(SharedMemory, BenchMeasuresOverTheTransportAskedFor) {
  for (const std::string transport : {"automatic", "shm", "udp"}) {
    LaunchResult run;
    const std::set<std::string> created = shm_files_created_by(
        {bin_path("ddsbot"), "bench", "--json", "--transport", transport, "--lockstep-s", "2",
         "--realtime-s", "1", "--kilohertz-s", "1", "--samples", "200", "--domain", "196"},
        run);
    ASSERT_EQ(run.exit_code, 0) << run.text();
    nlohmann::json figures;
    for (const std::string& line : run.lines) {
      if (!line.empty() && line.front() == '{') figures = nlohmann::json::parse(line);
    }
    ASSERT_TRUE(figures.is_object()) << run.text();
    EXPECT_EQ(figures["transport"], transport);
    EXPECT_EQ(created.empty(), transport == "udp") << transport << ": " << created.size() << " created";
    const double tick = figures["lockstep_tick_p50_us"].get<double>();
    const double pingpong = figures["pingpong_p50_us"].get<double>();
    ASSERT_GT(pingpong, 0.0);
    EXPECT_NEAR(figures["lockstep_round_trips"].get<double>(), tick / pingpong, 0.006);
    EXPECT_GT(figures["lockstep_speed"].get<double>(), 0.0);
  }
  // Only the config's choices.
  LaunchResult refused = run_program({bin_path("ddsbot"), "bench", "--transport", "tcp"},
                                     std::chrono::seconds(30));
  EXPECT_EQ(refused.exit_code, 2) << refused.text();
}

}  // namespace
}  // namespace ddsbot::testing
