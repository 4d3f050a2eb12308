// Every QoS decision of ddsbot, in one place.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

#include "ddsbot_dds/network.hpp"

namespace ddsbot::dds {

enum class Channel {
  // Every topic's writers, and the readers that must see every sample
  // (odometry, the recorder, the launcher): reliable,
  // and kept for late joiners.
  stream,
  // Readers on the control path that need only the newest sample: the
  // controllers' states and references, the plant's or gateway's commands,
  // the scenario's clock.
  // Best effort: in real time a late sample is worthless, and a reliable
  // reader costs a wake-up of Fast DDS's event thread and acknowledgements
  // per sample (a third of a lockstep tick, measured). A loss on the wire
  // is repaired by lockstep itself (the plant re-sends a tick left
  // unanswered, see PlantNode) and in real time ends as 0 V (a stale
  // command). A best-effort reader gets no history as a late joiner.
  latest,
  // Status and heartbeats: reliable; a late joiner gets each writer's last few.
  status,
  // The recorder's batches (ddsbot/recorder/batch): reliable, a few kept, and
  // memory taken as the batches come rather than for the largest batch in
  // every slot of the history (256 samples' worth, 56 kB a slot).
  batch,
  // The same batches for a reader that may lose one: the Foxglove bridge's
  // live view. Best effort, so that the batches' writers keep no
  // acknowledgement traffic with it.
  batch_best_effort,
};

// Participants talk over UDP on one interface only (the loopback one unless
// the graph spans hosts), with unicast discovery: no multicast leaves the
// machine. With network.shared_memory (dds.transport: automatic) the user
// data between participants of one host goes over Fast DDS's shared-memory
// transport instead; a killed process then leaves its segments in /dev/shm,
// which the next launch cleans (ddsbot launch's shm_cleanup). With
// network.shared_memory_only (dds.transport: shm) there is no UDP at all:
// discovery goes over shared memory too, Fast DDS's own way.
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const std::string& name,
                                                             const Network& network = {});
eprosima::fastdds::dds::DataWriterQos writer_qos(Channel channel);
eprosima::fastdds::dds::DataReaderQos reader_qos(Channel channel);

// ROS 2's side (ddsbot-ros2): what ROS 2's own programs use, so that they
// match. Its participant talks UDP only (no shared memory: nothing is left in
// /dev/shm), on every interface with multicast discovery as ROS 2's default,
// or on the loopback one with unicast discovery as
// ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST. Its user data names the security
// enclave as ROS 2's participants do ("enclave=/;").
eprosima::fastdds::dds::DomainParticipantQos ros2_participant_qos(const std::string& name,
                                                                  bool localhost_only);
// ROS 2's profiles: the default one (reliable, volatile, keep last 10), and
// the latched one of /tf_static and ros_discovery_info (reliable, transient
// local, keep last 1).
enum class Ros2Profile { default_profile, latched };
eprosima::fastdds::dds::DataWriterQos ros2_writer_qos(Ros2Profile profile);
eprosima::fastdds::dds::DataReaderQos ros2_reader_qos(Ros2Profile profile);

// Samples of history a stream writer keeps: 1 s at 100 Hz.
inline constexpr int kStreamDepth = 100;
// Batches a batch writer keeps: the lockstep clock lets the recorder fall at
// most 150 ticks behind, at most three batches of any writer. (Its reader
// keeps more, for all the writers at once: qos.cpp.)
inline constexpr int kBatchDepth = 8;

// How long a silent participant is still believed alive. A process stopped
// for longer (Ctrl-Z) may be dropped by peers that resume before it, while it
// keeps them: Fast DDS then never matches the two again. So the lease is
// long enough for a pause at the terminal, and a killed service is
// forgotten within it.
inline constexpr int kDiscoveryLeaseS = 10;

}  // namespace ddsbot::dds
