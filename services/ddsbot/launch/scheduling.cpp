#include "launch/scheduling.hpp"

#include <sched.h>
#include <unistd.h>

#include <cstring>

namespace ddsbot::launcher {

std::string Scheduling::describe() const {
  std::string out;
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (fifo_priority > 0) {
    add("SCHED_FIFO priority " + std::to_string(fifo_priority) + " for the control path, " +
        std::to_string(fifo_priority + 1) + " for the clock");
  }
  if (!cpus.empty()) {
    std::string list;
    for (int cpu : cpus) list += (list.empty() ? "" : ",") + std::to_string(cpu);
    add("CPUs " + list);
  }
  if (lock_memory) add("memory locked");
  return out.empty() ? "normal scheduling" : out;
}

Scheduling Scheduling::for_role(SchedulingRole role) const {
  Scheduling out = *this;
  if (fifo_priority > 0) {
    if (role == SchedulingRole::off_path) out.fifo_priority = 0;
    if (role == SchedulingRole::clock) out.fifo_priority = fifo_priority + 1;
  }
  return out;
}

PreparedScheduling::PreparedScheduling(const Scheduling& scheduling)
    : scheduling_(scheduling),
      fifo_refused_("warning: --rt: SCHED_FIFO priority " +
                    std::to_string(scheduling.fifo_priority) +
                    " not permitted; running at normal priority (it needs root, CAP_SYS_NICE, "
                    "or an rtprio limit in /etc/security/limits.conf)\n"),
      cpus_refused_(
          "warning: --cpus: those CPUs cannot be used here (offline, outside this "
          "cgroup's cpuset, or beyond the machine's); running on any CPU\n") {}

void PreparedScheduling::apply_in_child() const {
  if (!scheduling_.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int cpu : scheduling_.cpus) {
      if (cpu >= 0 && cpu < CPU_SETSIZE) CPU_SET(static_cast<unsigned>(cpu), &set);
    }
    if (sched_setaffinity(0, sizeof set, &set) != 0) {
      (void)!write(STDERR_FILENO, cpus_refused_.data(), cpus_refused_.size());
    }
  }
  if (scheduling_.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = scheduling_.fifo_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      (void)!write(STDERR_FILENO, fifo_refused_.data(), fifo_refused_.size());
    }
  }
}

}  // namespace ddsbot::launcher
