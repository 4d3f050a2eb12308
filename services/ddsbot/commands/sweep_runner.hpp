// Many programs at once, a fixed number at a time: `ddsbot sweep`'s runs,
// each a whole `ddsbot launch`. Their output goes to a log file each; the
// caller hears of each end, in its own thread, in the order they end.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ddsbot::launcher {

struct Job {
  std::vector<std::string> args;
  std::string log_path;  // everything the program wrote, stdout and stderr
};

struct JobEnd {
  std::size_t index = 0;  // into the jobs
  int exit_code = -1;     // 128 + N for a signal, as a shell says it
  double wall_s = 0.0;
};

// Starts jobs in order, keeping `parallel` (>= 1) running until all have
// ended. A job that cannot start (no such program) ends with exit code 127.
// Once `stopping` says so, no job starts any more and each running one is
// sent SIGTERM (a launch then stops its graph and writes its summary); the
// call returns when they have ended. Returns how many jobs never started.
std::size_t run_jobs(const std::string& executable, const std::vector<Job>& jobs,
                     std::size_t parallel, const std::function<void(const JobEnd&)>& ended,
                     const std::function<bool()>& stopping);

}  // namespace ddsbot::launcher
