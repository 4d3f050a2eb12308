// The recording a command is given: a recording.mcap (told by its magic or
// its name) is read through the recording's export, as `ddsbot export`
// derives the tables; a TSV or MAT file as the recording files library reads
// them. Errors name the file (and, for MCAP, the byte offset).
#pragma once

#include <string>

#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::launcher {

bool is_mcap_path(const std::string& path);
recording::Recording read_any_recording(const std::string& path);

}  // namespace ddsbot::launcher
