#include "terminal.hpp"

#include <poll.h>
#include <unistd.h>

#include <cstdio>

namespace ddsbot::teleop {

Terminal::Terminal() {
  if (isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &saved_) == 0) {
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    raw_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
}

Terminal::~Terminal() {
  if (raw_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  std::fputs("\n", stdout);
  std::fflush(stdout);
}

std::string Terminal::read_available() {
  std::string out;
  char buffer[256];
  for (;;) {
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    if (poll(&fd, 1, 0) <= 0 || !(fd.revents & POLLIN)) break;
    const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

void Terminal::show(const std::string& text) {
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace ddsbot::teleop
