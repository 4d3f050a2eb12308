// After a run with --out: what the recorder wrote, from its summary file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ddsbot::launcher {

// Prints "recording: N samples, M lost -> DIR/recording.{tsv,mat}" for run
// `run_id`'s recording, or says that it wrote nothing (no sample came, it was
// killed, or never started), leaving an older recording there as it was.
void print_recording_summary(const std::string& out_dir, const std::string& run_id);

// The same for --summary-json: the summary file's counts and the folder,
// or null when run `run_id` wrote no recording there.
nlohmann::json recording_json(const std::string& out_dir, const std::string& run_id);

}  // namespace ddsbot::launcher
