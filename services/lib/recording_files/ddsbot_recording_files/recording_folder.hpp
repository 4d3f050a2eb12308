// A recording's folder: which files make a recording, whose recording is
// there, and the files derived from one (sysid's model, the figures), which
// describe the old run once a new recording replaces it. The recorder and
// `ddsbot launch --out` both refuse a folder that holds another run's
// recording unless asked to replace it (--force).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ddsbot::recording {

// The files of a recording: the recorder streams the MCAP (and writes the
// config when it opens it); the tables and the summary are derived from the
// MCAP when the run ends (the summary last, so that it says the others are whole).
inline constexpr const char* kMcapFile = "recording.mcap";
inline constexpr const char* kTsvFile = "recording.tsv";
inline constexpr const char* kMatFile = "recording.mat";
inline constexpr const char* kConfigFile = "config.yaml";
inline constexpr const char* kSummaryFile = "recording_summary.yaml";

// The kind of claim (ddsbot::node's PathClaim) a recorder holds on its
// folder: one recorder per folder at a time.
inline constexpr const char* kFolderClaim = "recorder-folder";

// The recording files present in `dir` (empty: none, or no such folder).
std::vector<std::string> recording_files_in(const std::string& dir);

// The run id the summary in `dir` names, if it names one.
std::optional<std::string> recorded_run_id(const std::string& dir);

// "" if `run_id` may record into `dir`: the folder has no recording, holds
// this same run's (a recorder started again), or `force`. Else why not.
std::string check_out_folder(const std::string& dir, const std::string& run_id, bool force);

// Writes `text` to `path` whole: to a temporary name beside it, then renamed
// over it, so that the file is never seen truncated. Throws naming the path.
void write_whole_file(const std::string& path, const std::string& text);

// Removes what was derived from an earlier recording in `dir` (sysid's
// identified.yaml, plot's figures and animation); returns what it removed.
std::vector<std::string> remove_derived_files(const std::string& dir);

}  // namespace ddsbot::recording
