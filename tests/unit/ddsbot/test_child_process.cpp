// A service starts with nothing of the launcher's but its output pipe.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "launch/child_process.hpp"

namespace {

using ddsbot::launcher::ChildProcess;

std::vector<std::string> run_to_end(ChildProcess& child) {
  std::vector<std::string> lines;
  while (child.read_output(lines)) {
    pollfd fd{child.output_fd(), POLLIN, 0};
    poll(&fd, 1, 200);
  }
  while (!child.poll_exit()) usleep(1000);
  return lines;
}

TEST(ChildProcess, InheritsNoDescriptorButItsOutput) {
  // A socket without close-on-exec, as Fast DDS opens its own.
  const int socket_fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(socket_fd, 3);
  // The shell lists its descriptors: 0, 1, 2, and the one `ls` opens to read
  // the folder, nothing of the parent's.
  ChildProcess child("/bin/sh", {"-c", "ls /proc/self/fd"});
  const std::vector<std::string> lines = run_to_end(child);
  close(socket_fd);
  ASSERT_TRUE(child.exit_info().has_value());
  EXPECT_FALSE(child.exit_info()->failed());
  EXPECT_EQ(lines, (std::vector<std::string>{"0", "1", "2", "3"}));
}

}  // namespace
