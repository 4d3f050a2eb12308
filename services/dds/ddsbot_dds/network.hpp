// Where a graph's participants talk. One host: the loopback interface only.
// A graph over several hosts lists every host's address (dds.peers, the same
// list in the one config every host uses); each host talks on the address of
// the list that is its own, and discovers the others at theirs by unicast,
// with no multicast.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ddsbot::dds {

struct Network {
  std::string address = "127.0.0.1";  // this host's, on the graph's network
  std::vector<std::string> peers;     // every host's, this one included; empty: one host
};

// The network for `peers` (dds.peers): this host's address is the one of
// them that belongs to one of its interfaces. Throws std::invalid_argument
// naming the host's addresses when none does (start-up only).
Network network_for(const std::vector<std::string>& peers);

// This host's IPv4 addresses, for messages.
std::vector<std::string> local_addresses();

}  // namespace ddsbot::dds
