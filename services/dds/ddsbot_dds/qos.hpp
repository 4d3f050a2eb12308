// Every QoS decision of ddsbot, in one place.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

#include "ddsbot_dds/network.hpp"

namespace ddsbot::dds {

enum class Channel {
  // The samples of every tick on the control path (wheel states, commands,
  // setpoints, body commands): best effort. A sample late is a sample
  // superseded by the next tick's, and a reliable writer costs an extra
  // wake-up of Fast DDS's event thread per write plus the acknowledgements:
  // 33 % of a lockstep tick, measured. A loss on the wire is repaired by
  // lockstep itself (the plant re-sends a tick left unanswered, see
  // PlantNode) and in real time ends as 0 V (a stale command).
  sample,
  // Odometry, ground truth, the launcher's tick digests, link health:
  // reliable, and kept for late joiners.
  stream,
  // Status and heartbeats: reliable; a late joiner gets each writer's last few.
  status,
};

// Participants talk over UDP on one interface only (the loopback one unless
// the graph spans hosts), with unicast discovery: no multicast leaves the
// machine, and, unlike the shared-memory transport, a killed process leaves
// no segments behind in /dev/shm.
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const std::string& name,
                                                             const Network& network = {});
eprosima::fastdds::dds::DataWriterQos writer_qos(Channel channel);
eprosima::fastdds::dds::DataReaderQos reader_qos(Channel channel);

// Samples of history a stream writer keeps: 1 s at 100 Hz.
inline constexpr int kStreamDepth = 100;

// How long a silent participant is still believed alive. A process stopped
// for longer (Ctrl-Z) may be dropped by peers that resume before it, while it
// keeps them: Fast DDS then never matches the two again. So the lease is
// long enough for a pause at the terminal, and a killed service is
// forgotten within it.
inline constexpr int kDiscoveryLeaseS = 10;

}  // namespace ddsbot::dds
