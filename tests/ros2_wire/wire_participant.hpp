// The probe's DomainParticipants and the QoS of its endpoints, set up as a
// ROS 2 node on Fast DDS would be, but over UDPv4 only: no shared memory, so
// the probe leaves nothing in /dev/shm and sees exactly what crosses the wire.
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

namespace ros2_probe {

// Created disabled, so that its GUID is known (and ignored by the discovery
// log) before it discovers anyone; enable it with enable().
eprosima::fastdds::dds::DomainParticipant* create_disabled_participant(
    std::uint32_t domain_id, const std::string& name, bool localhost_only,
    eprosima::fastdds::dds::DomainParticipantListener* listener);

// Reliable, volatile, keep last depth; data sharing off (it would use /dev/shm).
eprosima::fastdds::dds::DataReaderQos volatile_reader_qos(std::int32_t depth);
// Reliable, transient local, keep last 1: tf_static and ros_discovery_info,
// where a late joiner must still get the latched sample.
eprosima::fastdds::dds::DataReaderQos latched_reader_qos();
// Volatile reader whose history allocates on demand, for the raw readers
// whose 64 KiB maximum sample would otherwise be preallocated many times.
eprosima::fastdds::dds::DataReaderQos raw_reader_qos(std::int32_t depth);
// cmd_vel: reliable, volatile, keep last 10.
eprosima::fastdds::dds::DataWriterQos cmd_vel_writer_qos();

}  // namespace ros2_probe
