// What a killed run leaves of Fast DDS's shared-memory transport
// (dds.transport: automatic or shm): its segments and ports stay in /dev/shm
// when a process dies without closing them (SIGKILL, the OOM killer, a power
// cut). `ddsbot launch` removes them before it starts a graph.
#pragma once

#include <string>

#include "launch/fastdds_shm_names.hpp"

namespace ddsbot::launcher {

struct ShmCleanup {
  int zombie_segments = 0;
  int zombie_ports = 0;
  int stray_files = 0;  // a lock or a port's semaphore whose segment or port was gone
  int in_use = 0;       // segments and ports some living process holds or maps
  std::string problem;  // non-empty: the directory could not be read, and why
};

// Removes, from `dir`, the Fast DDS segments and ports that no living process
// holds or maps, and leaves those of live processes (another run's) alone.
// It takes a few system calls per file and a read of every process's maps
// (about 2 ms for 80 processes), so every launch runs it.
ShmCleanup clean_fastdds_shm(const std::string& dir = fastdds_shm::kDir);

}  // namespace ddsbot::launcher
