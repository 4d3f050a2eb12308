#include "commands/security_documents.hpp"

#include "ddsbot_config/config.hpp"

namespace ddsbot::launcher {

namespace {

const char* const kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

std::string topics(const std::vector<std::string>& names, const std::string& indent) {
  std::string out = indent + "<topics>\n";
  for (const std::string& name : names) out += indent + "  <topic>" + name + "</topic>\n";
  return out + indent + "</topics>\n";
}

std::string partitions(const std::vector<std::string>& names, const std::string& indent) {
  std::string out = indent + "<partitions>\n";
  for (const std::string& name : names) out += indent + "  <partition>" + name + "</partition>\n";
  return out + indent + "</partitions>\n";
}

std::string domains() {
  return "        <domains><id_range><min>0</min><max>" + std::to_string(config::kMaxDomainId) +
         "</max></id_range></domains>\n";
}

}  // namespace

std::string governance_xml() {
  return std::string(kHeader) +
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n" +
         domains() +
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string permissions_xml(const Grant& grant) {
  std::string rule = "      <allow_rule>\n" + domains();
  if (!grant.publish.empty()) {
    rule += "        <publish>\n" + topics(grant.publish, "          ") +
            partitions(grant.partitions, "          ") + "        </publish>\n";
  }
  if (!grant.subscribe.empty()) {
    rule += "        <subscribe>\n" + topics(grant.subscribe, "          ") +
            partitions(grant.partitions, "          ") + "        </subscribe>\n";
  }
  rule += "      </allow_rule>\n";
  return std::string(kHeader) +
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"" + grant.identity + "\">\n"
         "      <subject_name>" + grant.subject_name + "</subject_name>\n"
         "      <validity>\n"
         "        <not_before>" + grant.not_before + "</not_before>\n"
         "        <not_after>" + grant.not_after + "</not_after>\n"
         "      </validity>\n" +
         rule +
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
}

}  // namespace ddsbot::launcher
