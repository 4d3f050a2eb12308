// The layers, checked on the sources: each library of services/lib includes
// only its own headers and those of the layers below it (services/lib/
// CMakeLists.txt gives the order), and the pure ones include no DDS, YAML,
// command-line or OS header: time and input enter them as values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Project headers are included by their library's folder: "ddsbot_core/...".
const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"core", {"ddsbot_core"}},
    {"uno_link", {"ddsbot_uno_link", "ddsbot_core", "ddsbot_protocol.h"}},
    {"dds", {"ddsbot_dds", "ddsbot_core"}},
    {"config", {"ddsbot_config", "ddsbot_core", "ddsbot_protocol.h"}},
    {"recording_files", {"ddsbot_recording_files", "ddsbot_core"}},
    {"mcap", {"ddsbot_mcap"}},
    {"foxglove", {"ddsbot_foxglove"}},
    {"identification", {"ddsbot_identification", "ddsbot_recording_files", "ddsbot_core"}},
    {"figures", {"ddsbot_figures", "ddsbot_recording_files", "ddsbot_core"}},
    {"node", {"ddsbot_node", "ddsbot_config", "ddsbot_dds", "ddsbot_core", "msg"}},
};

// Pure: models, estimation, the link's logic, identification, the bridge's protocol.
const std::set<std::string> kPure = {"core", "uno_link", "identification", "foxglove"};
const std::vector<std::string> kNotInPure = {
    "fastdds/", "fastrtps/", "yaml-cpp/", "CLI/",  "unistd.h", "sys/",    "pthread.h",
    "poll.h",   "fcntl.h",   "thread",    "mutex", "chrono",   "fstream", "filesystem"};

struct Include {
  std::string file;
  int line;
  std::string target;  // what is between the quotes or brackets
  bool angled;
};

std::vector<Include> includes_of(const fs::path& library) {
  std::vector<Include> out;
  const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const auto& entry : fs::recursive_directory_iterator(library)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".h") continue;
    std::ifstream in(entry.path());
    std::string text;
    int number = 0;
    while (std::getline(in, text)) {
      ++number;
      std::smatch m;
      if (std::regex_search(text, m, include)) {
        out.push_back({entry.path().string(), number, m[2], m[1] == "<"});
      }
    }
  }
  return out;
}

TEST(Layers, EachLibraryIncludesOnlyTheLayersBelowIt) {
  const fs::path lib = fs::path(DDSBOT_SOURCE_DIR) / "services" / "lib";
  std::size_t libraries = 0;
  for (const auto& entry : fs::directory_iterator(lib)) {
    if (!entry.is_directory() || entry.path().filename() == "uno_protocol") continue;
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(kMayInclude.count(name)) << name << ": a library without a place in the layers";
    ++libraries;
    const std::set<std::string>& allowed = kMayInclude.at(name);
    for (const Include& inc : includes_of(entry.path())) {
      if (inc.angled) continue;
      const std::string prefix = inc.target.substr(0, inc.target.find('/'));
      const bool own_file = inc.target.find('/') == std::string::npos &&
                            fs::exists(fs::path(inc.file).parent_path() / inc.target);
      EXPECT_TRUE(own_file || allowed.count(prefix) > 0)
          << inc.file << ":" << inc.line << ": " << name << " includes \"" << inc.target
          << "\", which is not below it";
    }
  }
  EXPECT_EQ(libraries, kMayInclude.size());
}

TEST(Layers, ThePureLibrariesIncludeNoFrameworkAndNoOperatingSystem) {
  const fs::path lib = fs::path(DDSBOT_SOURCE_DIR) / "services" / "lib";
  for (const std::string& name : kPure) {
    for (const Include& inc : includes_of(lib / name)) {
      if (!inc.angled) continue;
      for (const std::string& banned : kNotInPure) {
        EXPECT_NE(inc.target.rfind(banned, 0), 0u) << inc.file << ":" << inc.line << ": the pure "
                                                   << name << " includes <" << inc.target << ">";
      }
    }
  }
}

}  // namespace
