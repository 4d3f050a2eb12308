// The Fast DDS discovery server a graph's participants are clients of
// (dds.discovery_server), as the fast-discovery-server program wants it: an
// XML profile with the graph's transport (UDPv4 on the server's address
// only) and the server id 0's GUID prefix, the one the clients look for
// (qos.cpp). The DDS layer owns the transport and discovery both ways.
#pragma once

#include <string>

#include "ddsbot_dds/network.hpp"

namespace ddsbot::dds {

// The profile's XML, for `fast-discovery-server -i 0 -x FILE`.
std::string discovery_server_profile(const Network& network);

}  // namespace ddsbot::dds
