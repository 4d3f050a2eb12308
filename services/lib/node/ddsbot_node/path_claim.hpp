// A claim on a path by one process at a time, held for the process's life:
// an abstract Unix socket named after the kind and the absolute path, which
// the kernel releases when the process ends however it ends (SIGKILL too),
// and which leaves no file behind. One simulated Uno per port, one recorder
// per folder.
#pragma once

#include <string>

namespace ddsbot {

class PathClaim {
 public:
  PathClaim(const std::string& kind, const std::string& path);
  ~PathClaim();
  PathClaim(const PathClaim&) = delete;
  PathClaim& operator=(const PathClaim&) = delete;

  // False: another process holds the claim.
  bool claimed() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Whether another process holds the claim (claims and releases it).
bool claimed_elsewhere(const std::string& kind, const std::string& path);

}  // namespace ddsbot
