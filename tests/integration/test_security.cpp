// DDS Security (dds.security.keys): a keystore made by `ddsbot keys init`,
// checked by Debian's `openssl` program (which shares nothing with ddsbot's
// own checks); the secure graph gives the traces of the graph without it; a
// participant without keys sees nothing of it; a bad keystore is refused at
// start, naming the file and why, exit 2.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace fs = std::filesystem;

LaunchResult keys_init(const std::string& keys, const std::string& config) {
  return run_program({bin_path("ddsbot"), "keys", "init", keys, "--config", config},
                     std::chrono::seconds(120));
}

// `openssl ARGS...`: its exit status and output.
LaunchResult openssl(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/usr/bin/openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, std::chrono::seconds(30));
}

// Re-dates the certificate at `path` to have expired a day ago (valid from
// two days to one day back) and signs it again with the keystore's CA, as a
// certificate left to run out would be. OpenSSL 3.0's `openssl x509` cannot
// set past dates; its library can.
void expire_certificate(const std::string& keys, const std::string& path) {
  const auto read_pem = [](const std::string& file, auto reader) {
    FILE* f = std::fopen(file.c_str(), "r");
    EXPECT_NE(f, nullptr) << file;
    auto* object = f == nullptr ? nullptr : reader(f, nullptr, nullptr, nullptr);
    if (f != nullptr) std::fclose(f);
    return object;
  };
  X509* cert = read_pem(path, PEM_read_X509);
  EVP_PKEY* ca_key = read_pem(keys + "/ca_key.pem", PEM_read_PrivateKey);
  ASSERT_TRUE(cert != nullptr && ca_key != nullptr);
  X509_gmtime_adj(X509_getm_notBefore(cert), -2L * 24 * 3600);
  X509_gmtime_adj(X509_getm_notAfter(cert), -1L * 24 * 3600);
  ASSERT_GT(X509_sign(cert, ca_key, EVP_sha256()), 0);
  FILE* out = std::fopen(path.c_str(), "w");
  ASSERT_NE(out, nullptr);
  PEM_write_X509(out, cert);
  std::fclose(out);
  X509_free(cert);
  EVP_PKEY_free(ca_key);
}

// The default graph with the keystore `keys` on (or off, keys ""), over
// `transport` (the default's, if "").
std::string secure_graph(const std::string& dir, const std::string& name, const std::string& keys,
                         const std::string& sections = "", const std::string& transport = "") {
  std::string dds;
  if (!transport.empty()) dds += "transport: " + transport;
  if (!keys.empty()) dds += (dds.empty() ? "" : ", ") + std::string("security: { keys: ") + keys + " }";
  const std::string path = dir + "/" + name + ".yaml";
  write_file(path, graph_config((dds.empty() ? "" : "dds: { " + dds + " }\n") + sections +
                                default_services("never", 0.2)));
  return path;
}

TEST(Security, KeysInitMakesAKeystoreOpensslVerifies) {
  const std::string dir = make_test_dir("security_keys");
  const std::string keys = dir + "/keys";
  const LaunchResult init = keys_init(keys, secure_graph(dir, "graph", keys));
  ASSERT_EQ(init.exit_code, 0) << init.text();
  EXPECT_EQ(fs::status(keys).permissions() & fs::perms::all, fs::perms::owner_all);
  for (const char* identity : {"launcher", "plant", "controller_left", "controller_right",
                               "odometry", "scenario", "recorder", "bridge", "ros2"}) {
    const std::string own = keys + "/identities/" + identity;
    const LaunchResult chain = openssl({"verify", "-CAfile", keys + "/ca.pem", own + "/cert.pem"});
    EXPECT_EQ(chain.exit_code, 0) << identity << ": " << chain.text();
    const LaunchResult subject =
        openssl({"x509", "-in", own + "/cert.pem", "-noout", "-subject", "-nameopt", "RFC2253"});
    EXPECT_EQ(subject.text(), std::string("subject=CN=") + identity + "\n");
    // ECDSA on P-256.
    const LaunchResult key = openssl({"pkey", "-in", own + "/key.pem", "-noout", "-text"});
    EXPECT_NE(key.text().find("NIST CURVE: P-256"), std::string::npos) << key.text();
    const LaunchResult signature =
        openssl({"smime", "-verify", "-in", own + "/permissions.p7s", "-CAfile", keys + "/ca.pem",
                 "-out", "/dev/null"});
    EXPECT_EQ(signature.exit_code, 0) << identity << ": " << signature.text();
  }
  // Least privilege: a wheel's controller may write that wheel's command
  // (and its status), not the other's; teleop may write the body command only.
  const std::string left = read_file(keys + "/identities/controller_left/permissions.xml");
  const std::string publish = left.substr(left.find("<publish>"), left.find("</publish>") - left.find("<publish>"));
  EXPECT_NE(publish.find("<topic>ddsbot/wheel/left/command</topic>"), std::string::npos) << left;
  EXPECT_NE(publish.find("<topic>ddsbot/status</topic>"), std::string::npos) << left;
  EXPECT_EQ(publish.find("right"), std::string::npos) << left;
  EXPECT_EQ(std::count(publish.begin(), publish.end(), '\n'), 8) << publish;  // those two only
  const std::string teleop = read_file(keys + "/identities/teleop/permissions.xml");
  EXPECT_NE(teleop.find("<topic>ddsbot/body/command</topic>"), std::string::npos) << teleop;
  EXPECT_EQ(teleop.find("wheel/left/command"), std::string::npos) << teleop;
  EXPECT_EQ(teleop.find("wheel/right/command"), std::string::npos) << teleop;
  const LaunchResult governance = openssl(
      {"smime", "-verify", "-in", keys + "/governance.p7s", "-CAfile", keys + "/ca.pem", "-out",
       "/dev/null"});
  EXPECT_EQ(governance.exit_code, 0) << governance.text();
  // A keystore is not replaced unasked.
  EXPECT_EQ(keys_init(keys, dir + "/graph.yaml").exit_code, 2);
}

// Over UDP and over shared memory (automatic): Fast DDS protects the RTPS
// messages whatever carries them, so the secure graph gives the traces of
// the plain graph over UDP. (shm with security is refused by the config:
// test_config_loader.)
class SecureGraphOver : public ::testing::TestWithParam<const char*> {};

TEST_P(SecureGraphOver, GivesTheTracesOfThePlainGraph) {
  const std::string transport = GetParam();
  const int domain = transport == "udp" ? 170 : 190;
  const std::string dir = make_test_dir("security_traces_" + transport);
  const std::string keys = dir + "/keys";
  const std::string secure = secure_graph(dir, "secure", keys, "", transport);
  ASSERT_EQ(keys_init(keys, secure).exit_code, 0);
  const LaunchResult run =
      run_launch(secure, domain, {"--trace-dir", dir + "/secure"}, std::chrono::seconds(120));
  ASSERT_EQ(run.verdict(), "complete") << run.text();
  const LaunchResult plain = run_launch(secure_graph(dir, "plain", "", "", "udp"), domain,
                                        {"--trace-dir", dir + "/plain"}, std::chrono::seconds(120));
  ASSERT_EQ(plain.verdict(), "complete") << plain.text();
  for (const char* trace : {"plant.csv", "controller_left.csv", "controller_right.csv", "odometry.csv"}) {
    const std::string with_security = read_file(dir + "/secure/" + trace);
    EXPECT_GT(with_security.size(), 10000u) << trace;
    EXPECT_EQ(with_security, read_file(dir + "/plain/" + trace)) << trace;
  }
}

INSTANTIATE_TEST_SUITE_P(Security, SecureGraphOver, ::testing::Values("udp", "automatic"));

// A participant with no keys, on the graph's domain and partition, with the
// profile that lets an outside tool read a graph without security
// (config/fastdds_client.xml; OutsideClient tests read one so): it matches
// no writer, so not one wheel state reaches it.
TEST(Security, AParticipantWithoutKeysReceivesNothingOfTheGraph) {
  const std::string dir = make_test_dir("security_stranger");
  const std::string keys = dir + "/keys";
  ASSERT_EQ(keys_init(keys, secure_graph(dir, "secure", keys,
                                         "plant: { clock: realtime }\nrun: { duration_s: 0 }\n"))
                .exit_code,
            0);
  LaunchResult stranger;
  std::thread client;
  std::string partition;
  const LaunchResult run = run_launch(
      dir + "/secure.yaml", 171, {}, std::chrono::seconds(120),
      [&](const std::string& line, pid_t launcher, const std::map<std::string, std::vector<pid_t>>&) {
        static const std::string partition_mark = "partition ";
        const std::size_t at = line.find(partition_mark);
        if (partition.empty() && at != std::string::npos && line.find("[launch] run ") == 0) {
          partition = line.substr(at + partition_mark.size());
        }
        // Once the graph steps (1 s of it): the client waits 4 s for a sample.
        if (client.joinable() || partition.empty() || line.find("[plant] t=1.0 s") != 0) return;
        client = std::thread([&, launcher] {
          setenv("FASTRTPS_DEFAULT_PROFILES_FILE", source_path("config/fastdds_client.xml").c_str(), 1);
          stranger = run_program({bin_path("ddsbot-outside-client"), "--domain", "171",
                                  "--partition", partition, "--count", "1", "--timeout-s", "4"},
                                 std::chrono::seconds(60));
          kill(launcher, SIGINT);
        });
      });
  if (client.joinable()) client.join();
  unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  // Stopped by the test once the client ended: the graph ran throughout
  // the client's wait, which began after its first simulated second.
  EXPECT_EQ(run.verdict(), "stopped") << run.text();
  EXPECT_GT(run.summary["sim_s"].get<double>(), 1.0) << run.summary.dump();
  // Exit 1: no sample within its timeout.
  EXPECT_EQ(stranger.exit_code, 1) << stranger.text();
}

// Without security, the stranger of the issue: it reads every wheel state
// (partition "*") and answers each with its own +6 V (writer partition
// "ddsbot-run-*", so every run). The plant admits wheel commands only from
// the graph's own controller of that wheel: the run fails, naming the
// writer, and the plant's trace up to then is the trace of a run without the
// stranger (lockstep: the same rows, byte for byte). Had one 6 V command been
// applied, the left wheel's voltage and speed would differ from then on.
TEST(Security, WithoutSecurityAForeignCommandWriterFailsTheRunAndIsNeverApplied) {
  const std::string dir = make_test_dir("security_foreign_writer");
  const std::string config = secure_graph(dir, "plain", "", "run: { duration_s: 60 }\n");
  LaunchResult stranger;
  std::thread client;
  const LaunchResult run = run_launch(
      config, 174, {"--trace-dir", dir + "/stranger"}, std::chrono::seconds(120),
      [&](const std::string& line, pid_t, const std::map<std::string, std::vector<pid_t>>&) {
        if (client.joinable() || line.find("[launch] all services ready") == std::string::npos) return;
        client = std::thread([&] {
          setenv("FASTRTPS_DEFAULT_PROFILES_FILE", source_path("config/fastdds_client.xml").c_str(), 1);
          stranger = run_program({bin_path("ddsbot-outside-client"), "--domain", "174",
                                  "--partition", "*", "--writer-partition", "ddsbot-run-*",
                                  "--drive", "6", "--count", "100000", "--timeout-s", "5"},
                                 std::chrono::seconds(60));
        });
      });
  if (client.joinable()) client.join();
  unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  EXPECT_EQ(run.exit_code, 1) << run.text();
  EXPECT_TRUE(run.has_problem("is not the graph's own writer of it")) << run.text();
  EXPECT_TRUE(run.has_problem("ddsbot/wheel/left/command")) << run.text();
  // It got a wheel state before it made its writer (ddsbot-outside-client
  // --drive), so it was answering the graph when the plant caught it.
  EXPECT_TRUE(stranger.has_line("seq=")) << stranger.text();
  const LaunchResult plain = run_launch(config, 174, {"--trace-dir", dir + "/plain"},
                                        std::chrono::seconds(120));
  ASSERT_EQ(plain.verdict(), "complete") << plain.text();
  const std::string failed = read_file(dir + "/stranger/plant.csv");
  const std::string whole = read_file(dir + "/plain/plant.csv");
  // The header and at least one tick. How many more depends on how soon the
  // stranger matched, which a loaded machine decides (it once caught tick 1).
  ASSERT_GT(std::count(failed.begin(), failed.end(), '\n'), 1) << "the plant stepped";
  EXPECT_LT(failed.size(), whole.size());
  // The first row that differs, if any (not the whole trace in a message).
  const auto [at, _] = std::mismatch(failed.begin(), failed.end(), whole.begin());
  const std::size_t row_start = failed.rfind('\n', static_cast<std::size_t>(at - failed.begin())) + 1;
  EXPECT_TRUE(at == failed.end()) << "first differing row: "
                                  << failed.substr(row_start, failed.find('\n', row_start) - row_start);
}

// teleop's identity may write the body command and nothing else: a wheel
// controller started under it (as a stranger holding teleop's keys would)
// is refused its endpoints by access control and ends; a participant with
// no keys writes +6 V commands blindly all the while. The plant applies
// nothing of either: the run's traces are those of a run without them.
TEST(Security, AnAuthenticatedParticipantWithoutTheGrantCannotCommandTheWheels) {
  const std::string dir = make_test_dir("security_grant");
  const std::string keys = dir + "/keys";
  const std::string sections = "run: { duration_s: 40 }\n";
  ASSERT_EQ(keys_init(keys, secure_graph(dir, "secure", keys, sections)).exit_code, 0);
  LaunchResult impostor, stranger;
  std::thread thread, stranger_thread;
  std::string run_id;
  const LaunchResult run = run_launch(
      dir + "/secure.yaml", 173, {"--trace-dir", dir + "/secure"}, std::chrono::seconds(120),
      [&](const std::string& line, pid_t, const std::map<std::string, std::vector<pid_t>>&) {
        static const std::string mark = "[launch] run ";
        if (run_id.empty() && line.rfind(mark, 0) == 0) {
          run_id = line.substr(mark.size(), line.find(':') - mark.size());
        }
        if (thread.joinable() || line.find("[launch] all services ready") == std::string::npos) return;
        thread = std::thread([&] {
          impostor = run_program({bin_path("ddsbot-wheel-controller"), "--config",
                                  dir + "/secure.yaml", "--domain", "173", "--name", "teleop",
                                  "--wheel", "left", "--run-id", run_id},
                                 std::chrono::seconds(60));
        });
        // And a participant without keys that writes +6 V every 10 ms
        // into every run, reading nothing.
        // Its profile in its own environment only (not setenv: the
        // impostor starts from another thread at the same time).
        stranger_thread = std::thread([&] {
          stranger = run_program({"/usr/bin/env",
                                  "FASTRTPS_DEFAULT_PROFILES_FILE=" + source_path("config/fastdds_client.xml"),
                                  bin_path("ddsbot-outside-client"), "--domain", "173", "--partition",
                                  "*", "--writer-partition", "ddsbot-run-*", "--drive", "6",
                                  "--blind-every-ms", "10", "--count", "1", "--timeout-s", "3"},
                                 std::chrono::seconds(60));
        });
      });
  if (thread.joinable()) thread.join();
  if (stranger_thread.joinable()) stranger_thread.join();
  ASSERT_EQ(run.verdict(), "complete") << run.text();
  ASSERT_FALSE(run_id.empty()) << run.text();
  // The stranger saw nothing of the graph (exit 1: no state within 3 s).
  EXPECT_EQ(stranger.exit_code, 1) << stranger.text();
  // Exit 3, a runtime failure: its config and keys passed their checks
  // (exit 2 would be those), and DDS refused it its endpoints.
  EXPECT_EQ(impostor.exit_code, 3) << impostor.text();
  EXPECT_FALSE(impostor.timed_out);
  const LaunchResult plain = run_launch(secure_graph(dir, "plain", "", sections), 173,
                                        {"--trace-dir", dir + "/plain"}, std::chrono::seconds(120));
  ASSERT_EQ(plain.verdict(), "complete") << plain.text();
  for (const char* trace : {"plant.csv", "controller_left.csv", "odometry.csv"}) {
    EXPECT_EQ(read_file(dir + "/secure/" + trace), read_file(dir + "/plain/" + trace)) << trace;
  }
}

// `ddsbot check` holds each service's grant against what its program
// declares. The keystore was made for a graph whose "odometry" was a second
// scenario; the graph checked has the real odometry under that name: its
// identity is valid and signed, but may not write ddsbot/odometry.
TEST(Security, CheckNamesWhatAServicesPermissionsDoNotCover) {
  const std::string dir = make_test_dir("security_coverage");
  const std::string keys = dir + "/keys";
  const std::string made = secure_graph(dir, "made", keys);
  ASSERT_EQ(keys_init(keys, made).exit_code, 0);
  const LaunchResult same = run_program({bin_path("ddsbot"), "check", made}, std::chrono::seconds(60));
  EXPECT_EQ(same.exit_code, 0) << same.text();
  std::string other = read_file(made);
  const std::string odometry = "{ name: odometry, executable: ddsbot-odometry }";
  ASSERT_NE(other.find(odometry), std::string::npos);
  other.replace(other.find(odometry), odometry.size(), "{ name: odometry, executable: ddsbot-scenario }");
  const std::string mismatched = dir + "/mismatched.yaml";
  write_file(mismatched, other);
  ASSERT_EQ(keys_init(keys + "2", mismatched).exit_code, 0);
  // The real graph, with the grants made for the other one.
  std::string real = read_file(made);
  real.replace(real.find(keys), keys.size(), keys + "2");
  const std::string checked = dir + "/checked.yaml";
  write_file(checked, real);
  const LaunchResult check = run_program({bin_path("ddsbot"), "check", checked}, std::chrono::seconds(60));
  EXPECT_EQ(check.exit_code, 2) << check.text();
  EXPECT_TRUE(check.has_line(keys + "2/identities/odometry/permissions.p7s:0:0: dds.security.keys: "
                             "identity 'odometry' is not granted what ddsbot-odometry declares: "
                             "write ddsbot/odometry"))
      << check.text();
  // The other services' grants cover them: only odometry is named.
  EXPECT_FALSE(check.has_line("identity 'plant'")) << check.text();
}

// Each refused at start, nothing started, exit 2, the message naming the
// file and why.
TEST(Security, ABadKeystoreIsRefusedAtStartNamingTheFileAndWhy) {
  const std::string dir = make_test_dir("security_refused");
  const std::string keys = dir + "/keys", other = dir + "/other";
  const std::string graph = secure_graph(dir, "secure", keys);
  ASSERT_EQ(keys_init(keys, graph).exit_code, 0);
  ASSERT_EQ(keys_init(other, graph).exit_code, 0);
  const std::string plant = keys + "/identities/plant";
  const auto refused = [&](const std::string& what, const std::string& file, const std::string& why) {
    const LaunchResult run = run_launch(graph, 172, {}, std::chrono::seconds(60));
    EXPECT_EQ(run.exit_code, 2) << what << ": " << run.text();
    EXPECT_TRUE(run.pids.empty()) << what << ": nothing starts";
    EXPECT_TRUE(run.has_line(file)) << what << ": " << run.text();
    EXPECT_TRUE(run.has_line(why)) << what << ": " << run.text();
  };
  // A certificate (and its key) from another keystore's CA.
  fs::copy_file(plant + "/cert.pem", dir + "/cert.pem");
  fs::copy_file(plant + "/key.pem", dir + "/key.pem");
  fs::copy_file(other + "/identities/plant/cert.pem", plant + "/cert.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(other + "/identities/plant/key.pem", plant + "/key.pem", fs::copy_options::overwrite_existing);
  refused("another CA", plant + "/cert.pem", "certificate signature failure");
  // Its own certificate with another identity's key.
  fs::copy_file(dir + "/cert.pem", plant + "/cert.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(keys + "/identities/odometry/key.pem", plant + "/key.pem", fs::copy_options::overwrite_existing);
  refused("a key not the certificate's", plant + "/key.pem", "not the key of");
  fs::copy_file(dir + "/key.pem", plant + "/key.pem", fs::copy_options::overwrite_existing);
  // Its own certificate, run out yesterday (signed by the right CA).
  expire_certificate(keys, plant + "/cert.pem");
  refused("expired", plant + "/cert.pem", "certificate has expired");
  fs::copy_file(dir + "/cert.pem", plant + "/cert.pem", fs::copy_options::overwrite_existing);
  // The permissions edited after signing: every topic for the plant.
  std::string permissions = read_file(plant + "/permissions.p7s");
  const std::string granted = "<topic>ddsbot/status</topic>";
  const std::size_t at = permissions.find(granted);
  ASSERT_NE(at, std::string::npos);
  permissions.replace(at, granted.size(), "<topic>*</topic>");
  write_file(plant + "/permissions.p7s", permissions);
  refused("permissions edited", plant + "/permissions.p7s", "does not verify against the keystore's CA");
  // An identity missing altogether.
  fs::remove_all(plant);
  refused("no identity", plant, "ddsbot keys add plant");
}

}  // namespace
}  // namespace ddsbot::testing
