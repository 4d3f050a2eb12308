#include "ddsbot_dds/network.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <algorithm>
#include <stdexcept>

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

std::string parse_server(const std::string& text, std::string& address, int& port) {
  const auto colon = text.rfind(':');
  in_addr ip{};
  if (colon == std::string::npos || inet_pton(AF_INET, text.substr(0, colon).c_str(), &ip) != 1) {
    return "expected IPv4:PORT such as 192.168.1.20:11811 (got '" + text + "')";
  }
  const std::string digits = text.substr(colon + 1);
  const bool numeric = !digits.empty() && digits.size() <= 5 &&
                       digits.find_first_not_of("0123456789") == std::string::npos;
  const int value = numeric ? std::stoi(digits) : 0;
  if (value < 1 || value > 65535) return "the port must be 1-65535 (got '" + digits + "')";
  address = text.substr(0, colon);
  port = value;
  return "";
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
  std::string listed;
  for (const std::string& a : mine) listed += (listed.empty() ? "" : ", ") + a;
  throw std::invalid_argument(
      "dds.peers: none of them is an address of this host (its IPv4 "
      "addresses: " +
      listed + "); list every host's address, this one's included");
}

}  // namespace

Network network_for(const std::vector<std::string>& peers, const std::string& discovery_server) {
  Network network = network_of_peers(peers);
  if (!discovery_server.empty()) {
    const std::string problem = parse_server(discovery_server, network.discovery_server_address,
                                             network.discovery_server_port);
    if (!problem.empty()) throw std::invalid_argument("dds.discovery_server: " + problem);
  }
  return network;
}

}  // namespace ddsbot::dds
