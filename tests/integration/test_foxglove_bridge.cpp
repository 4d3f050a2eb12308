// The Foxglove bridge, checked by clients nobody here wrote: Foxglove's own
// FoxgloveClient and OMG IDL decoder (tests/live_client, pinned by its
// lockfile). The client script starts the run itself (`ddsbot launch
// --live`), so that it is connected while the run goes, and says what it
// saw in one JSON line: the channels and their schemas, every decoded
// sample against the services' own CSV traces, the parameters, driving
// allowed and refused, hostile frames, and a client that never reads.
#include <gtest/gtest.h>

#include <filesystem>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

// `node check_bridge.mjs MODE ...`: its one JSON line.
nlohmann::json bridge_client(const std::string& mode, const std::string& config, int domain,
                             int port, const std::string& trace_dir,
                             const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{"/usr/bin/env", "node",
                                source_path("tests/live_client/check_bridge.mjs"),
                                mode,
                                "--ddsbot", bin_path("ddsbot"),
                                "--config", config,
                                "--domain", std::to_string(domain),
                                "--port", std::to_string(port),
                                "--trace-dir", trace_dir};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const LaunchResult run = run_program(argv, std::chrono::seconds(110));
  EXPECT_FALSE(run.timed_out);
  for (auto it = run.lines.rbegin(); it != run.lines.rend(); ++it) {
    if (!it->empty() && it->front() == '{') return nlohmann::json::parse(*it);
  }
  ADD_FAILURE() << "no JSON from the bridge's client: " << run.text();
  return nlohmann::json::object();
}

// The one row of the bridge's trace.
double bridge_value(const std::string& trace_dir, const std::string& column) {
  const CsvTable t = read_csv(trace_dir + "/bridge.csv");
  EXPECT_EQ(t.rows.size(), 1u) << trace_dir;
  return t.rows.empty() ? -1.0 : t.rows[0][t.column(column)];
}

// A realtime graph without a scenario (the client drives it), until stopped.
std::string live_graph(const std::string& dir, int port) {
  return write_graph(dir, "plant: { clock: realtime }\nrun: { duration_s: 0 }\nbridge: { port: " +
                              std::to_string(port) + " }\n" +
                              "services:\n"
                              "  - { name: plant, executable: ddsbot-plant, clock: true }\n"
                              "  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }\n"
                              "  - { name: controller_right, executable: ddsbot-wheel-controller, args: [--wheel, right] }\n"
                              "  - { name: odometry, executable: ddsbot-odometry }\n");
}

TEST(FoxgloveBridge, AFoxgloveClientDecodesEveryTopicAsTheTracesHaveItAndDrives) {
  const std::string dir = make_test_dir("bridge_full");
  const nlohmann::json got =
      bridge_client("full", live_graph(dir, 18811), 141, 18811, dir + "/traces", {"--drive", "yes"});
  ASSERT_TRUE(got["errors"].empty()) << got.dump();
  const nlohmann::json& c = got["checks"];
  EXPECT_EQ(c["capabilities"], nlohmann::json::array({"parameters", "clientPublish"}));
  // Every recorded topic as cdr + omgidl (the client parsed each schema):
  // each wheel's state, command and setpoint (6), the body command,
  // odometry and its resume copy, ground truth, the tick digests, link
  // health, status and parameter changes (14); and the two JSON channels
  // Foxglove's 3D panel draws. Not ddsbot/monitor/odometry, a copy of
  // odometry's for the launcher.
  EXPECT_EQ(c["channels"], 16);
  EXPECT_EQ(c["json_channels"], 2);
  EXPECT_GT(c["frames"]["base_link"].get<int>(), 0);
  EXPECT_GT(c["frames"]["truth"].get<int>(), 0);
  // Each decoded sample equals the trace's row of the same seq.
  EXPECT_TRUE(got["mismatches"].empty()) << got["mismatches"].dump();
  for (const char* what : {"left_states", "right_states", "left_commands", "right_commands", "odometry"}) {
    EXPECT_GE(got["compared"][what].get<int>(), 100) << what << ": " << got["compared"].dump();
  }
  // Every effective key readable; the config's gain; a live-tunable one set
  // comes back as set; out of range or not live-tunable: refused (level 2).
  EXPECT_GT(c["parameters"].get<int>(), 50);
  EXPECT_EQ(c["kp"], 2.0);
  EXPECT_EQ(c["kp_after_set"], 3.0);
  ASSERT_EQ(c["set_refusals"].size(), 2u) << c["set_refusals"].dump();
  EXPECT_EQ(c["set_refusals"][0][0], 2);
  EXPECT_NE(c["set_refusals"][0][1].get<std::string>().find("must be >= 0 and <= 1000 (got 5000)"),
            std::string::npos);
  EXPECT_NE(c["set_refusals"][1][1].get<std::string>().find("not live-tunable"), std::string::npos);
  // 0.3 m/s forward through clientPublish: the odometry went 10 cm forward.
  EXPECT_GT(c["drove_m"].get<double>(), 0.1);
  // Stopped by SIGINT, as Ctrl-C would.
  EXPECT_EQ(c["launcher_exit"], 130);
  // The bridge's trace: one connection, nothing dropped for a reading client.
  EXPECT_EQ(bridge_value(dir + "/traces", "connections"), 1.0);
  EXPECT_EQ(bridge_value(dir + "/traces", "frames_dropped"), 0.0);
  EXPECT_GT(bridge_value(dir + "/traces", "body_commands"), 0.0);
}

TEST(FoxgloveBridge, WithoutAllowDriveAClientsPublishIsRefused) {
  const std::string dir = make_test_dir("bridge_no_drive");
  const nlohmann::json got = bridge_client("full", live_graph(dir, 18812), 142, 18812, dir + "/traces");
  ASSERT_TRUE(got["errors"].empty()) << got.dump();
  EXPECT_EQ(got["checks"]["capabilities"], nlohmann::json::array({"parameters"}));
  EXPECT_NE(got["checks"]["drive_refusal"].get<std::string>().find("bridge.allow_drive"), std::string::npos);
  EXPECT_EQ(bridge_value(dir + "/traces", "body_commands"), 0.0);
}

TEST(FoxgloveBridge, HostileFramesAreAnsweredAndTheBridgeStaysUp) {
  const std::string dir = make_test_dir("bridge_abuse");
  const nlohmann::json got = bridge_client("abuse", live_graph(dir, 18813), 143, 18813, dir + "/traces");
  ASSERT_TRUE(got["errors"].empty()) << got.dump();
  const nlohmann::json& c = got["checks"];
  // Each answered with an error status (level 2), the connection kept.
  for (const auto& [what, level] : c["levels"].items()) EXPECT_EQ(level, 2) << what;
  EXPECT_EQ(c["levels"].size(), 8u);
  EXPECT_EQ(c["still_answers"], 1);
  EXPECT_EQ(c["connections_opened"], 1000);
  // The 100 MB message's connection closed; the others still answered.
  EXPECT_NE(c["big_message_close_code"], 1000);
  EXPECT_EQ(c["answers_after_big"], 1);
  EXPECT_EQ(c["launcher_exit"], 130);
  // The plant stepped on throughout: its trace has a row per tick.
  EXPECT_GT(read_csv(dir + "/traces/plant.csv").rows.size(), 10u);
}

TEST(FoxgloveBridge, AClientThatNeverReadsLeavesTheLockstepTracesByteIdentical) {
  const std::string dir = make_test_dir("bridge_slow");
  // 60 s of lockstep with a queue of 16 messages: the client, paused after
  // its first 10 messages, has far more coming than its queue holds.
  const std::string config = write_graph(
      dir, "run: { duration_s: 60 }\nbridge: { port: 18814, client_queue_messages: 16 }\n" +
               default_services("never", 0.2));
  const nlohmann::json got = bridge_client("slow", config, 144, 18814, dir + "/live");
  ASSERT_TRUE(got["errors"].empty()) << got.dump();
  EXPECT_EQ(got["checks"]["launcher_exit"], 0);
  // It stopped reading within the run's first half (message time).
  EXPECT_LT(got["checks"]["paused_at_ns"].get<double>(), 30e9);
  const LaunchResult plain = run_launch(config, 145, {"--trace-dir", dir + "/plain"}, std::chrono::seconds(90));
  ASSERT_EQ(plain.exit_code, 0) << plain.text();
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir + "/plain")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(read_file(dir + "/live/" + name), read_file(entry.path().string())) << name;
    ++compared;
  }
  EXPECT_GE(compared, 4);
  // What the client could not take was dropped from its queue, counted.
  EXPECT_GT(bridge_value(dir + "/live", "frames_dropped"), 0.0);
}

TEST(FoxgloveBridge, TheLivePageInABrowserShowsTheGraphsPoseAndDrivesWithTheArrowKey) {
  const std::string dir = make_test_dir("bridge_page");
  const nlohmann::json got = bridge_client("page", live_graph(dir, 18815), 146, 18815, dir + "/traces",
                                           {"--screenshot", dir + "/page.png"});
  ASSERT_TRUE(got["errors"].empty()) << got.dump();
  const nlohmann::json& c = got["checks"];
  // ArrowUp held: the pose the page shows went 5 cm forward; released: 0.
  EXPECT_GT(c["page_drove_m"].get<double>(), 0.05);
  EXPECT_EQ(c["page_command"], "v 0.00 m/s, ω 0.00 rad/s");
  // The pose it shows is one the odometry wrote; the gain is the config's.
  EXPECT_TRUE(c["shown_pose_in_trace"].get<bool>()) << c["shown"].dump();
  EXPECT_EQ(c["shown"]["kp"], 2.0);
  // It drew the path, and asked nothing of any other machine.
  EXPECT_GT(c["path_pixels"].get<int>(), 100);
  EXPECT_TRUE(c["outside_requests"].empty()) << c["outside_requests"].dump();
  EXPECT_GT(fs::file_size(dir + "/page.png"), 10000u);
  // Kp typed into the page came back as the run's value; 5000 was refused
  // with check's words.
  EXPECT_EQ(c["page_kp_after_set"], 3.5);
  EXPECT_NE(c["page_refusal"].get<std::string>().find("must be >= 0 and <= 1000 (got 5000)"), std::string::npos)
      << c["page_refusal"];
}

// A self-signed certificate for 127.0.0.1 and its key, from Debian's openssl.
void make_certificate(const std::string& dir) {
  const LaunchResult made = run_program(
      {"/usr/bin/openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:P-256",
       "-nodes", "-keyout", dir + "/tls.key", "-out", dir + "/tls.crt", "-days", "2", "-subj",
       "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1"},
      std::chrono::seconds(30));
  ASSERT_EQ(made.exit_code, 0) << made.text();
}

// Bound to every interface, with TLS and a token: Foxglove's client over
// wss:// with the token gets the graph; without the token, with a wrong one,
// or in plain ws://, it is refused; the page likewise.
TEST(FoxgloveBridge, OffLoopbackItSpeaksTlsAndAnswersOnlyItsToken) {
  const std::string dir = make_test_dir("bridge_tls");
  make_certificate(dir);
  const std::string token = "3f9c2a7b5d1e4c60a8b2";  // 20 characters
  write_file(dir + "/token", token + "\n");
  const std::string config = write_graph(
      dir, "plant: { clock: realtime }\nrun: { duration_s: 0 }\n"
           "bridge: { address: 0.0.0.0, port: 18816, tls_certificate: " + dir + "/tls.crt, tls_key: " +
               dir + "/tls.key, token_file: " + dir + "/token }\n" + default_services("never", 0.2));
  const nlohmann::json got = bridge_client("tls", config, 147, 18816, dir + "/traces",
                                           {"--ca", dir + "/tls.crt", "--token", token});
  ASSERT_TRUE(got["errors"].empty()) << got.dump();
  const nlohmann::json& c = got["checks"];
  EXPECT_GE(c["messages"].get<int>(), 10);
  EXPECT_EQ(c["bearer"], "open");
  EXPECT_EQ(c["no_token"], 401);
  EXPECT_EQ(c["wrong_token"], 401);
  EXPECT_EQ(c["plain_ws"], "error");  // no HTTP answer: the port speaks TLS only
  EXPECT_EQ(c["page"]["status"], 200);
  EXPECT_TRUE(c["page"]["html"].get<bool>());
  EXPECT_EQ(c["page_no_token"]["status"], 401);
  EXPECT_EQ(c["launcher_exit"], 130);
}

// Off loopback without TLS and a token, the config is refused before
// anything starts (exit 2, naming the key); so are half a TLS pair, a short
// token and a key that is not the certificate's, each naming its file.
TEST(FoxgloveBridge, OffLoopbackWithoutTlsAndATokenItRefusesToStart) {
  const std::string dir = make_test_dir("bridge_no_tls");
  make_certificate(dir);
  const LaunchResult other_key = run_program(
      {"/usr/bin/openssl", "genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256",
       "-out", dir + "/other.key"},
      std::chrono::seconds(30));
  ASSERT_EQ(other_key.exit_code, 0) << other_key.text();
  write_file(dir + "/short", "abc\n");
  write_file(dir + "/token", "0123456789abcdef0123\n");
  const auto launch = [&](const std::string& name, const std::string& bridge) {
    const std::string config = dir + "/" + name + ".yaml";
    write_file(config, graph_config("run: { duration_s: 5 }\nbridge: { " + bridge + " }\n" +
                                    default_services("never", 0.2)));
    return run_launch(config, 148, {"--live"}, std::chrono::seconds(60));
  };
  const LaunchResult open = launch("open", "address: 0.0.0.0, port: 18817");
  EXPECT_EQ(open.exit_code, 2) << open.text();
  EXPECT_TRUE(open.has_line("bridge.address: 0.0.0.0 lets other machines reach the bridge")) << open.text();
  EXPECT_FALSE(open.has_line("[launch] all services ready")) << open.text();
  const LaunchResult half = launch("half", "address: 0.0.0.0, port: 18817, tls_certificate: " + dir + "/tls.crt");
  EXPECT_EQ(half.exit_code, 2) << half.text();
  EXPECT_TRUE(half.has_line("bridge.tls_key")) << half.text();
  const std::string tls = "address: 0.0.0.0, port: 18817, tls_certificate: " + dir + "/tls.crt, ";
  // These two pass the config's checks; the bridge refuses them at its start
  // (exit 2: bad configuration, not restarted), which fails the run. Its
  // reason reaches the summary through its FAILED status, or, if it exits
  // before the launcher hears that, its own stderr.
  const auto refused = [&](const LaunchResult& run, const std::string& fragment) {
    EXPECT_EQ(run.exit_code, 1) << run.text();
    EXPECT_TRUE(run.has_problem("bridge failed (bad configuration")) << run.text();
    EXPECT_EQ(run.service("bridge")["exits"][0]["code"], 2) << run.text();
    EXPECT_TRUE(run.has_problem(fragment) || run.has_line(fragment)) << run.text();
  };
  refused(launch("short", tls + "tls_key: " + dir + "/tls.key, token_file: " + dir + "/short"),
          dir + "/short: its token has 3 characters");
  refused(launch("mismatch", tls + "tls_key: " + dir + "/other.key, token_file: " + dir + "/token"),
          "bridge.tls_key " + dir + "/other.key does not go with bridge.tls_certificate " + dir + "/tls.crt");
}

}  // namespace
}  // namespace ddsbot::testing
