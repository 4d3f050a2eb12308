// The simulated Uno's port is a symbolic link to a pseudo-terminal at a path
// the user chose (the robot file's hardware.port). Whatever else is at that
// path (a file, a device node such as /dev/ttyACM0, a link to either) is the
// user's: it is never removed. Declared here, not in ddsbot-simavr, so that
// `ddsbot check` refuses such a config before anything starts.
#pragma once

#include <string>

#include "ddsbot_node/path_claim.hpp"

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

// One simulated Uno per port path: a PathClaim of kind "simavr-port" (see
// path_claim.hpp). So a link to /dev/pts/N with no claim on it was left by a
// killed run (the pty's number may have been given to another terminal
// since): replacing the link is safe, and a live board's link is never
// taken over.
inline constexpr const char* kPortClaim = "simavr-port";

}  // namespace ddsbot
