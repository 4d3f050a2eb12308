#include "commands/export.hpp"

#include <cstdio>
#include <filesystem>

#include "ddsbot_node/exit_codes.hpp"
#include "ddsbot_recording_files/recording_folder.hpp"
#include "recording_export.hpp"

namespace ddsbot::launcher {

namespace fs = std::filesystem;

CLI::App* add_export_command(CLI::App& app, ExportRequest& request) {
  CLI::App* command = app.add_subcommand(
      "export", "derive a recording's recording.tsv, recording.mat and summary from its MCAP");
  command->add_option("file", request.input, "a recording.mcap")->required()->check(CLI::ExistingFile);
  command->add_option("--tsv", request.tsv, "where the TSV table goes");
  command->add_option("--mat", request.mat, "where the MAT file goes");
  command->add_option("--summary", request.summary, "where recording_summary.yaml goes");
  command->footer(
      "Without --tsv, --mat or --summary, all three go beside the file, named as the recorder's "
      "folder has them. The rows are those a live recorder builds: from the first wheel state "
      "to the last, t_s the run's time. A file cut short (the recorder was killed) is read up "
      "to its last whole chunk, and said so.\n\nExit status: 0 written, 2 the file is not a "
      "ddsbot recording (the message names the byte offset).");
  return command;
}

int run_export(const ExportRequest& request) {
  recorder::ExportedRun run;
  try {
    run = recorder::export_recording(request.input);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  }
  recorder::ExportFiles files{request.tsv, request.mat, request.summary};
  if (files.tsv.empty() && files.mat.empty() && files.summary.empty()) {
    const fs::path dir = fs::path(request.input).parent_path();
    files = {(dir / recording::kTsvFile).string(), (dir / recording::kMatFile).string(),
             (dir / recording::kSummaryFile).string()};
  }
  recorder::write_export(run, files);
  if (!run.read.cut.empty()) {
    std::printf("%s is cut at byte %llu (%s): exported what is whole; `ddsbot recover` rewrites it\n",
                request.input.c_str(), static_cast<unsigned long long>(run.read.whole_bytes),
                run.read.cut.c_str());
  }
  for (const std::string& f : {files.tsv, files.mat, files.summary}) {
    if (!f.empty()) std::printf("wrote %s\n", f.c_str());
  }
  std::printf("%zu rows, %zu wheel states lost\n", run.counts.rows, run.counts.states_lost);
  return 0;
}

CLI::App* add_recover_command(CLI::App& app, RecoverRequest& request) {
  CLI::App* command = app.add_subcommand(
      "recover", "rewrite a cut MCAP recording (its recorder was killed) whole, with its summary");
  command->add_option("file", request.input, "the cut .mcap")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--out", request.out, "where the whole file goes (default: in place)");
  command->footer(
      "Every record up to the last whole chunk is kept as it was; the index, the statistics "
      "and the footer are added. A file that is already whole is rewritten the same way.\n\n"
      "Exit status: 0 written, 2 not an MCAP file.");
  return command;
}

int run_recover(const RecoverRequest& request) {
  const std::string out = request.out.empty() ? request.input : request.out;
  mcap::ReadReport report;
  try {
    report = recorder::recover(request.input, out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitConfigError;
  }
  std::printf("%s: %llu messages in %llu chunks%s -> %s\n", request.input.c_str(),
              static_cast<unsigned long long>(report.messages),
              static_cast<unsigned long long>(report.chunks),
              report.cut.empty() ? " (it was whole)"
                                 : (", cut at byte " + std::to_string(report.whole_bytes) + ": " +
                                    report.cut)
                                       .c_str(),
              out.c_str());
  return 0;
}

void export_after_run(const std::string& out_dir) {
  const fs::path mcap = fs::path(out_dir) / recording::kMcapFile;
  std::error_code ec;
  if (!fs::exists(mcap, ec)) return;
  try {
    const recorder::ExportedRun run = recorder::export_beside(mcap.string());
    if (!run.read.cut.empty()) {
      std::printf("recording: %s is cut at byte %llu (the recorder did not close it): the "
                  "tables hold what is whole; `ddsbot recover %s` adds its index\n",
                  mcap.c_str(), static_cast<unsigned long long>(run.read.whole_bytes), mcap.c_str());
    }
  } catch (const std::exception& e) {
    std::printf("recording: cannot derive the tables from %s: %s\n", mcap.c_str(), e.what());
  }
  std::fflush(stdout);
}

}  // namespace ddsbot::launcher
