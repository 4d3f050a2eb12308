#include "launch/recording_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "ddsbot_recording_files/recording_folder.hpp"

namespace ddsbot::launcher {

void print_recording_summary(const std::string& out_dir, const std::string& run_id) {
  const std::filesystem::path dir(out_dir);
  const std::string summary = (dir / recording::kSummaryFile).string();
  const std::optional<std::string> recorded = recording::recorded_run_id(out_dir);
  if (!recorded || *recorded != run_id) {
    std::printf("recording: nothing written in %s (no wheel state came, or the recorder did "
                "not finish)%s\n",
                dir.string().c_str(), recorded ? "; the recording there is another run's" : "");
    std::fflush(stdout);
    return;
  }
  try {
    const YAML::Node node = YAML::LoadFile(summary);
    const auto count = [&](const char* key) { return node[key].as<unsigned long long>(); };
    std::printf("recording: %llu samples, %llu lost -> %s/recording.{mcap,tsv,mat}\n", count("rows"),
                count("states_lost"), dir.string().c_str());
    if (count("states_lost") > 0) {
      std::printf("recording: %llu wheel-state samples never reached the recorder\n",
                  count("states_lost"));
    }
    if (count("writer_restarts") > 0 || count("board_resets") > 0) {
      std::printf("recording: %llu restarts of the states' writer, %llu board resets\n",
                  count("writer_restarts"), count("board_resets"));
    }
  } catch (const YAML::Exception& e) {
    std::printf("recording: %s cannot be read: %s\n", summary.c_str(), e.what());
  }
  std::fflush(stdout);
}

nlohmann::json recording_json(const std::string& out_dir, const std::string& run_id) {
  const std::optional<std::string> recorded = recording::recorded_run_id(out_dir);
  if (!recorded || *recorded != run_id) return nullptr;
  try {
    const YAML::Node node = YAML::LoadFile((std::filesystem::path(out_dir) / recording::kSummaryFile).string());
    nlohmann::json out{{"dir", out_dir}};
    for (const char* key : {"rows", "states_lost", "duplicates", "writer_restarts", "board_resets",
                            "rows_without_command", "first_seq"}) {
      out[key] = node[key] ? node[key].as<unsigned long long>() : 0ULL;
    }
    return out;
  } catch (const YAML::Exception&) {
    return nullptr;
  }
}

}  // namespace ddsbot::launcher
