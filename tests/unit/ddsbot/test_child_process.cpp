// A service starts with nothing of the launcher's but its output pipe, and
// its end is seen when it comes, whoever else holds that pipe.
#include <gtest/gtest.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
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

TEST(ChildProcess, AProgramThatCannotBeRunExits127SayingSo) {
  ChildProcess child("/nonexistent/ddsbot-service", {"--help"});
  const std::vector<std::string> lines = run_to_end(child);
  ASSERT_TRUE(child.exit_info().has_value());
  EXPECT_FALSE(child.exit_info()->signaled);
  EXPECT_EQ(child.exit_info()->code, 127);
  EXPECT_EQ(lines, (std::vector<std::string>{"launcher: exec failed"}));
}

TEST(ChildProcess, GetsItsArgumentsAndNoneOfTheLaunchersBlockedSignals) {
  // The launcher blocks SIGTERM for its signal thread (sigwait); a service
  // must start with nothing blocked, or the launcher's SIGTERM would not
  // reach it. SigBlk in /proc/self/status is the blocked set in hex.
  sigset_t term;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  sigset_t previous;
  pthread_sigmask(SIG_BLOCK, &term, &previous);
  ChildProcess child("/bin/sh", {"-c", "echo \"$0 $1\"; grep SigBlk /proc/self/status", "a b",
                                 "c"});
  const std::vector<std::string> lines = run_to_end(child);
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  ASSERT_TRUE(child.exit_info().has_value());
  EXPECT_EQ(child.exit_info()->code, 0);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "a b c");
  EXPECT_EQ(lines[1], "SigBlk:\t0000000000000000");
}

TEST(ChildProcess, ItsExitWakesAPollWhileItsPipeIsStillOpen) {
  // The shell exits at once with 3; its background sleep keeps the output
  // pipe open for 30 s. Only the exit's own descriptor can wake a poll
  // without a timeout now: the pipe says nothing until the sleep is gone.
  ChildProcess child("/bin/sh", {"-c", "sleep 30 & echo $!; exit 3"});
  ASSERT_GE(child.exit_fd(), 0) << "no pidfd: Linux 5.3 or later is needed";
  std::vector<std::string> lines;
  while (!child.poll_exit()) {
    std::vector<pollfd> fds;
    child.add_poll_fds(fds);
    ASSERT_GT(poll(fds.data(), fds.size(), -1), 0);
    ASSERT_TRUE(child.read_output(lines)) << "the pipe closed: the sleep is gone";
  }
  EXPECT_EQ(child.exit_info()->code, 3);
  EXPECT_GE(child.output_fd(), 0);  // the sleep still holds the pipe
  // Reaped: nothing left to wait for, so a poll set gets only the pipe.
  EXPECT_EQ(child.exit_fd(), -1);
  std::vector<pollfd> fds;
  child.add_poll_fds(fds);
  ASSERT_EQ(fds.size(), 1u);
  EXPECT_EQ(fds[0].fd, child.output_fd());
  while (lines.empty()) {
    pollfd fd{child.output_fd(), POLLIN, 0};
    poll(&fd, 1, -1);
    child.read_output(lines);
  }
  kill(static_cast<pid_t>(std::stol(lines.front())), SIGKILL);  // the sleep
}

}  // namespace
