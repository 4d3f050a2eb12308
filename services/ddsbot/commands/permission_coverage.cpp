#include "commands/permission_coverage.hpp"

#include <fnmatch.h>
#include <tinyxml2.h>

#include <stdexcept>

namespace ddsbot::launcher {
namespace {

void texts_of(const tinyxml2::XMLElement* parent, const char* list, const char* item,
              std::vector<std::string>& out) {
  for (const auto* l = parent->FirstChildElement(list); l != nullptr; l = l->NextSiblingElement(list)) {
    for (const auto* e = l->FirstChildElement(item); e != nullptr; e = e->NextSiblingElement(item)) {
      if (e->GetText() != nullptr) out.emplace_back(e->GetText());
    }
  }
}

bool matched(const std::vector<std::string>& patterns, const std::string& name) {
  for (const std::string& p : patterns) {
    if (fnmatch(p.c_str(), name.c_str(), 0) == 0) return true;
  }
  return false;
}

}  // namespace

GrantedTopics granted_topics(const std::string& document) {
  // The S/MIME message of a .p7s: the XML is its first part, in clear text.
  const std::size_t start = document.find("<dds");
  const std::size_t end = document.find("</dds>");
  if (start == std::string::npos || end == std::string::npos || end < start) {
    throw std::invalid_argument("no permissions document (<dds>...</dds>) in it");
  }
  const std::string xml = document.substr(start, end + 6 - start);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::invalid_argument(std::string("its XML does not parse: ") + doc.ErrorStr());
  }
  GrantedTopics out;
  const auto* permissions = doc.RootElement()->FirstChildElement("permissions");
  if (permissions == nullptr) throw std::invalid_argument("it has no <permissions>");
  for (const auto* grant = permissions->FirstChildElement("grant"); grant != nullptr;
       grant = grant->NextSiblingElement("grant")) {
    for (const auto* rule = grant->FirstChildElement("allow_rule"); rule != nullptr;
         rule = rule->NextSiblingElement("allow_rule")) {
      for (const char* kind : {"publish", "subscribe"}) {
        for (const auto* r = rule->FirstChildElement(kind); r != nullptr; r = r->NextSiblingElement(kind)) {
          texts_of(r, "topics", "topic", kind[0] == 'p' ? out.publish : out.subscribe);
          texts_of(r, "partitions", "partition", out.partitions);
        }
      }
    }
  }
  return out;
}

std::vector<std::string> uncovered(const GrantedTopics& granted, const std::vector<std::string>& writes,
                                   const std::vector<std::string>& reads, const std::string& partition) {
  std::vector<std::string> missing;
  for (const std::string& t : writes) {
    if (!matched(granted.publish, t)) missing.push_back("write " + t);
  }
  for (const std::string& t : reads) {
    if (!matched(granted.subscribe, t)) missing.push_back("read " + t);
  }
  if (!matched(granted.partitions, partition)) missing.push_back("partition " + partition);
  return missing;
}

}  // namespace ddsbot::launcher
