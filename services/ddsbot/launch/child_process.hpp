// Child processes of the launcher: started with their output on a pipe, and
// tied to the launcher's life (PR_SET_PDEATHSIG), so that even a killed
// launcher leaves no orphans.
#pragma once

#include <poll.h>
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "launch/restart_policy.hpp"
#include "launch/scheduling.hpp"

namespace ddsbot::launcher {

// Splits a byte stream into lines; a partial line waits for its end.
class LineSplitter {
 public:
  std::vector<std::string> feed(const char* data, std::size_t size);
  std::string flush();  // whatever is left, at end of stream

 private:
  std::string partial_;
};

class ChildProcess {
 public:
  // Throws std::runtime_error if the pipe or the child cannot be made (exec
  // failure shows as exit 127, and says so on the pipe).
  // The child gets stdin, its output pipe as stdout and stderr, and
  // `inherit_fd` if one is given; no other descriptor of this process.
  ChildProcess(const std::string& executable, const std::vector<std::string>& args,
               const PreparedScheduling* scheduling = nullptr, int inherit_fd = -1);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  int output_fd() const { return output_fd_; }
  // Readable once the child has exited, until it is reaped (a pidfd); -1
  // where the kernel gives none, and poll_exit() must be asked again.
  int exit_fd() const { return exit_ ? -1 : exit_fd_; }
  // What to poll() for this child: its output while the pipe is open, and
  // its exit. A pipe closes a moment before its process can be reaped: the
  // exit's own descriptor wakes the waiter then, where a timeout would not
  // until it ran out.
  void add_poll_fds(std::vector<pollfd>& fds) const;
  bool running() const { return !exit_; }
  const std::optional<ExitInfo>& exit_info() const { return exit_; }

  // Reads what the pipe has; false once it is closed.
  bool read_output(std::vector<std::string>& lines);
  void send_signal(int signal_number) const;
  // Non-blocking reap; true if it has exited now or before.
  bool poll_exit();

 private:
  pid_t pid_ = -1;
  int output_fd_ = -1;
  int exit_fd_ = -1;
  LineSplitter splitter_;
  std::optional<ExitInfo> exit_;
};

// Resident and peak resident memory of a live process from /proc, in KiB.
struct MemoryReading {
  long rss_kib = 0;
  long peak_rss_kib = 0;
};
std::optional<MemoryReading> read_memory(pid_t pid);

// A program run to its end (`ddsbot graph`'s --print-io, the keystore's
// openssl, the shared-memory cleaner): every line it wrote (stdout and
// stderr), and how it ended. One that is not done within `timeout` is
// killed, and timed_out says so.
struct FinishedProgram {
  ExitInfo exit;
  std::vector<std::string> lines;
  bool timed_out = false;
};
FinishedProgram run_to_end(const std::string& executable, const std::vector<std::string>& args,
                           std::chrono::seconds timeout, int inherit_fd = -1);

// An executable next to the launcher itself, else on PATH; nullopt if neither.
std::optional<std::string> find_executable(const std::string& name);

}  // namespace ddsbot::launcher
