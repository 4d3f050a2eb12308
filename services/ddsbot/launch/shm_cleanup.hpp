// What a killed run leaves of Fast DDS's shared-memory transport
// (dds.transport: automatic or shm): its segments and ports stay in /dev/shm
// when a process dies without closing them (SIGKILL, the OOM killer, a power
// cut). `ddsbot launch` removes them before it starts a graph.
#pragma once

#include <chrono>
#include <string>

#include "launch/fastdds_shm_names.hpp"

namespace ddsbot::launcher {

struct ShmCleanup {
  int zombie_segments = 0;
  int zombie_ports = 0;
  int stray_files = 0;  // a lock or a port's semaphore whose segment or port was gone
  int in_use = 0;       // segments and ports some living process holds or maps, or young
  // Of in_use and the strays left: held by nobody, left only for being
  // under a second old; and how long until the youngest of them is not.
  int young = 0;
  std::chrono::milliseconds young_for{0};
  std::string problem;  // non-empty: the directory could not be read, and why
};

// Removes, from `dir`, the Fast DDS segments and ports that no living process
// holds or maps, and leaves those of live processes (another run's) alone.
// It takes a few system calls per file and a read of every process's maps
// (about 2 ms for 80 processes), so every launch runs it.
ShmCleanup clean_fastdds_shm(const std::string& dir = fastdds_shm::kDir);

// The same at a run's end, once every process of the run has gone. What its
// services wrote up to their last moment is under a second old, and what
// nobody holds of it (the ports a killed service had open never lose their
// last user, so Fast DDS never removes them) would stay until the next
// launch, or longer if that starts within the second. So once, if anything
// was left only for its age, it waits until that is old enough (at most a
// second) and cleans again; the counts are of both passes.
ShmCleanup clean_fastdds_shm_at_end(const std::string& dir = fastdds_shm::kDir);

}  // namespace ddsbot::launcher
