#include "commands/keys.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <stdexcept>
#include <vector>

#include "commands/graph.hpp"
#include "commands/security_documents.hpp"
#include "launch/child_process.hpp"
#include "launch/config_handoff.hpp"
#include "launch/graph_check.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/effective_config.hpp"
#include "ddsbot_dds/keystore.hpp"
#include "ddsbot_node/exit_codes.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::launcher {

namespace fs = std::filesystem;

namespace {

// Every grant is in a run's partition only.
const std::vector<std::string> kRunPartitions{"ddsbot-run-*"};

// What one identity may write and read.
struct Topics {
  std::set<std::string> publish, subscribe;
};
using Grants = std::map<std::string, Topics>;

// Least privilege, generated: each service may write and read exactly the
// topics its program declares (its --print-io, as `ddsbot graph` asks), in
// either mode, and its status; the participants that are no service get
// theirs from what their code opens. Launch's additions (--out, --live,
// --ros2) and `ddsbot teleop` are asked as services; so the clock's grant
// has what it reads when a recorder is in the run.
Grants graph_grants(const std::string& config_path) {
  Grants grants;
  const auto both = [&](const std::string& identity, const std::string& topic) {
    grants[identity].publish.insert(topic);
    grants[identity].subscribe.insert(topic);
  };
  for (const std::string& mode : config::enum_names<config::Mode>()) {
    GraphRequest request;
    request.config_path = config_path;
    request.mode = mode;
    request.check_keys = false;  // the keystore is what is being made
    request.live = true;
    request.ros2 = true;
    request.out_dir = "recording";  // asked for its topics, a recorder leaves its folder alone
    PreparedGraph graph;
    try {
      graph = prepare_graph(request);
    } catch (const std::exception& e) {
      std::printf("keys: no %s mode in %s (%s): its services get no grant\n", mode.c_str(),
                  config_path.c_str(), e.what());
      continue;
    }
    for (const auto& [name, program, args] :
         {std::tuple{"teleop", "ddsbot-teleop", std::vector<std::string>{}}}) {
      bool listed = false;
      for (const PreparedService& s : graph.services) listed = listed || s.spec.name == name;
      const std::optional<std::string> path = find_executable(program);
      if (listed || !path) continue;
      config::ServiceSpec spec;
      spec.name = name;
      spec.executable = program;
      spec.args = args;
      graph.services.push_back(PreparedService{spec, *path});
    }
    const ConfigHandoff handoff(graph.config);
    for (const PreparedService& service : graph.services) {
      const ServiceTopics topics = service_topics(service, handoff);
      Topics& own = grants[service.spec.name];
      own.publish.insert(topics.writes.begin(), topics.writes.end());
      own.subscribe.insert(topics.reads.begin(), topics.reads.end());
      // A secured graph sends the recorder and the bridge no batches (graph_batches):
      // nobody is granted the topic the programs declare for an open one.
      for (const char* batches : {topics::kRecorderBatch, topics::kLiveBatch}) {
        own.publish.erase(batches);
        own.subscribe.erase(batches);
      }
      both(service.spec.name, topics::kStatus);  // every service's lifecycle
    }
  }
  // The bridge drives and tunes only when its config says so
  // (bridge.allow_drive, launch --allow-drive): it may, and it checks.
  grants[kBridgeService].publish.insert({topics::kBodyCommand, topics::kParameterChange});
  // The launcher: the monitor's readers; its status (the clock waits for its READY), the resume and --set writers.
  Topics& launcher = grants[kLauncherIdentity];
  launcher.subscribe.insert({topics::kStatus, topics::kTickDigest, topics::kMonitorOdometry,
                             topics::kGroundTruth, topics::kLinkHealth});
  launcher.publish.insert({topics::kStatus, topics::kOdometryResume, topics::kParameterChange});
  // ddsbot set: the newest wheel state's stamp in, the change out.
  grants[kSetIdentity].subscribe.insert(topics::wheel_state(core::Side::left));
  grants[kSetIdentity].publish.insert(topics::kParameterChange);
  return grants;
}

// `openssl ARGS...`; its output in the exception when it fails.
constexpr auto kOpensslTimeout = std::chrono::seconds(60);
void openssl(const std::vector<std::string>& args) {
  const std::optional<std::string> program = find_executable("openssl");
  if (!program) throw std::runtime_error("cannot run openssl (Debian's openssl package)");
  const FinishedProgram run = run_to_end(*program, args, kOpensslTimeout);
  if (run.timed_out || run.exit.failed()) {
    std::string said;
    for (const std::string& line : run.lines) said += "\n  " + line;
    throw std::runtime_error("openssl " + args.front() + " " +
                             (run.timed_out ? "took longer than 60 s" : run.exit.describe()) + said);
  }
}

std::string utc(std::time_t t) {
  char text[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

// S/MIME, as DDS Security reads its documents: signed by the CA, the text in clear.
void sign(const std::string& dir, const std::string& xml_path, const std::string& signed_path) {
  openssl({"smime", "-sign", "-text", "-in", xml_path, "-out", signed_path, "-signer",
           dds::keystore::ca_certificate(dir), "-inkey", dds::keystore::ca_key(dir)});
}

void make_identity(const std::string& dir, const std::string& name, int days, const Topics& topics) {
  const dds::SecurityFiles files = dds::keystore::files_for(dir, name);
  const std::string own = dds::keystore::identity_dir(dir, name);
  fs::create_directories(own);
  const std::string request = own + "/cert.csr";
  openssl({"req", "-new", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
           "-keyout", files.private_key, "-out", request, "-subj", "/CN=" + name});
  openssl({"x509", "-req", "-in", request, "-CA", files.ca_certificate, "-CAkey",
           dds::keystore::ca_key(dir), "-CAserial", dir + "/ca.srl", "-CAcreateserial", "-out",
           files.certificate, "-days", std::to_string(days)});
  fs::remove(request);
  const std::time_t now = std::time(nullptr);
  Grant grant;
  grant.identity = name;
  grant.subject_name = "CN=" + name;
  grant.not_before = utc(now - 60);  // a minute's slack for clocks a little apart
  grant.not_after = utc(now + static_cast<std::time_t>(days) * 86400);
  grant.publish.assign(topics.publish.begin(), topics.publish.end());
  grant.subscribe.assign(topics.subscribe.begin(), topics.subscribe.end());
  grant.partitions = kRunPartitions;
  write_text(own + "/permissions.xml", permissions_xml(grant));
  sign(dir, own + "/permissions.xml", files.permissions);
}


}  // namespace

KeysCommands add_keys_command(CLI::App& app, KeysRequest& request) {
  CLI::App* keys = app.add_subcommand(
      "keys", "DDS Security keystores: `keys init DIR --config FILE`, then dds.security.keys: DIR");
  keys->require_subcommand(1);
  KeysCommands commands;
  commands.init = keys->add_subcommand(
      "init", "make a keystore in DIR: a CA, the governance, and an identity with permissions for "
              "every participant of the config's graph");
  commands.init->add_option("dir", request.dir, "the keystore's folder (made 0700)")->required();
  commands.init->add_option("--config", request.config_path, "the graph config")->required();
  commands.init->add_option("--days", request.days, "validity of the certificates, in days")
      ->check(CLI::Range(1, 36500));
  commands.init->add_flag("--force", request.force, "replace a keystore already in DIR");
  commands.add = keys->add_subcommand("add", "one more identity in the config's keystore");
  commands.add->add_option("name", request.name, "the identity: a service's name")->required();
  commands.add->add_option("--config", request.config_path,
                           "the graph config (its dds.security.keys is the keystore)")
      ->required();
  commands.add->add_option("--dir", request.dir, "the keystore, instead of dds.security.keys");
  commands.add->add_option("--days", request.days, "validity, in days")->check(CLI::Range(1, 36500));
  return commands;
}

int run_keys_init(const KeysRequest& request) {
  const std::string& dir = request.dir;
  if (fs::exists(dds::keystore::ca_certificate(dir)) && !request.force) {
    std::fprintf(stderr, "error: %s holds a keystore already (--force replaces it)\n", dir.c_str());
    return kExitConfigError;
  }
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  openssl({"req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
           "-keyout", dds::keystore::ca_key(dir), "-out", dds::keystore::ca_certificate(dir),
           "-days", std::to_string(request.days), "-subj", "/CN=ddsbot CA"});
  write_text(dir + "/governance.xml", governance_xml());
  sign(dir, dir + "/governance.xml", dds::keystore::governance(dir));
  const Grants grants = graph_grants(request.config_path);
  for (const auto& [name, topics] : grants) {
    make_identity(dir, name, request.days, topics);
    std::printf("identity %s: writes %zu topics, reads %zu\n", name.c_str(), topics.publish.size(),
                topics.subscribe.size());
  }
  std::printf("keystore %s: a CA, the governance and %zu identities, valid %d days; "
              "set dds.security.keys: %s\n",
              dir.c_str(), grants.size(), request.days, dir.c_str());
  return 0;
}

int run_keys_add(const KeysRequest& request) {
  const config::Config config = config::load_effective_config(request.config_path, std::nullopt, std::nullopt);
  const std::string dir = request.dir.empty() ? config.dds.security.keys : request.dir;
  if (dir.empty()) {
    std::fprintf(stderr, "error: %s sets no dds.security.keys (or give --dir)\n",
                 request.config_path.c_str());
    return kExitConfigError;
  }
  if (!fs::exists(dds::keystore::ca_key(dir))) {
    std::fprintf(stderr, "error: %s is no keystore (no %s): ddsbot keys init first\n", dir.c_str(),
                 dds::keystore::ca_key(dir).c_str());
    return kExitConfigError;
  }
  // A service of the graph gets its grants; any other name reads every
  // topic and writes only its status (a tool that watches).
  const Grants grants = graph_grants(request.config_path);
  const auto found = grants.find(request.name);
  Topics topics;
  if (found != grants.end()) {
    topics = found->second;
  } else {
    topics.subscribe = {"ddsbot/*"};
    topics.publish = {topics::kStatus};
  }
  make_identity(dir, request.name, request.days, topics);
  std::printf("identity %s in %s: writes %zu topics, reads %zu\n", request.name.c_str(), dir.c_str(),
              topics.publish.size(), topics.subscribe.size());
  return 0;
}

}  // namespace ddsbot::launcher
