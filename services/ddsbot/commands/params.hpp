// `ddsbot params`: the reference of every config key (type, default, unit,
// range, meaning), from the declaration tables.
#pragma once

#include <CLI/CLI.hpp>

namespace ddsbot::launcher {

struct ParamsRequest {
  bool markdown = false;  // as the table in docs/configuration.md
};

CLI::App* add_params_command(CLI::App& app, ParamsRequest& request);
int run_params(const ParamsRequest& request);

}  // namespace ddsbot::launcher
