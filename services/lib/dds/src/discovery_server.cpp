#include "ddsbot_dds/discovery_server.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>

#include <cstdio>

namespace ddsbot::dds {

namespace {

// "44.53.00.5f..." as the XML schema spells a GUID prefix.
std::string prefix_text(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::string out;
  char byte[4];
  for (std::size_t i = 0; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", static_cast<unsigned>(prefix.value[i]));
    out += (out.empty() ? "" : ".") + std::string(byte);
  }
  return out;
}

}  // namespace

std::string discovery_server_profile(const Network& network) {
  // With every interface, Fast DDS would send to its local clients through
  // 127.0.0.1 (a local address is reached over loopback), which their
  // transport, limited to the graph's address, never hears.
  eprosima::fastrtps::rtps::GuidPrefix_t prefix;
  eprosima::fastdds::rtps::get_server_client_default_guidPrefix(0, prefix);
  const std::string& address = network.discovery_server_address;
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
         "  <profiles>\n"
         "    <transport_descriptors>\n"
         "      <transport_descriptor>\n"
         "        <transport_id>ddsbot_udp</transport_id>\n"
         "        <type>UDPv4</type>\n"
         "        <interfaceWhiteList><address>" +
         address +
         "</address></interfaceWhiteList>\n"
         "      </transport_descriptor>\n"
         "    </transport_descriptors>\n"
         "    <participant profile_name=\"ddsbot_discovery_server\" is_default_profile=\"true\">\n"
         "      <rtps>\n"
         "        <prefix>" +
         prefix_text(prefix) +
         "</prefix>\n"
         "        <userTransports><transport_id>ddsbot_udp</transport_id></userTransports>\n"
         "        <useBuiltinTransports>false</useBuiltinTransports>\n"
         "        <builtin>\n"
         "          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol>"
         "</discovery_config>\n"
         "          <metatrafficUnicastLocatorList><locator><udpv4><address>" +
         address + "</address><port>" + std::to_string(network.discovery_server_port) +
         "</port></udpv4></locator></metatrafficUnicastLocatorList>\n"
         "        </builtin>\n"
         "      </rtps>\n"
         "    </participant>\n"
         "  </profiles>\n"
         "</dds>\n";
}

}  // namespace ddsbot::dds
