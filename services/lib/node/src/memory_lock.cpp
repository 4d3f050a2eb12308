#include "ddsbot_node/memory_lock.hpp"

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ddsbot {

namespace {

// Root may lock beyond RLIMIT_MEMLOCK (a non-root process with CAP_IPC_LOCK
// could too; it is told to raise the limit instead, which is simpler to say).
bool may_exceed_the_limit() { return geteuid() == 0; }

}  // namespace

std::string lock_memory() {
  rlimit limit{};
  getrlimit(RLIMIT_MEMLOCK, &limit);
  if (limit.rlim_cur != RLIM_INFINITY && !may_exceed_the_limit()) {
    return "the memlock limit is " + std::to_string(limit.rlim_cur / 1024) +
           " KiB; locking every future page would make allocations fail once it is reached "
           "(allow it with `ulimit -l unlimited`, or memlock in /etc/security/limits.conf)";
  }
  // MCL_ONFAULT: pages are locked as they are first touched, not faulted in
  // at once; otherwise every thread's whole 8 MiB stack (Fast DDS makes
  // several) is touched and locked up front: megabytes faulted in while the
  // loop is meant to be running.
  if (mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0) {
    return std::string("mlockall refused: ") + std::strerror(errno);
  }
  return "";
}

}  // namespace ddsbot
