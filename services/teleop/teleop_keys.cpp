#include "teleop_keys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ddsbot::teleop {

std::vector<Key> decode_keys(std::string_view bytes, std::string& pending) {
  std::string text = pending + std::string(bytes);
  pending.clear();
  std::vector<Key> keys;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\x1b') {
      // ESC [ A..D: the arrows.
      if (i + 2 >= text.size()) {
        pending = text.substr(i);
        break;
      }
      if (text[i + 1] == '[') {
        switch (text[i + 2]) {
          case 'A': keys.push_back(Key::faster); break;
          case 'B': keys.push_back(Key::slower); break;
          case 'C': keys.push_back(Key::right); break;
          case 'D': keys.push_back(Key::left); break;
          default: break;
        }
        i += 2;
      }
      continue;
    }
    switch (c) {
      case 'w': case 'W': keys.push_back(Key::faster); break;
      case 's': case 'S': keys.push_back(Key::slower); break;
      case 'a': case 'A': keys.push_back(Key::left); break;
      case 'd': case 'D': keys.push_back(Key::right); break;
      case ' ': keys.push_back(Key::stop); break;
      case 'q': case 'Q': case '\x03': keys.push_back(Key::quit); break;
      default: break;
    }
  }
  return keys;
}

TeleopTwist apply_key(TeleopTwist twist, Key key, const TeleopSteps& steps) {
  // Steps as multiples, so that five steps up and five down are 0 exactly.
  const auto stepped = [](double value, int direction, double by, double limit) {
    const double n = std::round(value / by) + direction;
    return std::clamp(n * by, -limit, limit);
  };
  switch (key) {
    case Key::faster:
      twist.linear_m_s = stepped(twist.linear_m_s, 1, steps.linear_step_m_s, steps.max_linear_m_s);
      break;
    case Key::slower:
      twist.linear_m_s = stepped(twist.linear_m_s, -1, steps.linear_step_m_s, steps.max_linear_m_s);
      break;
    case Key::left:
      twist.angular_rad_s =
          stepped(twist.angular_rad_s, 1, steps.angular_step_rad_s, steps.max_angular_rad_s);
      break;
    case Key::right:
      twist.angular_rad_s =
          stepped(twist.angular_rad_s, -1, steps.angular_step_rad_s, steps.max_angular_rad_s);
      break;
    case Key::stop:
      twist = TeleopTwist{};
      break;
    case Key::quit:
      break;
  }
  return twist;
}

std::string teleop_help() {
  return "ddsbot teleop: w/s or up/down: forward speed +/-; a/d or left/right: turn left/right; "
         "space: stop; q: quit (the robot stops)\r\n";
}

std::string teleop_status(const TeleopTwist& commanded, double measured_linear_m_s,
                          double measured_angular_rad_s, double run_time_s) {
  char line[160];
  std::snprintf(line, sizeof line,
                "\rcommand v %+.2f m/s  w %+.2f rad/s | odometry v %+.2f m/s  w %+.2f rad/s | t %.1f s   ",
                commanded.linear_m_s, commanded.angular_rad_s, measured_linear_m_s,
                measured_angular_rad_s, run_time_s);
  return line;
}

}  // namespace ddsbot::teleop
