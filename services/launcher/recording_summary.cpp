#include "recording_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

namespace ddsbot::launcher {

void print_recording_summary(const std::string& out_dir) {
  const std::filesystem::path dir(out_dir);
  const std::string summary = (dir / "recording_summary.yaml").string();
  try {
    const YAML::Node node = YAML::LoadFile(summary);
    const auto rows = node["rows"].as<unsigned long long>();
    const auto lost = node["states_lost"].as<unsigned long long>();
    const auto restarts = node["source_restarts"].as<unsigned long long>();
    std::printf("recording: %llu samples, %llu lost%s -> %s/recording.{tsv,mat}\n", rows, lost,
                restarts > 0 ? ", the source restarted" : "", dir.string().c_str());
    if (lost > 0) {
      std::printf("recording: %llu wheel-state samples never reached the recorder\n", lost);
    }
  } catch (const YAML::Exception&) {
    std::printf("recording: nothing written in %s (the recorder did not finish)\n",
                dir.string().c_str());
  }
  std::fflush(stdout);
}

}  // namespace ddsbot::launcher
