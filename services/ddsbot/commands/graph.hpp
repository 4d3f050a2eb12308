// `ddsbot graph CONFIG`: which process reads and writes which topic, asked of
// the programs themselves. Each service of the mode is started with
// `--print-io`: it builds its node on a test bus (no DDS, no hardware), and
// says the topics the node opened. So the picture cannot drift from the code,
// as a hand-drawn one would.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "launch/config_handoff.hpp"
#include "launch/graph_check.hpp"

namespace ddsbot::launcher {

enum class GraphFormat { text, dot, json };

struct GraphCommandRequest {
  GraphRequest graph;
  GraphFormat format = GraphFormat::text;
  bool dot = false;            // --dot: --format dot
  bool with_recorder = false;  // as `launch --out` adds it
};

// One service's topics, as its program said them.
struct ServiceTopics {
  std::string service;
  std::string executable;
  bool clock = false;
  std::vector<std::string> reads;
  std::vector<std::string> writes;
};

CLI::App* add_graph_command(CLI::App& app, GraphCommandRequest& request);
// One service's topics, asked of its program (--print-io).
ServiceTopics service_topics(const PreparedService& service, const ConfigHandoff& handoff);
int run_graph(const GraphCommandRequest& request);

// The renderings, apart from the asking, so that they are tested alone.
// `title` heads the picture (the config's file name and mode).
std::string graph_text(const std::vector<ServiceTopics>& services);
std::string graph_dot(const std::vector<ServiceTopics>& services, const std::string& title);
std::string graph_json(const std::vector<ServiceTopics>& services);

}  // namespace ddsbot::launcher
