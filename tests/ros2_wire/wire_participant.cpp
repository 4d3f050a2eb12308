#include "wire_participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <memory>

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// 127.0.0.1 with port 0: Fast DDS fills in the well-known ports itself.
rtps::Locator_t loopback_locator() {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(locator, 127, 0, 0, 1);
  locator.port = 0;
  return locator;
}

// What ROS 2's rmw_fastrtps does for ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST:
// UDP on loopback only, unicast discovery towards the first 32 participant
// ports of 127.0.0.1, no multicast.
void restrict_to_localhost(dds::DomainParticipantQos& qos,
                           eprosima::fastdds::rtps::UDPv4TransportDescriptor& udp) {
  udp.interfaceWhiteList.emplace_back("127.0.0.1");
  udp.maxInitialPeersRange = 32;
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.push_back(loopback_locator());
  builtin.initialPeersList.push_back(loopback_locator());
  qos.wire_protocol().default_unicast_locator_list.push_back(loopback_locator());
}

}  // namespace

dds::DomainParticipant* create_disabled_participant(std::uint32_t domain_id,
                                                    const std::string& name, bool localhost_only,
                                                    dds::DomainParticipantListener* listener) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantFactoryQos factory_qos;
  factory->get_qos(factory_qos);
  factory_qos.entity_factory().autoenable_created_entities = false;
  factory->set_qos(factory_qos);

  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  if (localhost_only) {
    restrict_to_localhost(qos, *udp);
  }
  qos.transport().user_transports.push_back(udp);
  // The listener takes discovery callbacks only (they ignore the mask):
  // no data events, which would otherwise be consumed before the WaitSet.
  return factory->create_participant(static_cast<dds::DomainId_t>(domain_id), qos, listener,
                                     dds::StatusMask::none());
}

dds::DataReaderQos volatile_reader_qos(std::int32_t depth) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.data_sharing().off();
  return qos;
}

dds::DataReaderQos latched_reader_qos() {
  dds::DataReaderQos qos = volatile_reader_qos(1);
  qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  return qos;
}

dds::DataReaderQos raw_reader_qos(std::int32_t depth) {
  dds::DataReaderQos qos = volatile_reader_qos(depth);
  qos.endpoint().history_memory_policy = rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  return qos;
}

dds::DataWriterQos cmd_vel_writer_qos() {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  qos.data_sharing().off();
  return qos;
}

}  // namespace ros2_probe
