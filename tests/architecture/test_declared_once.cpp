// Declared once: each of these facts has one home in the sources, and this
// test fails when a second copy comes back (a literal typed again, a helper
// written again).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Rule {
  const char* what;
  std::regex pattern;
  std::set<std::string> homes;  // paths relative to the source root
};

std::vector<Rule> rules() {
  return {
      {"the DDS domain bound",
       std::regex(R"(\b232\b)"),
       {"services/lib/config/ddsbot_config/config.hpp"}},
      {"the mode names",
       std::regex(R"("simulated",\s*"hardware")"),
       {"services/lib/config/src/config_enums.cpp"}},
      {"the firmware's boot rate",
       std::regex(R"(\b115200\b)"),
       {"firmware/ddsbot_uno/src/ddsbot_protocol.h", "services/serial_gateway/serial_port.cpp"}},
      {"IPv4 parsing", std::regex(R"(inet_pton)"), {}},
      {"string joining",
       std::regex(R"(std::string\s+join\w*\s*\(const std::vector)"),
       {"services/lib/core/ddsbot_core/text.hpp"}},
      {"time_point to nanoseconds",
       std::regex(R"(time_since_epoch\(\)\)\.count\(\))"),
       {"services/lib/node/ddsbot_node/clock.hpp"}},
      {"the timeout slice",
       std::regex(R"(kTimeoutSliceNs\s*=)"),
       {"services/lib/core/ddsbot_core/progress_timeout.hpp"}},
      {"the exception-to-exit-code ladder",
       std::regex(R"(catch \(const config::ConfigErrors&)"),
       {"services/lib/node/src/exit_codes.cpp"}},
      {"the discovery server's profile",
       std::regex(R"(discoveryProtocol>SERVER)"),
       {"services/lib/dds/src/discovery_server.cpp"}},
      {"the effective config",
       std::regex(R"(Config load_effective_config\()"),
       {"services/lib/config/src/effective_config.cpp",
        "services/lib/config/ddsbot_config/effective_config.hpp"}},
      {"the link's defaults", std::regex(R"(reconnect_m(in|ax)_s\s*=\s*[0-9])"), {}},
  };
}

TEST(DeclaredOnce, EachFactHasOneHome) {
  const fs::path root(DDSBOT_SOURCE_DIR);
  const std::vector<Rule> all = rules();
  std::size_t files = 0;
  for (const char* top : {"services", "firmware"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".ino") continue;
      ++files;
      const std::string relative = fs::relative(entry.path(), root).string();
      std::ifstream in(entry.path());
      std::string line;
      int number = 0;
      while (std::getline(in, line)) {
        ++number;
        for (const Rule& rule : all) {
          if (rule.homes.count(relative) || !std::regex_search(line, rule.pattern)) continue;
          ADD_FAILURE() << relative << ":" << number << ": " << rule.what
                        << " written outside its home: " << line;
        }
      }
    }
  }
  EXPECT_GT(files, 100u);
}

}  // namespace
