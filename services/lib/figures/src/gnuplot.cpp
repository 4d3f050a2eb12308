#include "ddsbot_figures/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace ddsbot::plot {

std::string quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "''";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '\'';
  return out;
}

std::string number(double value) {
  if (!std::isfinite(value)) return "NaN";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

namespace {

std::string system_error(const char* call) {
  return std::string(call) + ": " + std::strerror(errno);
}

}  // namespace

Gnuplot::Gnuplot(std::string what, const std::string& program) : what_(std::move(what)) {
  // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a gnuplot
  // that has died as EPIPE instead of killing us with SIGPIPE.
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw std::runtime_error(what_ + ": " + system_error("socketpair"));
  }
  // A small buffer keeps the writer close behind the drawing, for progress.
  const int buffer_bytes = 16 * 1024;
  setsockopt(fds[0], SOL_SOCKET, SO_SNDBUF, &buffer_bytes, sizeof buffer_bytes);
  input_ = fds[0];
  errors_ = memfd_create("gnuplot-output", MFD_CLOEXEC);
  if (errors_ < 0) {
    const std::string why = system_error("memfd_create");
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(what_ + ": " + why);
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, errors_, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, errors_, STDERR_FILENO);
  // --default-settings: no ~/.gnuplot or system gnuplotrc, so every machine
  // draws the same figure.
  std::string arg0 = program;
  std::string arg1 = "--default-settings";
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  const int rc = posix_spawnp(&pid_, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    pid_ = -1;
    close(input_);
    close(errors_);
    input_ = errors_ = -1;
    if (rc == ENOENT) {
      throw std::runtime_error(what_ +
                               ": gnuplot not found: apt-get install gnuplot-nox (looked for '" +
                               program + "' in PATH)");
    }
    throw std::runtime_error(what_ + ": cannot start " + program + ": " + std::strerror(rc));
  }
}

Gnuplot::~Gnuplot() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    reap();
  }
  if (input_ >= 0) close(input_);
  if (errors_ >= 0) close(errors_);
}

void Gnuplot::write(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = send(input_, text.data(), text.size(), MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE || errno == ECONNRESET) {
        close(input_);
        input_ = -1;
        reap();  // let it finish saying why
        fail("gnuplot stopped reading its script");
      }
      fail(system_error("writing to gnuplot"));
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void Gnuplot::finish() {
  close(input_);
  input_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) fail(system_error("waitpid"));
  }
  pid_ = -1;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status)) fail("gnuplot exited with status " + std::to_string(WEXITSTATUS(status)));
  fail(std::string("gnuplot was killed by signal ") + strsignal(WTERMSIG(status)));
}

void Gnuplot::reap() {
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
}

std::string Gnuplot::error_output() {
  std::string out;
  if (errors_ < 0 || lseek(errors_, 0, SEEK_SET) < 0) return out;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(errors_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  // The last lines say what went wrong; a long run of warnings before them does not.
  const std::size_t keep = 2000;
  if (out.size() > keep) out = "..." + out.substr(out.size() - keep);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

void Gnuplot::fail(const std::string& why) {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    reap();
  }
  const std::string output = error_output();
  throw std::runtime_error(what_ + ": " + why + (output.empty() ? "" : ":\n" + output));
}

void run_gnuplot(const std::string& what, std::string_view script, const std::string& program) {
  Gnuplot gnuplot(what, program);
  gnuplot.write(script);
  gnuplot.finish();
}

}  // namespace ddsbot::plot
