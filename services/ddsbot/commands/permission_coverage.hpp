// Whether an identity's permissions document covers what its service
// declares (`ddsbot check` with dds.security.keys): each topic it writes in
// a <publish> rule, each it reads in a <subscribe> rule, both in a partition
// pattern that matches the run's. The document is read as the OMG DDS
// Security permissions schema has it (tinyxml2, the XML parser Fast DDS
// itself uses); the S/MIME message of a .p7s holds it in clear text.
#pragma once

#include <string>
#include <vector>

namespace ddsbot::launcher {

struct GrantedTopics {
  std::vector<std::string> publish;     // topic names or fnmatch patterns
  std::vector<std::string> subscribe;
  std::vector<std::string> partitions;  // of every rule
};

// The allow rules of the document (the XML, or a .p7s's text); throws
// std::invalid_argument when there is no permissions document in it.
GrantedTopics granted_topics(const std::string& document);

// What the grant lacks for a service that writes `writes` and reads `reads`
// in the partition `partition`: "write TOPIC", "read TOPIC", "partition P".
std::vector<std::string> uncovered(const GrantedTopics& granted, const std::vector<std::string>& writes,
                                   const std::vector<std::string>& reads, const std::string& partition);

}  // namespace ddsbot::launcher
