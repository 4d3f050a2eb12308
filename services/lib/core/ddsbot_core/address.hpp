// IPv4 addresses and "IPv4:PORT" as the config writes them (dds.peers,
// dds.discovery_server), parsed in one place for the validator and the DDS
// layer. Dotted decimal only: a host name's lookup could change between the
// hosts' starts.
#pragma once

#include <string>

namespace ddsbot::core {

// Four decimal numbers 0..255 joined by dots ("192.168.1.20").
bool is_ipv4(const std::string& text);

struct Ipv4Port {
  std::string address;
  int port = 0;
  std::string problem;  // "" when it parsed; else what is wrong, to say
};
Ipv4Port parse_ipv4_port(const std::string& text);

}  // namespace ddsbot::core
