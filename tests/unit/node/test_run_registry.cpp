// The registry of running runs (for `ddsbot teleop` without --run-id): a
// run is listed while its launcher lives, and a killed launcher's entry,
// whose destructor never ran, goes when the next run registers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ddsbot_node/run_registry.hpp"

namespace ddsbot {
namespace {

namespace fs = std::filesystem;

TEST(RunRegistry, AKilledLaunchersEntryGoesWhenTheNextRunRegisters) {
  const fs::path runtime = fs::temp_directory_path() / ("ddsbot_registry_" + std::to_string(getpid()));
  fs::create_directories(runtime / "ddsbot-runs");
  const char* saved = std::getenv("XDG_RUNTIME_DIR");
  const std::string saved_value = saved == nullptr ? "" : saved;
  setenv("XDG_RUNTIME_DIR", runtime.c_str(), 1);
  // What a SIGKILLed launcher leaves: its file, with nobody holding its claim.
  const fs::path stale = runtime / "ddsbot-runs" / "20261218-000000-1-dead";
  std::ofstream(stale) << "20261218-000000-1-dead\n17\nold.yaml\n";
  {
    const RunRegistration registration({"20261218-000001-2-live", 21, "graph.yaml"});
    EXPECT_FALSE(fs::exists(stale));
    const std::optional<RunRecord> newest = newest_run();
    ASSERT_TRUE(newest.has_value());
    EXPECT_EQ(newest->run_id, "20261218-000001-2-live");
    EXPECT_EQ(newest->domain_id, 21);
    EXPECT_EQ(newest->config_path, "graph.yaml");
  }
  EXPECT_FALSE(newest_run().has_value());  // the destructor took it away
  EXPECT_TRUE(fs::is_empty(runtime / "ddsbot-runs"));
  if (saved == nullptr) {
    unsetenv("XDG_RUNTIME_DIR");
  } else {
    setenv("XDG_RUNTIME_DIR", saved_value.c_str(), 1);
  }
  fs::remove_all(runtime);
}

}  // namespace
}  // namespace ddsbot
