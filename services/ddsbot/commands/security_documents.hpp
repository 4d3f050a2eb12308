// The DDS Security documents of a keystore, as the OMG DDS Security 1.1
// specification's XML schemas have them (omg_shared_ca_governance.xsd,
// omg_shared_ca_permissions.xsd): plain text, signed afterwards.
#pragma once

#include <string>
#include <vector>

namespace ddsbot::launcher {

// Every domain: discovery and liveliness encrypted, no unauthenticated
// participant, every topic access-controlled, its data and metadata
// encrypted and authenticated.
std::string governance_xml();

struct Grant {
  std::string identity;      // the grant's name
  std::string subject_name;  // the identity's certificate subject, "CN=..."
  std::string not_before;    // "YYYY-MM-DDTHH:MM:SS" (UTC)
  std::string not_after;
  std::vector<std::string> publish;    // topic names or fnmatch patterns
  std::vector<std::string> subscribe;  // likewise
  std::vector<std::string> partitions;  // fnmatch patterns of the run partitions
};
// One grant, default DENY: what it lists and nothing else.
std::string permissions_xml(const Grant& grant);

}  // namespace ddsbot::launcher
