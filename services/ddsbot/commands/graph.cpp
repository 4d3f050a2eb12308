#include "commands/graph.hpp"


#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "commands/launch.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_core/text.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "launch/child_process.hpp"
#include "launch/config_handoff.hpp"

namespace ddsbot::launcher {

namespace {

// A program asked for its topics builds one node and exits; one that takes
// longer is stuck, and is named rather than waited for.
constexpr int kAnswerTimeoutS = 30;

}  // namespace

ServiceTopics service_topics(const PreparedService& service, const ConfigHandoff& handoff) {
  std::vector<std::string> args{"--config", handoff.path(), "--name", service.spec.name};
  args.insert(args.end(), service.spec.args.begin(), service.spec.args.end());
  args.push_back("--print-io");
  const FinishedProgram child = run_to_end(service.executable, args,
                                           std::chrono::seconds(kAnswerTimeoutS), handoff.fd());
  if (child.timed_out) {
    throw std::runtime_error(service.spec.name + " (" + service.executable +
                             ") did not say its topics within " + std::to_string(kAnswerTimeoutS) +
                             " s");
  }
  const std::vector<std::string>& lines = child.lines;
  std::string answer;
  for (const std::string& line : lines) {
    if (line.rfind("{\"service\"", 0) == 0) answer = line;
  }
  if (child.exit.failed() || answer.empty()) {
    std::string said;
    for (const std::string& line : lines) said += "\n  " + line;
    throw std::runtime_error(service.spec.name + " (" + service.executable + " --print-io) " +
                             child.exit.describe() + " without saying its topics" + said);
  }
  const nlohmann::json json = nlohmann::json::parse(answer);
  return ServiceTopics{service.spec.name, service.spec.executable, service.spec.clock,
                       json.at("reads").get<std::vector<std::string>>(),
                       json.at("writes").get<std::vector<std::string>>()};
}

namespace {

struct TopicEnds {
  std::vector<std::string> writers;
  std::vector<std::string> readers;
};

// Topic name -> who writes and reads it; std::map keeps them sorted, so that
// the renderings are the same on every run.
std::map<std::string, TopicEnds> by_topic(const std::vector<ServiceTopics>& services) {
  std::map<std::string, TopicEnds> topics;
  for (const ServiceTopics& s : services) {
    for (const std::string& t : s.writes) topics[t].writers.push_back(s.service);
    for (const std::string& t : s.reads) topics[t].readers.push_back(s.service);
  }
  return topics;
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

}  // namespace

CLI::App* add_graph_command(CLI::App& app, GraphCommandRequest& request) {
  CLI::App* command = app.add_subcommand(
      "graph", "show which service reads and writes which topic (text, Graphviz or JSON)");
  command->footer(
      "Asks each service of the config's mode for its topics (its program, run with "
      "--print-io, builds its node without DDS or hardware and says them), then prints who "
      "writes and reads each topic. A topic read but written by no one in this mode is "
      "marked. `--dot | dot -Tsvg > graph.svg` draws it. Every service also writes "
      "its lifecycle status on ddsbot/status, which is left out.");
  add_graph_options(*command, request.graph);
  CLI::Option* format =
      command->add_option("--format", request.format,
                          "text: per topic its writers and readers; dot: Graphviz; json");
  format->transform(CLI::CheckedTransformer(
          std::map<std::string, GraphFormat>{
              {"text", GraphFormat::text}, {"dot", GraphFormat::dot}, {"json", GraphFormat::json}},
          CLI::ignore_case));
  command->add_flag("--dot", request.dot, "the same as --format dot")->excludes(format);
  command->add_flag("--with-recorder", request.with_recorder,
                    "include the recorder that `ddsbot launch --out` adds");
  return command;
}

int run_graph(const GraphCommandRequest& request) {
  PreparedGraph graph = prepare_graph(request.graph);
  if (request.with_recorder) {
    const std::optional<std::string> path = find_executable(kRecorderProgram);
    if (!path) throw std::runtime_error(std::string(kRecorderProgram) + " not found");
    config::ServiceSpec recorder;
    recorder.name = kRecorderService;
    recorder.executable = kRecorderProgram;
    // Never written: a recorder asked for its topics leaves its folder alone.
    recorder.args = {"--out", "recording"};
    graph.config.services.push_back(recorder);  // so that it knows itself part of the graph
    graph.services.push_back(PreparedService{recorder, *path});
  }
  const ConfigHandoff handoff(graph.config);
  std::vector<ServiceTopics> services;
  for (const PreparedService& service : graph.services) services.push_back(service_topics(service, handoff));
  std::string out;
  switch (request.dot ? GraphFormat::dot : request.format) {
    case GraphFormat::text:
      out = graph_text(services);
      break;
    case GraphFormat::dot:
      out = graph_dot(services,
                      std::filesystem::path(request.graph.config_path).filename().string() +
                          ", mode " + config::to_string(graph.config.mode));
      break;
    case GraphFormat::json:
      out = graph_json(services);
      break;
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}

std::string graph_text(const std::vector<ServiceTopics>& services) {
  std::string out;
  for (const auto& [topic, ends] : by_topic(services)) {
    out += topic + "\n";
    out += "  written by " + (ends.writers.empty() ? std::string("no one in this mode")
                                                   : join(ends.writers)) + "\n";
    out += "  read by    " + (ends.readers.empty() ? std::string("no one") : join(ends.readers)) +
           "\n";
  }
  return out;
}

std::string graph_dot(const std::vector<ServiceTopics>& services, const std::string& title) {
  std::string out = "// ddsbot graph --dot: processes (boxes) and topics (ellipses)\n";
  out += "digraph ddsbot {\n";
  out += "  rankdir=LR;\n  label=" + quoted(title) + ";\n  labelloc=t;\n";
  out += "  node [fontname=\"Helvetica\", fontsize=11];\n";
  for (const ServiceTopics& s : services) {
    // The clock's box is doubled: its ticks pace the graph.
    out += "  " + quoted(s.service) + " [shape=box, style=filled, fillcolor=\"#dde8f5\"" +
           (s.clock ? ", peripheries=2" : "") + ", label=" +
           quoted(s.service + "\\n" + s.executable + (s.clock ? "\\n(clock)" : "")) + "];\n";
  }
  for (const auto& [topic, ends] : by_topic(services)) {
    out += "  " + quoted(topic) + " [shape=ellipse" +
           (ends.writers.empty() ? ", style=dashed" : "") + "];\n";
    for (const std::string& w : ends.writers) out += "  " + quoted(w) + " -> " + quoted(topic) + ";\n";
    for (const std::string& r : ends.readers) out += "  " + quoted(topic) + " -> " + quoted(r) + ";\n";
  }
  out += "}\n";
  return out;
}

std::string graph_json(const std::vector<ServiceTopics>& services) {
  nlohmann::json out = nlohmann::json::array();
  for (const ServiceTopics& s : services) {
    out.push_back({{"service", s.service},
                   {"executable", s.executable},
                   {"clock", s.clock},
                   {"reads", s.reads},
                   {"writes", s.writes}});
  }
  return out.dump(2) + "\n";
}

}  // namespace ddsbot::launcher
