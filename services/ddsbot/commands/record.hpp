// `ddsbot record CONFIG --run-id ID --out DIR`: the recorder service on its
// own, joining a run that is already going (its partition is the run id).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace ddsbot::launcher {

struct RecordRequest {
  std::string config_path;
  std::string run_id;
  std::string out_dir;
  std::optional<int> domain_id;
  bool force = false;
  bool lossless = false;
  double timeout_s = 60.0;  // for the run to be found
};

CLI::App* add_record_command(CLI::App& app, RecordRequest& request);

// Runs ddsbot-recorder until the run ends (or Ctrl-C, SIGTERM: passed on to
// it), then derives the tables from its MCAP; returns the recorder's exit code.
int run_record(const RecordRequest& request);

}  // namespace ddsbot::launcher
