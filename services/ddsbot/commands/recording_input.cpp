#include "commands/recording_input.hpp"

#include <filesystem>

#include "ddsbot_mcap/reader.hpp"
#include "recording_export.hpp"

namespace ddsbot::launcher {

bool is_mcap_path(const std::string& path) {
  return std::filesystem::path(path).extension() == ".mcap" || mcap::looks_like_mcap(path);
}

recording::Recording read_any_recording(const std::string& path) {
  if (!is_mcap_path(path)) return recording::read_recording(path);
  return recorder::export_recording(path).table;
}

}  // namespace ddsbot::launcher
