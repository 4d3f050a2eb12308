#include "commands/sweep_runner.hpp"

#include <poll.h>

#include <csignal>

#include <chrono>
#include <fstream>
#include <memory>

#include "launch/child_process.hpp"

namespace ddsbot::launcher {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t index;
  std::unique_ptr<ChildProcess> child;
  std::ofstream log;
  Clock::time_point started;
  bool output_open = true;
};

}  // namespace

std::size_t run_jobs(const std::string& executable, const std::vector<Job>& jobs,
                     std::size_t parallel, const std::function<void(const JobEnd&)>& ended,
                     const std::function<bool()>& stopping) {
  if (parallel == 0) parallel = 1;
  std::vector<std::unique_ptr<Running>> running;
  std::size_t next = 0;
  bool stopped = false;
  while ((next < jobs.size() && !stopped) || !running.empty()) {
    if (!stopped && stopping()) {
      stopped = true;
      for (const auto& run : running) run->child->send_signal(SIGTERM);
    }
    while (!stopped && next < jobs.size() && running.size() < parallel) {
      auto run = std::make_unique<Running>();
      run->index = next;
      run->log.open(jobs[next].log_path);
      run->started = Clock::now();
      run->child = std::make_unique<ChildProcess>(executable, jobs[next].args);
      running.push_back(std::move(run));
      ++next;
    }
    // Wait for output or an exit from any of them, so that no end is
    // noticed late and the next run starts at once.
    std::vector<pollfd> fds;
    for (const auto& run : running) run->child->add_poll_fds(fds);
    poll(fds.data(), fds.size(), fds.empty() ? 10 : 200);
    for (std::size_t i = 0; i < running.size();) {
      Running& run = *running[i];
      std::vector<std::string> lines;
      if (run.output_open) run.output_open = run.child->read_output(lines);
      for (const std::string& line : lines) run.log << line << '\n';
      // Asked even while its pipe is open: once reaped, its exit descriptor
      // leaves the poll set, which would otherwise wake at once for as long
      // as something else held the pipe.
      const bool exited = run.child->poll_exit();
      if (run.output_open || !exited) {
        ++i;
        continue;
      }
      const ExitInfo& exit = *run.child->exit_info();
      JobEnd end;
      end.index = run.index;
      end.exit_code = exit.signaled ? 128 + exit.code : exit.code;
      end.wall_s = std::chrono::duration<double>(Clock::now() - run.started).count();
      run.log.close();
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      ended(end);
    }
  }
  return jobs.size() - next;
}

}  // namespace ddsbot::launcher
