#include "launch/child_process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <poll.h>
#include <signal.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ddsbot::launcher {

std::string ExitInfo::describe() const {
  if (signaled)
    return std::string("killed by signal ") + std::to_string(code) + " (" + strsignal(code) + ")";
  if (code > 128 && code < 128 + 65) {
    return "stopped on signal " + std::to_string(code - 128) + " (" + strsignal(code - 128) +
           "), exit code " + std::to_string(code);
  }
  return "exited with code " + std::to_string(code);
}

std::vector<std::string> LineSplitter::feed(const char* data, std::size_t size) {
  std::vector<std::string> lines;
  partial_.append(data, size);
  std::size_t start = 0;
  for (std::size_t newline; (newline = partial_.find('\n', start)) != std::string::npos;) {
    lines.push_back(partial_.substr(start, newline - start));
    start = newline + 1;
  }
  partial_.erase(0, start);
  return lines;
}

std::string LineSplitter::flush() {
  std::string rest;
  rest.swap(partial_);
  return rest;
}

namespace {

// What the child needs between its start and exec, all made by the parent.
struct SpawnPlan {
  char* const* argv;
  int output_fd;
  int inherit_fd;
  const PreparedScheduling* scheduling;
  pid_t parent;
};

// The child until exec. Started with clone(CLONE_VM), it runs in the
// launcher's memory: system calls only, writing nothing but its own stack.
// Not instrumented under AddressSanitizer, whose stack bookkeeping would
// land in the borrowed stack.
__attribute__((no_sanitize("address"))) int exec_child(void* arg) {
  const SpawnPlan& plan = *static_cast<const SpawnPlan*>(arg);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != plan.parent) _exit(1);  // the launcher died before prctl took effect
  // A handler of the launcher's would run here on the launcher's memory: as
  // posix_spawn does, every signal it handles goes back to its default
  // before any is unblocked. The table is the child's own copy (no
  // CLONE_SIGHAND).
  for (int number = 1; number < NSIG; ++number) {
    struct sigaction action {};
    if (sigaction(number, nullptr, &action) != 0) continue;
    if (action.sa_handler == SIG_DFL || action.sa_handler == SIG_IGN) continue;
    action.sa_handler = SIG_DFL;
    action.sa_flags = 0;
    sigemptyset(&action.sa_mask);
    sigaction(number, &action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  dup2(plan.output_fd, STDOUT_FILENO);
  dup2(plan.output_fd, STDERR_FILENO);
  // Fast DDS opens its sockets without close-on-exec: a service must not
  // inherit the launcher's (it would keep the launcher's ports open, and
  // take its datagrams, after the launcher is gone). Only `inherit_fd`, the
  // run's config, goes across. The descriptor table is the child's own copy
  // (no CLONE_FILES).
  const int inherit_fd = plan.inherit_fd;
  if (inherit_fd > 3) close_range(3, static_cast<unsigned>(inherit_fd) - 1, 0);
  close_range(inherit_fd >= 3 ? static_cast<unsigned>(inherit_fd) + 1 : 3, ~0U, 0);
  if (plan.scheduling != nullptr) plan.scheduling->apply_in_child();
  execv(plan.argv[0], plan.argv);
  const char message[] = "launcher: exec failed\n";
  (void)!write(STDERR_FILENO, message, sizeof message - 1);
  _exit(127);
}

// Starts exec_child as posix_spawn does, which itself cannot set
// PR_SET_PDEATHSIG: the child borrows this process's memory on a stack of
// its own until it execs, and this thread waits that long (CLONE_VFORK). A
// fork would copy the page tables of a process with a DDS participant and
// its threads, and every page written afterwards would fault: a sixth of
// the launcher's own CPU per run (docs/performance.md, The start and end of a run).
pid_t spawn(SpawnPlan& plan) {
#if defined(__SANITIZE_ADDRESS__)
  const pid_t pid = fork();
  if (pid == 0) exec_child(&plan);
  return pid;
#else
  constexpr std::size_t kStackBytes = 64 * 1024;
  void* stack = mmap(nullptr, kStackBytes, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (stack == MAP_FAILED) return -1;
  // No signal is taken in this thread while the child shares it.
  sigset_t all;
  sigset_t previous;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &previous);
  const pid_t pid = clone(exec_child, static_cast<char*>(stack) + kStackBytes,
                          CLONE_VM | CLONE_VFORK | SIGCHLD, &plan);
  const int clone_errno = errno;
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  munmap(stack, kStackBytes);
  errno = clone_errno;
  return pid;
#endif
}

}  // namespace

ChildProcess::ChildProcess(const std::string& executable, const std::vector<std::string>& args,
                           const PreparedScheduling* scheduling, int inherit_fd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  std::vector<std::string> argv_storage;
  argv_storage.push_back(executable);
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_storage) argv.push_back(arg.data());
  argv.push_back(nullptr);

  SpawnPlan plan{argv.data(), fds[1], inherit_fd, scheduling, getpid()};
  pid_ = spawn(plan);
  if (pid_ < 0) {
    const std::string why = strerror(errno);
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error("cannot start " + executable + ": " + why);
  }
  close(fds[1]);
  output_fd_ = fds[0];
  fcntl(output_fd_, F_SETFL, fcntl(output_fd_, F_GETFL) | O_NONBLOCK);
  // Close-on-exec by itself (pidfd_open(2)); the child is ours to reap, so
  // its pid cannot have been reused yet. Linux 5.3 and later.
  exit_fd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
}

ChildProcess::~ChildProcess() {
  if (running()) {
    send_signal(SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  if (output_fd_ >= 0) close(output_fd_);
  if (exit_fd_ >= 0) close(exit_fd_);
}

void ChildProcess::add_poll_fds(std::vector<pollfd>& fds) const {
  if (output_fd_ >= 0) fds.push_back(pollfd{output_fd_, POLLIN, 0});
  if (exit_fd() >= 0) fds.push_back(pollfd{exit_fd_, POLLIN, 0});
}

bool ChildProcess::read_output(std::vector<std::string>& lines) {
  if (output_fd_ < 0) return false;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(output_fd_, buffer, sizeof buffer);
    if (n > 0) {
      for (std::string& line : splitter_.feed(buffer, static_cast<std::size_t>(n))) {
        lines.push_back(std::move(line));
      }
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    std::string rest = splitter_.flush();  // n == 0: end of stream
    if (!rest.empty()) lines.push_back(std::move(rest));
    close(output_fd_);
    output_fd_ = -1;
    return false;
  }
}

void ChildProcess::send_signal(int signal_number) const {
  if (pid_ > 0 && !exit_) kill(pid_, signal_number);
}

bool ChildProcess::poll_exit() {
  if (exit_) return true;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
  ExitInfo info;
  info.signaled = WIFSIGNALED(status);
  info.code = info.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
  exit_ = info;
  if (exit_fd_ >= 0) close(exit_fd_);  // a reaped child's stays readable
  exit_fd_ = -1;
  return true;
}

std::optional<MemoryReading> read_memory(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  if (!status) return std::nullopt;
  MemoryReading reading;
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:")
      status >> reading.rss_kib;
    else if (key == "VmHWM:")
      status >> reading.peak_rss_kib;
    status.ignore(1 << 12, '\n');
  }
  return reading;
}

std::optional<std::string> find_executable(const std::string& name) {
  namespace fs = std::filesystem;
  if (name.find('/') != std::string::npos) {
    if (access(name.c_str(), X_OK) == 0) return fs::absolute(name).string();
    return std::nullopt;
  }
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path beside = self.parent_path() / name;
    if (access(beside.c_str(), X_OK) == 0) return beside.string();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return std::nullopt;
}

FinishedProgram run_to_end(const std::string& executable, const std::vector<std::string>& args,
                           std::chrono::seconds timeout, int inherit_fd) {
  ChildProcess child(executable, args, nullptr, inherit_fd);
  FinishedProgram finished;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Its output to the end of the pipe, then its exit.
  while (!child.poll_exit() || child.output_fd() >= 0) {
    if (!finished.timed_out && std::chrono::steady_clock::now() > deadline) {
      child.send_signal(SIGKILL);
      finished.timed_out = true;
    }
    std::vector<pollfd> fds;
    child.add_poll_fds(fds);
    // Without an exit descriptor, the pipe's end leaves the exit to be polled.
    poll(fds.data(), fds.size(), fds.empty() ? 5 : 100);
    child.read_output(finished.lines);
  }
  finished.exit = *child.exit_info();
  return finished;
}

}  // namespace ddsbot::launcher
