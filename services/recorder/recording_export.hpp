// A recording's tables, derived from its MCAP: the samples of the wheel,
// reference, odometry and ground-truth topics fed, in the order they were
// recorded, through the same RunRecorder rows a live recorder would build;
// then recording.tsv, recording.mat and recording_summary.yaml beside it.
#pragma once

#include <cstddef>
#include <string>

#include "ddsbot_mcap/reader.hpp"
#include "ddsbot_mcap/writer.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "run_recorder.hpp"

namespace ddsbot::recorder {

struct ExportedRun {
  recording::Recording table;
  RecorderCounts counts;
  std::string run_id;
  std::string config_yaml;  // the effective config the run had
  mcap::ReadReport read;    // read.cut: where a cut file ended
};

// Throws mcap::FormatError for what is not a ddsbot recording (naming the
// file and the offset); a cut file is read up to its last whole chunk.
ExportedRun export_recording(const std::string& mcap_path);

struct ExportFiles {
  std::string tsv, mat, summary;  // "" : not written
};
// Writes the run's TSV, MAT and summary files (each whole, then renamed).
void write_export(const ExportedRun& run, const ExportFiles& files);
// The usual files beside the MCAP, in its folder; returns the run.
ExportedRun export_beside(const std::string& mcap_path);

// Copies every message of (a possibly cut) `mcap_path` into `writer`, whose
// channels are the same topics; returns how many. For a restarted recorder.
std::size_t copy_messages(const std::string& mcap_path, mcap::Writer& writer);

// A cut file rewritten whole, with its summary: into `out` (may be the same
// path: written to a temporary name, then renamed). Returns what it read.
mcap::ReadReport recover(const std::string& mcap_path, const std::string& out);

}  // namespace ddsbot::recorder
