#include "ddsbot_node/run_registry.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "ddsbot_node/path_claim.hpp"

namespace ddsbot {

namespace fs = std::filesystem;

namespace {

constexpr const char* kClaimKind = "run";

fs::path registry_dir() {
  const char* runtime = std::getenv("XDG_RUNTIME_DIR");
  if (runtime != nullptr && *runtime != '\0') return fs::path(runtime) / "ddsbot-runs";
  return fs::temp_directory_path() / ("ddsbot-runs-" + std::to_string(getuid()));
}

// Whether the run `path` records still has its launcher; the file of one
// that is gone (killed, so its destructor never ran) is removed.
bool alive_or_removed(const std::string& path) {
  if (claimed_elsewhere(kClaimKind, path)) return true;
  std::error_code ec;
  fs::remove(path, ec);
  return false;
}

}  // namespace

struct RunRegistration::Claim {
  explicit Claim(const std::string& path) : claim(kClaimKind, path) {}
  PathClaim claim;
};

RunRegistration::RunRegistration(const RunRecord& run) {
  std::error_code ec;
  const fs::path dir = registry_dir();
  fs::create_directories(dir, ec);
  if (ec) return;
  // A killed launcher's file would stay for good if nobody looked: each new
  // run clears them.
  for (const auto& entry : fs::directory_iterator(dir, ec)) alive_or_removed(entry.path().string());
  path_ = (dir / run.run_id).string();
  claim_ = std::make_unique<Claim>(path_);
  std::ofstream out(path_);
  out << run.run_id << "\n" << run.domain_id << "\n" << run.config_path << "\n";
  if (!out) path_.clear();
}

RunRegistration::~RunRegistration() {
  std::error_code ec;
  if (!path_.empty()) fs::remove(path_, ec);
}

std::optional<RunRecord> newest_run() {
  std::error_code ec;
  std::optional<RunRecord> newest;
  fs::file_time_type newest_time{};
  for (const auto& entry : fs::directory_iterator(registry_dir(), ec)) {
    const std::string path = entry.path().string();
    if (!alive_or_removed(path)) continue;
    RunRecord run;
    std::ifstream in(path);
    std::string domain;
    if (!std::getline(in, run.run_id) || !std::getline(in, domain) || !std::getline(in, run.config_path)) continue;
    run.domain_id = std::atoi(domain.c_str());
    const fs::file_time_type when = entry.last_write_time(ec);
    if (!newest || when > newest_time) {
      newest = run;
      newest_time = when;
    }
  }
  return newest;
}

}  // namespace ddsbot
