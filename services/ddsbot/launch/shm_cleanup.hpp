// What a killed run leaves of Fast DDS's shared-memory transport
// (dds.transport: automatic): its segments and port files in /dev/shm stay
// when a process dies without closing them (SIGKILL, the OOM killer, a power
// cut). `ddsbot launch` removes them before it starts a graph.
#pragma once

#include <optional>
#include <string>

namespace ddsbot::launcher {

struct ShmCleanup {
  int zombie_segments = 0;
  int zombie_ports = 0;
  std::string problem;  // non-empty: the cleaner could not run, and why
};

// Removes the segments and ports of processes that are gone: Fast DDS's own
// `fastdds shm clean` (fastdds-tools), which knows them by their free locks,
// and leaves those of live processes (another run's) alone. It takes most of
// a second, so it runs only when /dev/shm holds Fast DDS files at all;
// nullopt when it holds none.
std::optional<ShmCleanup> clean_fastdds_shm();

}  // namespace ddsbot::launcher
