// After a run with --out: what the recorder wrote, from its summary file.
#pragma once

#include <string>

namespace ddsbot::launcher {

// Prints "recording: N samples, M lost -> DIR/recording.{tsv,mat}", or says
// that the recorder wrote nothing (it was killed, or never started).
void print_recording_summary(const std::string& out_dir);

}  // namespace ddsbot::launcher
