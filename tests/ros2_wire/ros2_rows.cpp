#include "ros2_rows.hpp"

#include <string>
#include <vector>

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;

const char* const odom_csv_header =
    "arrival_ns,source_ns,sec,nanosec,frame_id,child_frame_id,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,"
    "pose_cov_0,pose_cov_7,pose_cov_14,pose_cov_21,pose_cov_28,pose_cov_35,"
    "twist_cov_0,twist_cov_7,twist_cov_35";
const char* const tf_csv_header =
    "arrival_ns,sec,nanosec,frame_id,child_frame_id,tx,ty,tz,qx,qy,qz,qw";
const char* const joint_states_csv_header =
    "arrival_ns,sec,nanosec,frame_id,names,positions,velocities,efforts";
const char* const diagnostics_csv_header =
    "arrival_ns,sec,nanosec,level,name,message,hardware_id,values";
const char* const discovery_info_csv_header =
    "arrival_ns,participant_gid,node_namespace,node_name,reader_gids,writer_gids";

namespace {

void add_stamp(CsvRow& row, const builtin_interfaces::msg::dds_::Time_& stamp) {
  row.integer(stamp.sec()).unsigned_integer(stamp.nanosec());
}

// sec, nanosec, frame_id
void add_header(CsvRow& row, const std_msgs::msg::dds_::Header_& header) {
  add_stamp(row, header.stamp());
  row.text(header.frame_id());
}

void add_quaternion(CsvRow& row, const geometry_msgs::msg::dds_::Quaternion_& q) {
  row.real(q.x()).real(q.y()).real(q.z()).real(q.w());
}

std::string join_reals(const std::vector<double>& values) {
  std::vector<std::string> texts;
  texts.reserve(values.size());
  for (double value : values) {
    texts.push_back(format_real(value));
  }
  return join(texts, '|');
}

std::string gid_hex(const rmw_dds_common::msg::dds_::Gid_& gid) {
  return hex_bytes(gid.data().data(), gid.data().size());
}

std::string join_gids(const std::vector<rmw_dds_common::msg::dds_::Gid_>& gids) {
  std::vector<std::string> texts;
  texts.reserve(gids.size());
  for (const auto& gid : gids) {
    texts.push_back(gid_hex(gid));
  }
  return join(texts, '|');
}

}  // namespace

void write_odom_rows(const nav_msgs::msg::dds_::Odometry_& odom, const dds::SampleInfo& info,
                     std::int64_t arrival_ns, LineFile& csv) {
  CsvRow row;
  row.integer(arrival_ns).integer(info.source_timestamp.to_ns());
  add_header(row, odom.header());
  row.text(odom.child_frame_id());
  const auto& pose = odom.pose().pose();
  row.real(pose.position().x()).real(pose.position().y()).real(pose.position().z());
  add_quaternion(row, pose.orientation());
  const auto& twist = odom.twist().twist();
  row.real(twist.linear().x()).real(twist.linear().y()).real(twist.linear().z());
  row.real(twist.angular().x()).real(twist.angular().y()).real(twist.angular().z());
  // The diagonal of the 6x6 row-major pose covariance: x y z roll pitch yaw.
  for (std::size_t i : {0u, 7u, 14u, 21u, 28u, 35u}) {
    row.real(odom.pose().covariance()[i]);
  }
  for (std::size_t i : {0u, 7u, 35u}) {  // vx, vy, wz: what a planar robot reports
    row.real(odom.twist().covariance()[i]);
  }
  csv.write_line(row.str());
}

void write_tf_rows(const tf2_msgs::msg::dds_::TFMessage_& tf, const dds::SampleInfo& /*info*/,
                   std::int64_t arrival_ns, LineFile& csv) {
  for (const auto& transform : tf.transforms()) {
    CsvRow row;
    row.integer(arrival_ns);
    add_header(row, transform.header());
    row.text(transform.child_frame_id());
    const auto& t = transform.transform().translation();
    row.real(t.x()).real(t.y()).real(t.z());
    add_quaternion(row, transform.transform().rotation());
    csv.write_line(row.str());
  }
}

void write_joint_state_rows(const sensor_msgs::msg::dds_::JointState_& joints,
                            const dds::SampleInfo& /*info*/, std::int64_t arrival_ns,
                            LineFile& csv) {
  CsvRow row;
  row.integer(arrival_ns);
  add_header(row, joints.header());
  row.text(join(joints.name(), '|'))
      .text(join_reals(joints.position()))
      .text(join_reals(joints.velocity()))
      .text(join_reals(joints.effort()));
  csv.write_line(row.str());
}

void write_diagnostics_rows(const diagnostic_msgs::msg::dds_::DiagnosticArray_& diagnostics,
                            const dds::SampleInfo& /*info*/, std::int64_t arrival_ns,
                            LineFile& csv) {
  for (const auto& status : diagnostics.status()) {
    std::vector<std::string> values;
    for (const auto& key_value : status.values()) {
      values.push_back(key_value.key() + "=" + key_value.value());
    }
    CsvRow row;
    row.integer(arrival_ns);
    add_stamp(row, diagnostics.header().stamp());
    row.unsigned_integer(status.level())
        .text(status.name())
        .text(status.message())
        .text(status.hardware_id())
        .text(join(values, '|'));
    csv.write_line(row.str());
  }
}

void write_discovery_info_rows(const rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_& entities,
                               const dds::SampleInfo& /*info*/, std::int64_t arrival_ns,
                               LineFile& csv) {
  for (const auto& node : entities.node_entities_info_seq()) {
    CsvRow row;
    row.integer(arrival_ns)
        .text(gid_hex(entities.gid()))
        .text(node.node_namespace().to_string())
        .text(node.node_name().to_string())
        .text(join_gids(node.reader_gid_seq()))
        .text(join_gids(node.writer_gid_seq()));
    csv.write_line(row.str());
  }
}

}  // namespace ros2_probe
