// `ddsbot launch --rt`, `--cpus`, `--lock-memory`: the Linux settings that
// help a realtime loop, each optional. The scheduling policy and the CPU set
// are applied to each service between fork and exec, so every thread it
// creates (Fast DDS's among them) inherits them; a setting that is not
// permitted is said, in the service's own log, and the service runs without
// it. Memory is locked by the service itself (--lock-memory), since locks do
// not survive exec.
#pragma once

#include <string>
#include <vector>

namespace ddsbot::launcher {

// --rt gives SCHED_FIFO to the control path only: the clock one priority
// above the controllers (its deadline is the loop's), the rest of the graph
// left to the normal scheduler, where it cannot delay either.
enum class SchedulingRole { off_path, control_path, clock };

struct Scheduling {
  int fifo_priority = 0;  // 1..99: SCHED_FIFO at this priority; 0: the normal scheduler
  std::vector<int> cpus;  // empty: any CPU
  bool lock_memory = false;

  bool any() const { return fifo_priority > 0 || !cpus.empty() || lock_memory; }
  // "SCHED_FIFO 20, CPUs 1, memory locked", for the launcher's first lines.
  std::string describe() const;
  // This scheduling as a service of that role gets it.
  Scheduling for_role(SchedulingRole role) const;
};

// In the child, between fork and exec: only async-signal-safe calls. The
// messages are prepared before fork, so that nothing is formatted there.
struct PreparedScheduling {
  explicit PreparedScheduling(const Scheduling& scheduling);
  void apply_in_child() const;

 private:
  Scheduling scheduling_;
  std::string fifo_refused_;
  std::string cpus_refused_;
};

}  // namespace ddsbot::launcher
