#include "ddsbot_dds/qos.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <cstdint>
#include <memory>

namespace ddsbot::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

// Enough well-known ports to reach every participant of one graph on one host:
// each process takes the next free participant id.
constexpr std::uint32_t kMaxParticipantsPerHost = 32;
constexpr std::uint32_t kReceiveBufferBytes = 4u << 20;
constexpr std::uint32_t kShmPortQueueMessages = 4096;
// A late joiner learns each service's latest states, READY among them.
constexpr int kStatusWriterDepth = 8;
// Keep-last counts per instance, and the status topic has one instance for all
// its writers: the reader must hold a burst from every service at once, or a
// joiner's backlog pushes an earlier READY out before it is taken.
constexpr int kStatusReaderDepth = 256;  // within the default 400 samples per instance
// The batch topic too has one instance for all its writers: the reader holds
// a few of every service's at once.
constexpr int kBatchReaderDepth = 64;

Locator_t locator_at(const std::string& address) {
  Locator_t locator;
  IPLocator::setIPv4(locator, address);
  locator.port = 0;  // 0: Fast DDS fills in the well-known port for our participant id
  return locator;
}

template <typename Qos>
void apply_channel(Qos& qos, Channel channel, int status_depth, int batch_depth) {
  const bool best_effort = channel == Channel::latest || channel == Channel::batch_best_effort;
  qos.reliability().kind =
      best_effort ? fdds::BEST_EFFORT_RELIABILITY_QOS : fdds::RELIABLE_RELIABILITY_QOS;
  if (channel == Channel::batch_best_effort) channel = Channel::batch;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().depth = channel == Channel::status  ? status_depth
                        : channel == Channel::batch ? batch_depth
                                                    : kStreamDepth;
  if (channel == Channel::batch) {
    qos.endpoint().history_memory_policy =
        eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  }
}

// Fast DDS's built-in DDS Security plugins, as the OMG specification names
// them: PKI-DH authentication, permissions access control, AES-GCM-GMAC
// cryptography.
void add_security(fdds::DomainParticipantQos& qos, const SecurityFiles& files) {
  auto& properties = qos.properties().properties();
  const auto set = [&](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  const auto file = [](const std::string& path) { return "file://" + path; };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", file(files.ca_certificate));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(files.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", file(files.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(files.ca_certificate));
  set("dds.sec.access.builtin.Access-Permissions.governance", file(files.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", file(files.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

// Announce a little faster than the default so a graph matches quickly, and
// keep announcing every 250 ms (default 3 s): a participant that missed the
// first announcements, such as a restarted service on a busy machine, then
// matches within a fraction of a second. The lease: see kDiscoveryLeaseS.
void apply_discovery_timing(eprosima::fastrtps::rtps::BuiltinAttributes& builtin) {
  builtin.discovery_config.initial_announcements.count = 5;
  builtin.discovery_config.initial_announcements.period = {0, 50'000'000};
  builtin.discovery_config.leaseDuration_announcementperiod = {0, 250'000'000};
  builtin.discovery_config.leaseDuration = {kDiscoveryLeaseS, 0};
}

// UDP on network.address only, with unicast discovery among the peers or
// through the discovery server.
void add_udp(fdds::DomainParticipantQos& qos, const Network& network) {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back(network.address);
  udp->maxInitialPeersRange = kMaxParticipantsPerHost;
  // The kernel's default (212992 bytes, ~200 small datagrams) overflows when
  // a busy machine leaves a receive thread unscheduled for a few ms of a fast
  // lockstep run; a reliable reader's repair then comes too late for a
  // keep-last writer. Linux caps this at net.core.rmem_max (docs/architecture.md).
  udp->receiveBufferSize = kReceiveBufferBytes;
  qos.transport().user_transports.push_back(udp);

  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(locator_at(network.address));
  builtin.initialPeersList.clear();
  builtin.initialPeersList.push_back(locator_at(network.address));
  for (const std::string& peer : network.peers) {
    if (peer != network.address) builtin.initialPeersList.push_back(locator_at(peer));
  }
  qos.wire_protocol().default_unicast_locator_list.clear();
  // With shared memory the user data's locators are left to Fast DDS: one
  // of each transport (UDP only on network.address, by its whitelist).
  if (!network.shared_memory) {
    qos.wire_protocol().default_unicast_locator_list.push_back(locator_at(network.address));
  }
  if (network.discovery_server_port > 0) {
    // A client of `fastdds discovery -i 0`: the server introduces everyone,
    // so no participant needs to know another's address.
    builtin.discovery_config.discoveryProtocol =
        eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
    Locator_t locator = locator_at(network.discovery_server_address);
    locator.port = static_cast<std::uint32_t>(network.discovery_server_port);
    server.metatrafficUnicastLocatorList.push_back(locator);
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
    builtin.initialPeersList.clear();
  }
}

}  // namespace

fdds::DomainParticipantQos participant_qos(const std::string& name, const Network& network) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  // Shared memory alone keeps Fast DDS's own locators for it, discovery and
  // data alike.
  if (!network.shared_memory_only) add_udp(qos, network);
  if (network.shared_memory) {
    // Its default segment (512 KiB) holds the graph's small samples many
    // times over; a port queue the kernel's receive buffer's size in
    // messages rides out a receive thread left unscheduled, as UDP's buffer does.
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->port_queue_capacity(kShmPortQueueMessages);
    qos.transport().user_transports.push_back(shm);
  }
  apply_discovery_timing(qos.wire_protocol().builtin);
  if (network.security) add_security(qos, *network.security);
  return qos;
}

constexpr std::uint32_t kHeartbeatPeriodNs = 20'000'000;

fdds::DataWriterQos writer_qos(Channel channel) {
  // Writers are reliable on every channel: a reader chooses.
  if (channel == Channel::latest) channel = Channel::stream;
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply_channel(qos, channel, kStatusWriterDepth, kBatchDepth);
  qos.data_sharing().off();  // data sharing would map segments in /dev/shm
  // A reliable writer learns that its samples arrived only from the answer
  // to its heartbeat: the end of every run (the plant's last ticks, each
  // service's last samples and status) waits about a period for it, once
  // per writer. 20 ms rather than 100 keeps that short for many short runs
  // (ddsbot sweep); a heartbeat goes only while samples are unacknowledged,
  // so 50 a second per writer is little beside a lockstep graph's thousands.
  qos.reliable_writer_qos().times.heartbeatPeriod = {0, kHeartbeatPeriodNs};
  return qos;
}

fdds::DataReaderQos reader_qos(Channel channel) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply_channel(qos, channel, kStatusReaderDepth, kBatchReaderDepth);
  qos.data_sharing().off();
  return qos;
}

namespace {

constexpr int kRos2DefaultDepth = 10;  // rmw_qos_profile_default
constexpr int kRos2LatchedDepth = 1;

template <typename Qos>
void apply_ros2_profile(Qos& qos, Ros2Profile profile) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  const bool latched = profile == Ros2Profile::latched;
  qos.durability().kind =
      latched ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().depth = latched ? kRos2LatchedDepth : kRos2DefaultDepth;
  qos.data_sharing().off();
  // ROS 2's messages have unbounded strings and sequences: samples are
  // allocated as big as they come, as rmw_fastrtps does.
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

}  // namespace

fdds::DomainParticipantQos ros2_participant_qos(const std::string& name, bool localhost_only) {
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  const std::string enclave = "enclave=/;";
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(enclave.begin(), enclave.end()));
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  qos.transport().use_builtin_transports = false;
  if (localhost_only) {
    const std::string loopback = "127.0.0.1";
    udp->interfaceWhiteList.push_back(loopback);
    udp->maxInitialPeersRange = kMaxParticipantsPerHost;
    auto& builtin = qos.wire_protocol().builtin;
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(locator_at(loopback));
    builtin.initialPeersList.clear();
    builtin.initialPeersList.push_back(locator_at(loopback));
    qos.wire_protocol().default_unicast_locator_list.clear();
    qos.wire_protocol().default_unicast_locator_list.push_back(locator_at(loopback));
  }
  qos.transport().user_transports.push_back(udp);
  // Announced quickly at start, as the graph's are, so that a ROS 2 tool
  // started at the same time matches within a fraction of a second instead
  // of at the next announcement (3 s by default).
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.initial_announcements.count = 5;
  discovery.initial_announcements.period = {0, 50'000'000};
  return qos;
}

fdds::DataWriterQos ros2_writer_qos(Ros2Profile profile) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply_ros2_profile(qos, profile);
  return qos;
}

fdds::DataReaderQos ros2_reader_qos(Ros2Profile profile) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply_ros2_profile(qos, profile);
  return qos;
}

}  // namespace ddsbot::dds
