// What `ddsbot teleop`'s keys do, as teleop_twist_keyboard does it: each key
// steps the forward speed or the turn rate, space stops, and the command
// stays until changed. Pure: bytes from the terminal in, a twist out.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ddsbot::teleop {

enum class Key { faster, slower, left, right, stop, quit };

// The keys in the bytes a terminal sent: w/s or the up/down arrows, a/d or
// left/right, space, q (or Ctrl-C). Anything else is ignored; an escape
// sequence cut between two reads is completed by the next (`pending`).
std::vector<Key> decode_keys(std::string_view bytes, std::string& pending);

struct TeleopSteps {
  double linear_step_m_s = 0.05;
  double angular_step_rad_s = 0.25;
  double max_linear_m_s = 0.5;
  double max_angular_rad_s = 3.0;
};

struct TeleopTwist {
  double linear_m_s = 0;
  double angular_rad_s = 0;
};

// The twist after a key (quit leaves it: the caller stops).
TeleopTwist apply_key(TeleopTwist twist, Key key, const TeleopSteps& steps);

// The help and the status line the terminal shows.
std::string teleop_help();
std::string teleop_status(const TeleopTwist& commanded, double measured_linear_m_s,
                          double measured_angular_rad_s, double run_time_s);

}  // namespace ddsbot::teleop
