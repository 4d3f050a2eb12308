// A test's own folder under the temporary directory, removed when the test
// ends (passed or failed), so that the suite leaves nothing behind. Set
// DDSBOT_KEEP_TEST_DIRS=1 to keep them, to look at a failure's files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace ddsbot::testing {

class ScratchDirs : public ::testing::EmptyTestEventListener {
 public:
  static ScratchDirs& instance() {
    // Registered with gtest on first use; gtest owns and deletes it.
    static ScratchDirs* dirs = [] {
      auto* listener = new ScratchDirs;
      ::testing::UnitTest::GetInstance()->listeners().Append(listener);
      return listener;
    }();
    return *dirs;
  }

  std::string make(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("ddsbot_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    dirs_.push_back(dir.string());
    return dir.string();
  }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    const char* keep = std::getenv("DDSBOT_KEEP_TEST_DIRS");
    for (const std::string& dir : dirs_) {
      if (keep != nullptr && *keep != '\0') {
        std::printf("%s: kept %s\n", info.name(), dir.c_str());
        continue;
      }
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
    dirs_.clear();
  }

 private:
  std::vector<std::string> dirs_;
};

// A fresh folder for this test, removed at its end.
inline std::string scratch_dir(const std::string& name) { return ScratchDirs::instance().make(name); }

}  // namespace ddsbot::testing
