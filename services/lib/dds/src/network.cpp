#include "ddsbot_dds/network.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <algorithm>
#include <stdexcept>

#include "ddsbot_core/address.hpp"
#include "ddsbot_core/text.hpp"

namespace ddsbot::dds {

std::vector<std::string> local_addresses() {
  std::vector<std::string> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (ifaddrs* it = list; it != nullptr; it = it->ifa_next) {
    if (it->ifa_addr == nullptr || it->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN];
    const auto* in = reinterpret_cast<const sockaddr_in*>(it->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, text, sizeof text) != nullptr) out.push_back(text);
  }
  freeifaddrs(list);
  return out;
}

namespace {

Network network_of_peers(const std::vector<std::string>& peers) {
  Network network;
  if (peers.empty()) return network;
  const std::vector<std::string> mine = local_addresses();
  for (const std::string& peer : peers) {
    if (std::find(mine.begin(), mine.end(), peer) != mine.end()) {
      network.address = peer;
      network.peers = peers;
      return network;
    }
  }
  throw std::invalid_argument(
      "dds.peers: none of them is an address of this host (its IPv4 "
      "addresses: " +
      core::join(mine) + "); list every host's address, this one's included");
}

}  // namespace

Network network_for(const std::vector<std::string>& peers, const std::string& discovery_server) {
  Network network = network_of_peers(peers);
  if (!discovery_server.empty()) {
    const core::Ipv4Port server = core::parse_ipv4_port(discovery_server);
    if (!server.problem.empty()) {
      throw std::invalid_argument("dds.discovery_server: " + server.problem);
    }
    network.discovery_server_address = server.address;
    network.discovery_server_port = server.port;
  }
  return network;
}

}  // namespace ddsbot::dds
