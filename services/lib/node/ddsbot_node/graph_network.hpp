// How a participant of a config's graph joins it: the network (dds.peers,
// dds.discovery_server) and, with dds.security.keys, DDS Security as one
// identity of the keystore. The one place a participant's network is made.
#pragma once

#include <string>

#include "ddsbot_config/config.hpp"
#include "ddsbot_dds/network.hpp"

namespace ddsbot {

// Throws std::invalid_argument (exit 2) naming the file when the keystore
// lacks one of the identity's files: nothing starts without its keys.
dds::Network graph_network(const config::Config& config, const std::string& identity);

}  // namespace ddsbot
