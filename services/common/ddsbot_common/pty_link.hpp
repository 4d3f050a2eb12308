// The simulated Uno's port is a symbolic link to a pseudo-terminal at a path
// the user chose (the robot file's hardware.port). Whatever else is at that
// path (a file, a device node such as /dev/ttyACM0, a link to either) is the
// user's: it is never removed. Declared here, not in ddsbot-simavr, so that
// `ddsbot check` refuses such a config before anything starts.
#pragma once

#include <string>

namespace ddsbot {

enum class PtyLinkState {
  absent,      // nothing there: the link may be made
  own_link,    // a link to /dev/pts/N: a simulated Uno's (live, or left by a killed run)
  not_a_link,  // a file, a folder, a device node, or a link to something else
};

struct PtyLinkCheck {
  PtyLinkState state = PtyLinkState::absent;
  std::string why;  // for not_a_link: what is there, to say in a refusal
};

// What is at `path` (lstat, readlink: nothing is changed).
PtyLinkCheck check_pty_link(const std::string& path);
// Whether `target` names a pseudo-terminal slave, /dev/pts/N.
bool is_pty_name(const std::string& target);

// One simulated Uno per port path: a claim held for the process's life, an
// abstract Unix socket named after the path, which the kernel releases when
// the process ends however it ends (SIGKILL too) and which leaves no file.
// So a link to /dev/pts/N with no claim on it was left by a killed run (the
// pty's number may have been given to another terminal since): replacing the
// link is safe, and a live board's link is never taken over.
class PortClaim {
 public:
  explicit PortClaim(const std::string& port_path);
  ~PortClaim();
  PortClaim(const PortClaim&) = delete;
  PortClaim& operator=(const PortClaim&) = delete;

  // False: another process holds the claim (a simulated Uno on this port).
  bool claimed() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Whether a live simulated Uno has claimed `port_path` (claims and releases it).
bool port_claimed_elsewhere(const std::string& port_path);

}  // namespace ddsbot
