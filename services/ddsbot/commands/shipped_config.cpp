#include "commands/shipped_config.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddsbot::launcher {

namespace fs = std::filesystem;

fs::path shipped_config_dir() {
  std::vector<fs::path> places;
  if (const char* env = std::getenv("DDSBOT_CONFIG_DIR"); env != nullptr && *env != '\0') {
    places.emplace_back(env);
  }
  places.push_back(fs::current_path() / "config");
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    places.push_back(self.parent_path().parent_path() / "config");
    places.push_back(self.parent_path().parent_path() / "share" / "ddsbot" / "config");
  }
  std::string looked;
  for (const fs::path& place : places) {
    if (fs::exists(place / "sim.yaml", ec)) return place;
    looked += (looked.empty() ? "" : ", ") + place.string();
  }
  throw std::runtime_error("no config folder with sim.yaml found (looked in " + looked +
                           "); set DDSBOT_CONFIG_DIR, or give --config");
}

}  // namespace ddsbot::launcher
