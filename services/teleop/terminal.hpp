// The terminal in raw mode while teleop runs (keys one by one, unechoed),
// restored when it ends. Not a terminal (a pipe, a test): bytes are read as
// they come all the same.
#pragma once

#include <string>
#include <termios.h>

namespace ddsbot::teleop {

class Terminal {
 public:
  Terminal();
  ~Terminal();
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;
  // What has been typed since the last call; never waits.
  std::string read_available();
  void show(const std::string& text);

 private:
  bool raw_ = false;
  termios saved_{};
};

}  // namespace ddsbot::teleop
