// `--lock-memory`: the service's pages stay in RAM (mlockall), so that no
// page fault stalls a realtime tick. Locking future pages too means every
// later allocation counts against RLIMIT_MEMLOCK: with a finite limit Fast
// DDS's pools would then fail to allocate mid-run, so the lock is only taken
// when the limit cannot bite (unlimited, or the process may ignore it).
#pragma once

#include <string>

namespace ddsbot {

// "" when locked, else why not (the service then runs unlocked).
std::string lock_memory();

}  // namespace ddsbot
