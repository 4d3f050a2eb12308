#include "commands/replay.hpp"

#include <algorithm>
#include <set>

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "commands/graph.hpp"
#include "ddsbot_config/config.hpp"
#include "ddsbot_core/text.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_mcap/reader.hpp"
#include "ddsbot_node/exit_codes.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_node/recorded_topics.hpp"
#include "replay_node.hpp"

namespace ddsbot::launcher {

namespace fs = std::filesystem;

namespace {

// What a replay needs of the recording, in one pass without decoding a
// sample: the run's effective config, and its length (the newest
// wheel-state stamp).
class Span final : public mcap::Visitor {
 public:
  void on_channel(const mcap::Channel& c) override {
    if (c.topic == topics::wheel_state(core::Side::left)) channel_ = c.id;
  }
  void on_message(const mcap::Message& m) override {
    if (channel_ && m.channel_id == *channel_) last_ns = std::max(last_ns, m.publish_time_ns);
  }
  void on_metadata(const mcap::Metadata& m) override {
    if (m.name != topics::kConfigMetadata) return;
    if (const auto it = m.entries.find("yaml"); it != m.entries.end()) config_yaml = it->second;
  }
  std::uint64_t last_ns = 0;
  std::string config_yaml;

 private:
  std::optional<std::uint16_t> channel_;
};


// Lockstep: what answers a replayed tick. The per-tick topics the replayed
// services write (asked of their programs, as `ddsbot graph` does), but
// not the replayed ones.
std::vector<std::string> answer_topics(const std::string& graph_path,
                                       const std::vector<std::string>& replayed) {
  const std::set<std::string> per_tick_types{
      "ddsbot::msg::WheelState",    "ddsbot::msg::WheelCommand",      "ddsbot::msg::WheelSetpoint",
      "ddsbot::msg::BodyCommand",   "ddsbot::msg::OdometryEstimate", "ddsbot::msg::Pose2D"};
  std::set<std::string> per_tick;
  for (const topics::RecordedTopic& t : topics::recorded_topics()) {
    if (per_tick_types.count(t.type_name)) per_tick.insert(t.topic);
  }
  GraphRequest request;
  request.config_path = graph_path;
  const PreparedGraph graph = prepare_graph(request);
  const ConfigHandoff handoff(graph.config);
  std::set<std::string> answers;
  for (const PreparedService& service : graph.services) {
    if (service.spec.executable == "ddsbot-replay") continue;
    for (const std::string& topic : service_topics(service, handoff).writes) {
      const bool is_replayed = std::find(replayed.begin(), replayed.end(), topic) != replayed.end();
      if (per_tick.count(topic) && !is_replayed) answers.insert(topic);
    }
  }
  return {answers.begin(), answers.end()};
}

}  // namespace

CLI::App* add_replay_command(CLI::App& app, ReplayRequest& request) {
  CLI::App* command = app.add_subcommand(
      "replay", "run services again on a recording's wheel states and commands, without the robot");
  command->add_option("file", request.input, "a recording.mcap")->required()->check(CLI::ExistingFile);
  command->add_option("--services", request.services,
                      "the recorded run's services to run on the replay (default: odometry)")
      ->delimiter(',');
  command->add_option("--topics", request.topics,
                      "the recorded topics to publish (default: the wheel states and commands); "
                      "the clock's tick digests always, for the run's summary")
      ->delimiter(',');
  CLI::Option* rate = command->add_option("--rate", request.rate, "times real time")
                          ->capture_default_str()
                          ->check(CLI::Range(0.01, 1000.0));
  command->add_flag("--lockstep", request.lockstep,
                    "one recorded tick at a time, the next once the services have answered it "
                    "(as fast as they go, and never faster)")
      ->excludes(rate);
  command->add_option("--odometry-method", request.odometry_method,
                      "the replayed odometry's integration (exact or euler; default: the "
                      "recorded run's), to compare the two on the same wheel motion")
      ->check(CLI::IsMember(config::enum_names<core::IntegrationMethod>()));
  command->add_option("--domain", request.launch.graph.domain_id, "DDS domain")
      ->check(CLI::Range(0, config::kMaxDomainId));
  command->add_option("--trace-dir", request.launch.graph.trace_dir, "every service writes a CSV trace here");
  command->add_option("--out", request.launch.graph.out_dir, "record the replayed run here");
  command->add_option("--summary-json", request.launch.summary_json, "the run's summary for programs");
  command->footer(
      "The graph is the recorded run's own config (robot, gains, every setting) from the "
      "recording's metadata, in simulated mode, its services replaced by ddsbot-replay as the "
      "clock and the ones named; odometry reads the wheel states (odometry.input: "
      "wheel-states). Its trace then equals the recorded run's, bit for bit. With --lockstep "
      "the replayer publishes one recorded tick, waits until every per-tick topic the "
      "services write has a sample of that tick, then the next: as fast as the services "
      "go, none ever behind.\n\n"
      "Example: ddsbot replay runs/step/recording.mcap --trace-dir runs/replayed");
  return command;
}

int run_replay(ReplayRequest request) {
  Span span;
  try {
    mcap::read_file(request.input, span, mcap::ReadOptions{true});
    if (span.config_yaml.empty()) {
      throw mcap::FormatError(request.input, 0, "not a ddsbot recording (no ddsbot.config metadata)");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  }
  YAML::Node config = YAML::Load(span.config_yaml);
  YAML::Node services(YAML::NodeType::Sequence);
  YAML::Node replay;
  replay["name"] = "replay";
  replay["executable"] = "ddsbot-replay";
  replay["clock"] = true;
  YAML::Node args(YAML::NodeType::Sequence);
  for (const std::string& a : {std::string("--file"), fs::absolute(request.input).string(),
                               std::string("--rate"), std::to_string(request.rate)}) {
    args.push_back(a);
  }
  if (request.topics.empty()) request.topics = replay::default_topics();
  // The launcher's summary reads the clock's tick digests.
  if (std::find(request.topics.begin(), request.topics.end(), topics::kTickDigest) ==
      request.topics.end()) {
    request.topics.push_back(topics::kTickDigest);
  }
  args.push_back("--topics");
  args.push_back(core::join(request.topics, ","));
  replay["args"] = args;
  services.push_back(replay);
  for (const std::string& name : request.services) {
    bool found = false;
    for (const YAML::Node& s : config["services"]) {
      if (s["name"] && s["name"].as<std::string>() == name) {
        YAML::Node copy = YAML::Clone(s);
        copy.remove("clock");
        copy.remove("host");
        services.push_back(copy);
        found = true;
      }
    }
    if (!found) {
      std::fprintf(stderr, "error: --services: the recorded run has no service %s\n", name.c_str());
      return kExitConfigError;
    }
  }
  config["services"] = services;
  config["mode"] = "simulated";
  config["odometry"]["input"] = "wheel-states";
  if (!request.odometry_method.empty()) config["odometry"]["method"] = request.odometry_method;
  config["run"]["duration_s"] = static_cast<double>(span.last_ns) * 1e-9;
  config["run"].remove("trace_dir");  // the replay's own, from --trace-dir
  const fs::path work = fs::temp_directory_path() / ("ddsbot-replay-" + std::to_string(getpid()));
  fs::create_directories(work);
  const fs::path graph = work / "replay.yaml";
  {
    std::ofstream out(graph);
    out << "# ddsbot replay of " << request.input << "\n" << config << "\n";
  }
  request.launch.graph.config_path = graph.string();
  int code = 0;
  try {
    if (request.lockstep) {
      const std::vector<std::string> answers = answer_topics(graph.string(), request.topics);
      if (answers.empty()) {
        std::fprintf(stderr, "error: --lockstep: the services %s write no per-tick topic to await\n",
                     core::join(request.services).c_str());
        fs::remove_all(work);
        return kExitConfigError;
      }
      YAML::Node replay_args = config["services"][0]["args"];
      replay_args.push_back("--lockstep");
      replay_args.push_back("--answers");
      replay_args.push_back(core::join(answers, ","));
      std::ofstream out(graph);
      out << "# ddsbot replay --lockstep of " << request.input << "\n" << config << "\n";
    }
    code = run_launch(request.launch);
  } catch (...) {
    fs::remove_all(work);
    throw;
  }
  fs::remove_all(work);
  return code;
}

}  // namespace ddsbot::launcher
