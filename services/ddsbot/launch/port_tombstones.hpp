// Fast DDS 2.9.1 (Debian 12) and a restarted service over shared memory
// (dds.transport: automatic or shm). A new participant takes the first
// shared-memory port number that no living process holds; a service the
// launcher restarts thus takes its dead predecessor's, and makes that port
// anew, while the services that outlived it keep writing into the old one:
// what they send seldom (a parameter change, odometry's resume) never
// arrives (eProsima/Fast-DDS#4728, fixed after 2.9). The launcher therefore
// holds the dead one's port locks for the rest of the run, as a living
// owner would: the restarted service passes those numbers by and opens a
// fresh port, which the others open anew when they discover it.
#pragma once

#include <sys/types.h>

#include <set>
#include <string>
#include <vector>

namespace ddsbot::launcher {

// The locks of the shared-memory ports process `pid` listens on (the
// `fastrtps_port<N>_el` files in /dev/shm it holds open), from /proc/PID/fd.
std::vector<std::string> port_locks_held_by(pid_t pid);

class PortTombstones {
 public:
  PortTombstones() = default;
  PortTombstones(const PortTombstones&) = delete;
  PortTombstones& operator=(const PortTombstones&) = delete;
  ~PortTombstones();  // release()

  // Removes the ports held (with their locks and semaphores), then releases
  // every lock: for when the run's services are gone and nobody uses them.
  void release();

  // Takes each lock of `lock_paths` (making its file again if a writer
  // deleted it) and holds it until destroyed. A lock someone else holds
  // already (a port taken over meanwhile) is left to them.
  void hold(const std::set<std::string>& lock_paths);

 private:
  struct Held {
    std::string lock_path;
    int fd;
  };
  std::vector<Held> held_;
};

}  // namespace ddsbot::launcher
