// Where a graph's participants talk. One host: the loopback interface only.
// A graph over several hosts lists every host's address (dds.peers, the same
// list in the one config every host uses); each host talks on the address of
// the list that is its own, and discovers the others at theirs by unicast,
// with no multicast.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ddsbot_dds/keystore.hpp"

namespace ddsbot::dds {

struct Network {
  std::string address = "127.0.0.1";  // this host's, on the graph's network
  std::vector<std::string> peers;     // every host's, this one included; empty: one host
  // A Fast DDS discovery server instead of the peers' unicast discovery:
  // every participant is its client. Port 0: none.
  std::string discovery_server_address;
  int discovery_server_port = 0;
  // DDS Security (dds.security.keys): authenticated, access-controlled and
  // encrypted with these files; nullopt: none.
  std::optional<SecurityFiles> security;
  // Shared memory between the participants of this host, as well as UDP
  // (dds.transport: automatic): Fast DDS sends over it to a participant
  // that announces a segment on this host, and over UDP to the others.
  bool shared_memory = false;
  // Shared memory only (dds.transport: shm), discovery too: no UDP socket
  // at all; every participant of the graph on this host.
  bool shared_memory_only = false;
};

// The network for `peers` (dds.peers): this host's address is the one of
// them that belongs to one of its interfaces. Throws std::invalid_argument
// naming the host's addresses when none does (start-up only).
// With `discovery_server` ("IPv4:PORT", dds.discovery_server) the participants
// are that server's clients; "" for none.
Network network_for(const std::vector<std::string>& peers,
                    const std::string& discovery_server = "");

// This host's IPv4 addresses, for messages.
std::vector<std::string> local_addresses();

}  // namespace ddsbot::dds
