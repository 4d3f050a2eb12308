// How each decoded ROS 2 message becomes CSV rows. Column names are the
// headers below; times are nanoseconds, angles radians, lengths metres.
#pragma once

#include <cstdint>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "line_file.hpp"
#include "ros2_interfaces.h"

namespace ros2_probe {

extern const char* const odom_csv_header;
extern const char* const tf_csv_header;
extern const char* const joint_states_csv_header;
extern const char* const diagnostics_csv_header;
extern const char* const discovery_info_csv_header;

// One row per sample.
void write_odom_rows(const nav_msgs::msg::dds_::Odometry_& odom,
                     const eprosima::fastdds::dds::SampleInfo& info, std::int64_t arrival_ns,
                     LineFile& csv);
// One row per transform (tf and tf_static).
void write_tf_rows(const tf2_msgs::msg::dds_::TFMessage_& tf,
                   const eprosima::fastdds::dds::SampleInfo& info, std::int64_t arrival_ns,
                   LineFile& csv);
// One row per sample, the arrays joined with '|'.
void write_joint_state_rows(const sensor_msgs::msg::dds_::JointState_& joints,
                            const eprosima::fastdds::dds::SampleInfo& info, std::int64_t arrival_ns,
                            LineFile& csv);
// One row per status; its values as key=value joined with '|'.
void write_diagnostics_rows(const diagnostic_msgs::msg::dds_::DiagnosticArray_& diagnostics,
                            const eprosima::fastdds::dds::SampleInfo& info, std::int64_t arrival_ns,
                            LineFile& csv);
// One row per node entry; GIDs as 32 hex digits, joined with '|'.
void write_discovery_info_rows(const rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_& entities,
                               const eprosima::fastdds::dds::SampleInfo& info,
                               std::int64_t arrival_ns, LineFile& csv);

}  // namespace ros2_probe
