// The runs going on this machine, so that a tool can join the newest one
// without being told its id (`ddsbot teleop` without --run-id): each
// launcher writes a small file while its run goes, in
// $XDG_RUNTIME_DIR/ddsbot-runs (or /tmp/ddsbot-runs-<uid>), and holds a
// PathClaim on it, so that a launcher killed however it ends is seen as gone
// and its file cleaned by the next reader.
#pragma once

#include <memory>
#include <optional>
#include <string>

namespace ddsbot {

struct RunRecord {
  std::string run_id;
  int domain_id = 0;
  std::string config_path;
};

class RunRegistration {
 public:
  explicit RunRegistration(const RunRecord& run);  // best effort: a failure is not the run's
  ~RunRegistration();
  RunRegistration(const RunRegistration&) = delete;
  RunRegistration& operator=(const RunRegistration&) = delete;

 private:
  struct Claim;
  std::string path_;
  std::unique_ptr<Claim> claim_;
};

// The newest run whose launcher is alive; stale files are removed.
std::optional<RunRecord> newest_run();

}  // namespace ddsbot
