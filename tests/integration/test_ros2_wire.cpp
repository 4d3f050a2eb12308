// ddsbot-ros2 checked on the wire, with no ROS 2 installed: an outside
// client (tests/ros2_wire: its own types from IDL written from ROS 2's .msg
// files) discovers the product's endpoints and reads and drives them, and
// ROS 2's own CDR decoder (Foxglove's rosmsg2-serialization with ROS 2's
// message definitions) decodes the bytes the product wrote. What they saw
// is compared with the services' own CSV traces.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A CSV file of text fields (frames, topics), quotes as RFC 4180 has them.
struct TextCsv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    throw std::runtime_error("no column " + name);
  }
  std::string at(std::size_t row, const std::string& name) const { return rows[row][column(name)]; }
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

TextCsv read_text_csv(const std::string& path) {
  TextCsv table;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) table.columns = split_csv_line(line);
  while (std::getline(in, line)) {
    if (!line.empty()) table.rows.push_back(split_csv_line(line));
  }
  return table;
}

// Waits, bounded, until `done()`: woken by each file written or moved into
// `dir` (inotify), and at least every 250 ms for what no file in it shows
// (the run ended, say).
bool wait_in_dir(const std::string& dir, const std::function<bool()>& done,
                 std::chrono::milliseconds timeout) {
  const int fd = inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
  if (fd < 0) return done();
  inotify_add_watch(fd, dir.c_str(), IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_CREATE);
  const auto deadline = Clock::now() + timeout;
  bool ok = done();
  while (!ok && Clock::now() < deadline) {
    pollfd pfd{fd, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    poll(&pfd, 1, static_cast<int>(std::clamp<long>(left.count(), 1, 250)));
    char events[4096];
    while (read(fd, events, sizeof events) > 0) {
    }
    ok = done();
  }
  close(fd);
  return ok;
}

std::string read_file_if_any(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ddsbot-ros2-probe as a child process, on loopback discovery.
class Probe {
 public:
  Probe(const std::string& out_dir, int ros_domain, const std::string& ros_namespace,
        const std::vector<std::string>& extra = {})
      : out_dir_(out_dir) {
    fs::create_directories(out_dir);
    std::vector<std::string> argv{bin_path("ddsbot-ros2-probe"), "--domain",
                                  std::to_string(ros_domain), "--namespace", ros_namespace,
                                  "--out", out_dir, "--localhost", "--raw-count", "5000",
                                  "--ready-file", out_dir + "/ready"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    pid_ = fork();
    if (pid_ == 0) {
      const int log = ::open((out_dir + "/probe.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(log, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
      std::vector<char*> args;
      for (std::string& arg : argv) args.push_back(arg.data());
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Probe() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Probe(const Probe&) = delete;
  Probe& operator=(const Probe&) = delete;

  bool wait_ready() {
    return wait_in_dir(out_dir_, [&] { return fs::exists(out_dir_ + "/ready"); },
                       std::chrono::seconds(20));
  }
  // Until it has discovered the product's writer of `topic`.
  bool wait_for_writer(const std::string& topic) {
    return wait_in_dir(out_dir_, [&] {
      const std::string text = read_file_if_any(out_dir_ + "/endpoints.csv");
      return text.find("writer," + topic + ",") != std::string::npos;
    }, std::chrono::seconds(20));
  }
  // SIGTERM, then its exit status (bounded wait on the process itself).
  int stop() {
    if (exited_) return status_;
    kill(pid_, SIGTERM);
    return wait_exit();
  }
  int wait_exit() {
    if (exited_) return status_;
    int status = 0;
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      const int fd = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
      if (fd >= 0) {
        pollfd pfd{fd, POLLIN, 0};
        poll(&pfd, 1, 1000);
        close(fd);
      }
    }
    exited_ = true;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return status_;
  }
  std::string file(const std::string& name) const { return out_dir_ + "/" + name; }

  nlohmann::json summary() const { return nlohmann::json::parse(read_file(file("summary.json"))); }

 private:
  std::string out_dir_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
};

// `node decode.mjs RAW TYPE`: ROS 2's decoder's JSON, one object per sample.
std::vector<nlohmann::json> ros2_decode(const std::string& raw_file, const std::string& type) {
  const LaunchResult run = run_program(
      {"/usr/bin/env", "node", source_path("tests/ros2_wire/decode.mjs"), raw_file, type},
      std::chrono::seconds(60));
  EXPECT_EQ(run.exit_code, 0) << run.text();
  std::vector<nlohmann::json> out;
  for (const std::string& line : run.lines) {
    if (!line.empty() && line.front() == '{') out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

std::int64_t stamp_ns(const nlohmann::json& header) {
  return header["stamp"]["sec"].get<std::int64_t>() * 1'000'000'000 +
         header["stamp"]["nanosec"].get<std::int64_t>();
}

// Trace rows by their time (t_s, ns): the key a stamp is matched on.
std::map<std::int64_t, std::size_t> rows_by_time(const CsvTable& table) {
  std::map<std::int64_t, std::size_t> by_time;
  const std::size_t t = table.column("t_s");
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    by_time[std::llround(table.rows[i][t] * 1e9)] = i;
  }
  return by_time;
}

std::string lockstep_graph(const std::string& dir, int ros_domain) {
  return write_graph(dir, "ros2: { domain_id: " + std::to_string(ros_domain) +
                              ", discovery: localhost }\n" + default_services("never", 0.2));
}

// A realtime robot driven by body commands only (no scenario), with the
// limiter's ramps: 0.25 m/s^2 and 1 rad/s^2.
std::string driven_graph(const std::string& dir, int ros_domain, double duration_s,
                         const std::string& ros2_extra = "") {
  return write_graph(
      dir, std::string("plant: { clock: realtime }\n") +
               "controller:\n"
               "  feedforward: true\n"
               "  setpoint_source: body\n"
               "  limits: { linear: { max_acceleration: 0.25 }, angular: { max_acceleration: 1.0 } }\n"
               "run: { duration_s: " + std::to_string(duration_s) + " }\n"
               "ros2: { domain_id: " + std::to_string(ros_domain) + ", discovery: localhost" +
               ros2_extra + " }\n"
               "services:\n"
               "  - { name: plant, executable: ddsbot-plant, clock: true }\n"
               "  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }\n"
               "  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }\n"
               "  - { name: odometry, executable: ddsbot-odometry }\n");
}

// write_graph names config/robot.yaml on its first line: another robot file there.
std::string with_robot_file(const std::string& graph_path, const std::string& robot_path) {
  std::string text = read_file(graph_path);
  text.replace(0, text.find('\n'), "robot: " + robot_path);
  write_file(graph_path, text);
  return graph_path;
}

// A hook that starts `start` once every service is READY (the clock starts).
LineHook when_ready(const std::function<void()>& start) {
  return [start, done = false](const std::string& line, pid_t,
                               const std::map<std::string, std::vector<pid_t>>&) mutable {
    if (done || line.find("[launch] all services ready") == std::string::npos) return;
    done = true;
    start();
  };
}

// A real-time run of the default graph with --ros2, until the probe in
// `probe_dir` has seen `enough()`; then SIGINT to the launcher, as Ctrl-C.
// Matching ROS 2's side takes what discovery takes on a loaded machine, so
// the run lasts until the probe has its samples, not for a set time.
struct UntilResult {
  LaunchResult run;
  bool enough = false;
};
UntilResult run_until(const std::string& dir, int domain, int ros_domain,
                      const std::string& probe_dir, const std::function<bool()>& enough) {
  const std::string graph = write_graph(
      dir, "plant: { clock: realtime }\nrun: { duration_s: 0 }\nros2: { domain_id: " +
               std::to_string(ros_domain) + ", discovery: localhost }\n" +
               default_services("never", 0.2));
  UntilResult result;
  std::atomic<bool> ended{false};
  std::thread waiter;
  result.run = run_launch(
      graph, domain, {"--ros2", "--trace-dir", dir + "/traces"}, std::chrono::seconds(150),
      [&](const std::string& line, pid_t launcher, const std::map<std::string, std::vector<pid_t>>&) {
        if (waiter.joinable() || line.find("[launch] all services ready") == std::string::npos) return;
        waiter = std::thread([&, launcher] {
          result.enough = wait_in_dir(probe_dir, [&] { return ended || enough(); },
                                      std::chrono::seconds(90)) && !ended;
          if (!ended) kill(launcher, SIGINT);
        });
      });
  ended = true;
  if (waiter.joinable()) waiter.join();
  return result;
}

std::size_t lines_in(const std::string& path) {
  std::ifstream in(path);
  return static_cast<std::size_t>(std::count(std::istreambuf_iterator<char>(in),
                                             std::istreambuf_iterator<char>(), '\n'));
}

// What the product's participant announced: (kind, topic, type, reliability,
// durability) of every endpoint of the participant that holds rt/ddsbot/odom.
std::set<std::vector<std::string>> product_endpoints(const TextCsv& endpoints,
                                                     std::string& prefix) {
  for (std::size_t i = 0; i < endpoints.rows.size(); ++i) {
    if (endpoints.at(i, "topic") == "rt/ddsbot/odom") prefix = endpoints.at(i, "participant_guid_prefix");
  }
  std::set<std::vector<std::string>> out;
  for (std::size_t i = 0; i < endpoints.rows.size(); ++i) {
    if (endpoints.at(i, "participant_guid_prefix") != prefix) continue;
    out.insert({endpoints.at(i, "kind"), endpoints.at(i, "topic"), endpoints.at(i, "type"),
                endpoints.at(i, "reliability"), endpoints.at(i, "durability")});
  }
  return out;
}

TEST(Ros2Wire, Ros2ToolsDiscoverRos2sTopicNamesTypeNamesQosAndTheNode) {
  const std::string dir = make_test_dir("ros2_discovery");
  Probe probe(dir + "/probe", 151, "/ddsbot");
  ASSERT_TRUE(probe.wait_ready());
  const auto seen_everything = [&] {
    const std::string endpoints = read_file_if_any(probe.file("endpoints.csv"));
    const std::string diagnostics = read_file_if_any(probe.file("diagnostics.csv"));
    for (const char* topic : {"odom", "tf", "tf_static", "joint_states", "diagnostics", "cmd_vel"}) {
      if (endpoints.find(std::string(",rt/ddsbot/") + topic + ",") == std::string::npos) return false;
    }
    for (const char* service : {"plant", "controller_left", "controller_right", "odometry", "scenario"}) {
      if (diagnostics.find(std::string("ddsbot: ") + service) == std::string::npos) return false;
    }
    return endpoints.find(",ros_discovery_info,") != std::string::npos &&
           lines_in(probe.file("tf_static.csv")) == 3 && lines_in(probe.file("discovery_info.csv")) == 2;
  };
  const UntilResult until = run_until(dir, 150, 151, dir + "/probe", seen_everything);
  ASSERT_TRUE(until.enough) << until.run.text();
  EXPECT_EQ(until.run.verdict(), "stopped") << until.run.text();
  ASSERT_EQ(probe.stop(), 0);

  std::string prefix;
  const auto announced = product_endpoints(read_text_csv(probe.file("endpoints.csv")), prefix);
  // ROS 2's names: "rt" + /namespace/topic, the type nav_msgs::msg::dds_::Odometry_,
  // the default profile (reliable, volatile), /tf_static and the graph
  // information latched (transient local).
  const std::set<std::vector<std::string>> expected{
      {"writer", "rt/ddsbot/odom", "nav_msgs::msg::dds_::Odometry_", "reliable", "volatile"},
      {"writer", "rt/ddsbot/tf", "tf2_msgs::msg::dds_::TFMessage_", "reliable", "volatile"},
      {"writer", "rt/ddsbot/tf_static", "tf2_msgs::msg::dds_::TFMessage_", "reliable",
       "transient_local"},
      {"writer", "rt/ddsbot/joint_states", "sensor_msgs::msg::dds_::JointState_", "reliable",
       "volatile"},
      {"writer", "rt/ddsbot/diagnostics", "diagnostic_msgs::msg::dds_::DiagnosticArray_",
       "reliable", "volatile"},
      {"reader", "rt/ddsbot/cmd_vel", "geometry_msgs::msg::dds_::TwistStamped_", "reliable",
       "volatile"},
      {"writer", "ros_discovery_info", "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_",
       "reliable", "transient_local"},
  };
  EXPECT_EQ(announced, expected);

  // Its participant says its enclave, as ROS 2's do.
  const TextCsv participants = read_text_csv(probe.file("participants.csv"));
  bool found = false;
  for (std::size_t i = 0; i < participants.rows.size(); ++i) {
    if (participants.at(i, "guid_prefix") != prefix) continue;
    found = true;
    EXPECT_EQ(participants.at(i, "user_data"), "enclave=/;");
  }
  EXPECT_TRUE(found) << prefix;

  // ros_discovery_info names the node /ddsbot/ddsbot, with the GUIDs of
  // exactly the endpoints the probe discovered (the participant's own GUID:
  // its prefix and entity id 0x000001c1).
  const TextCsv endpoints = read_text_csv(probe.file("endpoints.csv"));
  std::set<std::string> writers, readers;
  for (std::size_t i = 0; i < endpoints.rows.size(); ++i) {
    if (endpoints.at(i, "participant_guid_prefix") != prefix) continue;
    if (endpoints.at(i, "topic") == "ros_discovery_info") continue;
    (endpoints.at(i, "kind") == "writer" ? writers : readers).insert(endpoints.at(i, "endpoint_guid"));
  }
  const TextCsv info = read_text_csv(probe.file("discovery_info.csv"));
  ASSERT_EQ(info.rows.size(), 1u);
  EXPECT_EQ(info.at(0, "participant_gid"), prefix + "000001c1");
  EXPECT_EQ(info.at(0, "node_namespace"), "/ddsbot");
  EXPECT_EQ(info.at(0, "node_name"), "ddsbot");
  const auto gids = [](const std::string& joined) {
    std::set<std::string> out;
    std::stringstream s(joined);
    for (std::string gid; std::getline(s, gid, '|');) out.insert(gid);
    return out;
  };
  EXPECT_EQ(gids(info.at(0, "writer_gids")), writers);
  EXPECT_EQ(gids(info.at(0, "reader_gids")), readers);

  // tf_static, latched, came though the probe joined before: each axle
  // b/2 = 0.1 m to its side and r = 0.035 m up from base_link.
  const TextCsv mounts = read_text_csv(probe.file("tf_static.csv"));
  ASSERT_EQ(mounts.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(std::stod(mounts.at(0, "ty")), 0.1);
  EXPECT_DOUBLE_EQ(std::stod(mounts.at(1, "ty")), -0.1);
  EXPECT_DOUBLE_EQ(std::stod(mounts.at(0, "tz")), 0.035);
  EXPECT_EQ(mounts.at(0, "frame_id"), "ddsbot/base_link");
  EXPECT_EQ(mounts.at(0, "child_frame_id"), "ddsbot/left_wheel");
  EXPECT_EQ(mounts.at(1, "child_frame_id"), "ddsbot/right_wheel");

  // Diagnostics, each service's state in them.
  const TextCsv diagnostics = read_text_csv(probe.file("diagnostics.csv"));
  std::set<std::string> named;
  for (std::size_t i = 0; i < diagnostics.rows.size(); ++i) named.insert(diagnostics.at(i, "name"));
  for (const char* service : {"plant", "controller_left", "controller_right", "odometry", "scenario"}) {
    EXPECT_EQ(named.count(std::string("ddsbot: ") + service), 1u) << service;
  }
  EXPECT_GE(probe.summary()["diagnostics"].get<int>(), 1);
}

// Read by ROS 2 and not driven by it, the graph is the graph without it:
// in lockstep the traces are byte for byte those of a run without --ros2.
TEST(Ros2Wire, ReadByRos2TheLockstepTracesAreThoseOfARunWithoutIt) {
  const std::string dir = make_test_dir("ros2_identical");
  Probe probe(dir + "/probe", 161, "/ddsbot");
  ASSERT_TRUE(probe.wait_ready());
  const LaunchResult run = run_launch(lockstep_graph(dir, 161), 160,
                                      {"--ros2", "--trace-dir", dir + "/traces"},
                                      std::chrono::seconds(120));
  ASSERT_EQ(run.verdict(), "complete") << run.text();
  ASSERT_EQ(probe.stop(), 0);
  const LaunchResult plain = run_launch(lockstep_graph(dir, 161), 160,
                                        {"--trace-dir", dir + "/plain"}, std::chrono::seconds(120));
  ASSERT_EQ(plain.verdict(), "complete") << plain.text();
  for (const char* trace : {"plant.csv", "controller_left.csv", "controller_right.csv",
                            "odometry.csv"}) {
    const std::string with_ros2 = read_file(dir + "/traces/" + trace);
    EXPECT_GT(with_ros2.size(), 10000u) << trace;  // 14 s at 100 Hz: over 1400 rows
    EXPECT_EQ(with_ros2, read_file(dir + "/plain/" + trace)) << trace;
  }
}

TEST(Ros2Wire, Ros2sOwnDecoderReadsOdomTfAndJointStatesAsTheTracesHaveThem) {
  const std::string dir = make_test_dir("ros2_decode");
  Probe probe(dir + "/probe", 153, "/ddsbot");
  ASSERT_TRUE(probe.wait_ready());
  const std::string traces = dir + "/traces";
  const UntilResult until = run_until(dir, 152, 153, dir + "/probe", [&] {
    return lines_in(probe.file("raw_odom.txt")) >= 200 && lines_in(probe.file("raw_tf.txt")) >= 200 &&
           lines_in(probe.file("raw_joint_states.txt")) >= 200;
  });
  ASSERT_TRUE(until.enough) << until.run.text();
  ASSERT_EQ(probe.stop(), 0);

  const CsvTable odometry = read_csv(traces + "/odometry.csv");
  const CsvTable plant = read_csv(traces + "/plant.csv");
  const auto odometry_at = rows_by_time(odometry);
  const auto plant_at = rows_by_time(plant);
  const double count_rad = 2.0 * M_PI / 3200.0;

  // nav_msgs/Odometry: the pose and twist of the odometry trace's row of the
  // same stamp, bit for bit; the yaw as the quaternion (0, 0, sin phi/2, cos phi/2).
  int compared = 0;
  for (const nlohmann::json& o : ros2_decode(probe.file("raw_odom.txt"), "nav_msgs/msg/Odometry")) {
    const auto row = odometry_at.find(stamp_ns(o["header"]));
    ASSERT_NE(row, odometry_at.end()) << o.dump();
    const std::vector<double>& r = odometry.rows[row->second];
    EXPECT_EQ(o["header"]["frame_id"], "ddsbot/odom");
    EXPECT_EQ(o["child_frame_id"], "ddsbot/base_link");
    EXPECT_EQ(o["pose"]["pose"]["position"]["x"].get<double>(), r[odometry.column("x_m")]);
    EXPECT_EQ(o["pose"]["pose"]["position"]["y"].get<double>(), r[odometry.column("y_m")]);
    const double phi = r[odometry.column("phi_rad")];
    EXPECT_NEAR(o["pose"]["pose"]["orientation"]["z"].get<double>(), std::sin(phi / 2), 1e-15);
    EXPECT_NEAR(o["pose"]["pose"]["orientation"]["w"].get<double>(), std::cos(phi / 2), 1e-15);
    EXPECT_EQ(o["twist"]["twist"]["linear"]["x"].get<double>(), r[odometry.column("linear_m_s")]);
    EXPECT_EQ(o["twist"]["twist"]["angular"]["z"].get<double>(),
              r[odometry.column("angular_rad_s")]);
    // The heading's variance, 2 (q^2/12) / b^2 with q = 2 pi 0.035 / 3200 m:
    // 1.9678166e-8 rad^2 (odometry_covariance.hpp; its unit test works it).
    ASSERT_EQ(o["pose"]["covariance"].size(), 36u);
    EXPECT_NEAR(o["pose"]["covariance"][35].get<double>(), 1.9678166e-8, 1e-14);
    ++compared;
  }
  EXPECT_GE(compared, 100);

  compared = 0;
  for (const nlohmann::json& m : ros2_decode(probe.file("raw_tf.txt"), "tf2_msgs/msg/TFMessage")) {
    ASSERT_EQ(m["transforms"].size(), 1u);
    const nlohmann::json& t = m["transforms"][0];
    const auto row = odometry_at.find(stamp_ns(t["header"]));
    ASSERT_NE(row, odometry_at.end());
    EXPECT_EQ(t["child_frame_id"], "ddsbot/base_link");
    EXPECT_EQ(t["transform"]["translation"]["x"].get<double>(),
              odometry.rows[row->second][odometry.column("x_m")]);
    ++compared;
  }
  EXPECT_GE(compared, 100);

  // sensor_msgs/JointState: each wheel's angle the plant's counts x 2 pi /
  // 3200, its speed their difference over the 10 ms tick.
  compared = 0;
  for (const nlohmann::json& j :
       ros2_decode(probe.file("raw_joint_states.txt"), "sensor_msgs/msg/JointState")) {
    EXPECT_EQ(j["name"], nlohmann::json::array({"left_wheel_joint", "right_wheel_joint"}));
    const auto row = plant_at.find(stamp_ns(j["header"]));
    ASSERT_NE(row, plant_at.end());
    if (row->second == 0) continue;
    const std::vector<double>& now = plant.rows[row->second];
    const std::vector<double>& before = plant.rows[row->second - 1];
    std::size_t i = 0;
    for (const char* wheel : {"left_counts", "right_counts"}) {
      const double counts = now[plant.column(wheel)];
      EXPECT_NEAR(j["position"][i].get<double>(), counts * count_rad, 1e-12);
      EXPECT_NEAR(j["velocity"][i].get<double>(),
                  (counts - before[plant.column(wheel)]) * count_rad / 0.01, 1e-9);
      ++i;
    }
    EXPECT_TRUE(j["effort"].empty());
    ++compared;
  }
  EXPECT_GE(compared, 100);
}

// v = 0.1 m/s, w = 0.3 rad/s asked for from the start: the wheels' references
// ramp up by at most (0.25 m/s^2 + 1 rad/s^2 x b/2) x 10 ms / r
// = (0.25 + 0.1) x 0.01 / 0.035 = 0.1 rad/s a tick, to (v -/+ w b/2) / r:
// left (0.1 - 0.03) / 0.035 = 2 rad/s, right 0.13 / 0.035 = 3.7142857 rad/s.
TEST(Ros2Wire, CmdVelFromAnOutsidePublisherDrivesTheRobotThroughTheLimiter) {
  const std::string dir = make_test_dir("ros2_cmd_vel");
  const std::string traces = dir + "/traces";
  std::unique_ptr<Probe> probe;
  const LaunchResult run = run_launch(
      driven_graph(dir, 155, 8.0), 154, {"--ros2", "--trace-dir", traces}, std::chrono::seconds(120),
      when_ready([&] {
        probe = std::make_unique<Probe>(dir + "/probe", 155, "/ddsbot",
                                        std::vector<std::string>{"--cmd-vel", "0.1,0.3"});
      }));
  ASSERT_EQ(run.verdict(), "complete") << run.text();
  ASSERT_TRUE(probe);
  ASSERT_EQ(probe->stop(), 0);
  EXPECT_GT(probe->summary()["cmd_vel_published"].get<int>(), 10);

  for (const auto& [wheel, target] : {std::pair{"left", 2.0}, std::pair{"right", 3.7142857142857144}}) {
    const CsvTable c = read_csv(traces + "/controller_" + wheel + ".csv");
    const std::size_t ref = c.column("reference_rad_s");
    double peak = 0;
    for (std::size_t i = 1; i < c.rows.size(); ++i) {
      EXPECT_LE(c.rows[i][ref] - c.rows[i - 1][ref], 0.1 + 1e-9) << wheel << " row " << i;
      peak = std::max(peak, c.rows[i][ref]);
    }
    EXPECT_NEAR(peak, target, 1e-9) << wheel;
  }
  // Feedforward 1/K on the model the plant runs: the odometry ends at the
  // commanded twist (the last half second's mean).
  const CsvTable o = read_csv(traces + "/odometry.csv");
  double v = 0, w = 0;
  int n = 0;
  for (std::size_t i = o.rows.size() - 50; i < o.rows.size(); ++i, ++n) {
    v += o.rows[i][o.column("linear_m_s")];
    w += o.rows[i][o.column("angular_rad_s")];
  }
  EXPECT_NEAR(v / n, 0.1, 0.005);
  EXPECT_NEAR(w / n, 0.3, 0.015);
}

// cmd_vel as geometry_msgs/Twist (ros2.cmd_vel_stamped: false, as
// teleop_twist_keyboard sends it) from a publisher that dies by SIGKILL 1.5 s
// after it matched, sending no last zero: the controllers' setpoint timeout (0.5 s)
// stops the robot all the same.
TEST(Ros2Wire, APublisherThatDiesLeavesTheRobotStoppedByTheSetpointTimeout) {
  const std::string dir = make_test_dir("ros2_crash");
  const std::string traces = dir + "/traces";
  std::unique_ptr<Probe> probe;
  const LaunchResult run = run_launch(
      driven_graph(dir, 157, 10.0, ", cmd_vel_stamped: false"), 156,
      {"--ros2", "--trace-dir", traces}, std::chrono::seconds(120), when_ready([&] {
        probe = std::make_unique<Probe>(
            dir + "/probe", 157, "/ddsbot",
            std::vector<std::string>{"--cmd-vel", "0.1,0", "--cmd-vel-type", "twist",
                                     "--crash-after-s", "1.5"});
      }));
  ASSERT_EQ(run.verdict(), "complete") << run.text();
  ASSERT_TRUE(probe);
  EXPECT_EQ(probe->wait_exit(), 128 + SIGKILL);
  const CsvTable o = read_csv(traces + "/odometry.csv");
  double fastest = 0;
  for (const auto& row : o.rows) fastest = std::max(fastest, row[o.column("linear_m_s")]);
  EXPECT_GT(fastest, 0.08);  // it drove
  // Stopped at the end: the last half second at rest, the controllers
  // commanding 0 V for a stale reference (CommandReason::stale_reference, 4).
  for (std::size_t i = o.rows.size() - 50; i < o.rows.size(); ++i) {
    EXPECT_EQ(o.rows[i][o.column("linear_m_s")], 0.0) << "row " << i;
  }
  const CsvTable c = read_csv(traces + "/controller_left.csv");
  EXPECT_EQ(c.rows.back()[c.column("reason")], 4.0);
  EXPECT_EQ(c.rows.back()[c.column("voltage_v")], 0.0);
}

// Two robots on one machine and one ROS 2 domain (and one graph domain: two
// runs), robot_a and robot_b: each under its own namespace and frames, and
// only robot_a's cmd_vel drives robot_a; robot_b does not move.
TEST(Ros2Wire, TwoRobotsOnOneNetworkEachFollowOnlyTheirOwnCmdVel) {
  const std::string dir = make_test_dir("ros2_two_robots");
  std::map<std::string, std::string> graphs;
  for (const std::string name : {"robot_a", "robot_b"}) {
    const std::string robot_dir = dir + "/" + name;
    fs::create_directories(robot_dir);
    write_robot(robot_dir, {});
    std::string robot = read_file(robot_dir + "/robot.yaml");
    const std::size_t at = robot.find("\nname: ddsbot\n");
    ASSERT_NE(at, std::string::npos) << "config/robot.yaml names its robot";
    robot.replace(at, 13, "\nname: " + name);
    write_file(robot_dir + "/robot.yaml", robot);
    graphs[name] = with_robot_file(driven_graph(robot_dir, 159, 7.0), robot_dir + "/robot.yaml");
  }
  Probe watcher(dir + "/watch_b", 159, "/robot_b");  // reads robot_b, drives nothing
  ASSERT_TRUE(watcher.wait_ready());
  LaunchResult run_b;
  std::thread robot_b([&] {
    run_b = run_launch(graphs["robot_b"], 158,
                       {"--ros2", "--trace-dir", dir + "/robot_b/traces", "--duration", "11"},
                       std::chrono::seconds(120));
  });
  std::unique_ptr<Probe> driver;
  const LaunchResult run_a = run_launch(
      graphs["robot_a"], 158, {"--ros2", "--trace-dir", dir + "/robot_a/traces"},
      std::chrono::seconds(120), when_ready([&] {
        driver = std::make_unique<Probe>(dir + "/drive_a", 159, "/robot_a",
                                         std::vector<std::string>{"--cmd-vel", "0.1,0"});
      }));
  robot_b.join();
  ASSERT_EQ(run_a.verdict(), "complete") << run_a.text();
  ASSERT_EQ(run_b.verdict(), "complete") << run_b.text();
  ASSERT_TRUE(driver);
  ASSERT_EQ(driver->stop(), 0);
  ASSERT_EQ(watcher.stop(), 0);

  const CsvTable a = read_csv(dir + "/robot_a/traces/odometry.csv");
  EXPECT_NEAR(a.rows.back()[a.column("linear_m_s")], 0.1, 0.005);
  const CsvTable b = read_csv(dir + "/robot_b/traces/odometry.csv");
  for (const auto& row : b.rows) ASSERT_EQ(row[b.column("x_m")], 0.0);

  // Each probe saw its own robot under its own frames.
  const TextCsv odom_a = read_text_csv(driver->file("odom.csv"));
  ASSERT_FALSE(odom_a.rows.empty());
  EXPECT_EQ(odom_a.at(0, "frame_id"), "robot_a/odom");
  EXPECT_EQ(odom_a.at(0, "child_frame_id"), "robot_a/base_link");
  const TextCsv odom_b = read_text_csv(watcher.file("odom.csv"));
  ASSERT_FALSE(odom_b.rows.empty());
  for (std::size_t i = 0; i < odom_b.rows.size(); ++i) {
    EXPECT_EQ(odom_b.at(i, "frame_id"), "robot_b/odom");
    EXPECT_EQ(std::stod(odom_b.at(i, "x")), 0.0);
  }
  // Both robots are on the one network: the watcher discovered both.
  const std::string endpoints = read_file(watcher.file("endpoints.csv"));
  EXPECT_NE(endpoints.find("writer,rt/robot_a/odom,"), std::string::npos);
  EXPECT_NE(endpoints.find("writer,rt/robot_b/odom,"), std::string::npos);
  EXPECT_NE(endpoints.find("reader,rt/robot_a/cmd_vel,"), std::string::npos);
}

}  // namespace
}  // namespace ddsbot::testing
