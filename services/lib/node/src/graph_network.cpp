#include "ddsbot_node/graph_network.hpp"

#include "ddsbot_dds/security_check.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace ddsbot {

dds::Network graph_network(const config::Config& config, const std::string& identity) {
  dds::Network network = dds::network_for(config.dds.peers, config.dds.discovery_server);
  network.shared_memory = config.dds.transport != config::DdsTransport::udp;
  network.shared_memory_only = config.dds.transport == config::DdsTransport::shm;
  if (config.dds.security.keys.empty()) return network;
  // Fast DDS reads the files by file:// URIs; a relative keystore is
  // the working folder's, as the launcher's children share it.
  const std::string keys = std::filesystem::absolute(config.dds.security.keys).lexically_normal().string();
  const dds::SecurityFiles files = dds::keystore::files_for(keys, identity);
  for (const std::string* path : {&files.ca_certificate, &files.certificate, &files.private_key,
                                  &files.governance, &files.permissions}) {
    if (!std::filesystem::is_regular_file(*path)) {
      throw std::invalid_argument("dds.security.keys: " + *path + " is missing: the keystore has " +
                                  "no identity '" + identity + "' (ddsbot keys add " + identity +
                                  " --config " + config.path + ")");
    }
  }
  const std::vector<std::string> problems = dds::check_security_files(files);
  if (!problems.empty()) {
    std::string text = "dds.security.keys: identity '" + identity + "' refused:";
    for (const std::string& problem : problems) text += "\n  " + problem;
    throw std::invalid_argument(text);
  }
  network.security = files;
  return network;
}

}  // namespace ddsbot
