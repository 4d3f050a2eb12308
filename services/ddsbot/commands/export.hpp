// `ddsbot export FILE.mcap [--tsv OUT] [--mat OUT]`: a recording's tables
// from its MCAP, as the recorder's folder has them; `ddsbot recover FILE`:
// a cut MCAP (the recorder was killed) rewritten whole, with its summary.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ddsbot::launcher {

struct ExportRequest {
  std::string input;
  std::string tsv, mat, summary;  // "" : beside the input when none is given, else not written
};
CLI::App* add_export_command(CLI::App& app, ExportRequest& request);
int run_export(const ExportRequest& request);

struct RecoverRequest {
  std::string input;
  std::string out;  // "" : in place
};
CLI::App* add_recover_command(CLI::App& app, RecoverRequest& request);
int run_recover(const RecoverRequest& request);

// After a run recorded into `out_dir`: its tables and summary derived from
// the MCAP there (nothing when there is none); says a cut file. Never throws.
void export_after_run(const std::string& out_dir);

}  // namespace ddsbot::launcher
