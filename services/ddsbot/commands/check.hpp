// `ddsbot check CONFIG`: validates a config exactly as launch would (every
// program found, the trace folder usable), and starts nothing.
#pragma once

#include <CLI/CLI.hpp>

#include "launch/graph_check.hpp"

namespace ddsbot::launcher {

struct CheckRequest {
  GraphRequest graph;
  bool effective = false;  // print the effective config
};

CLI::App* add_check_command(CLI::App& app, CheckRequest& request);
// 0 when the config would launch; throws config::ConfigErrors otherwise.
int run_check(const CheckRequest& request);

}  // namespace ddsbot::launcher
