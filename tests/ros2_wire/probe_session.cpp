#include "probe_session.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>
#include <utility>

#include "raw_payload_type.hpp"
#include "ros2_interfacesPubSubTypes.h"
#include "ros2_rows.hpp"
#include "wire_participant.hpp"

namespace ros2_probe {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::int32_t typed_history_depth = 100;
constexpr std::int32_t raw_history_depth = 10;
constexpr auto poll_period = std::chrono::milliseconds(10);
constexpr double final_delivery_timeout_s = 1.0;

// Index of each typed capture in captures_, which is also the summary order.
enum TypedIndex : std::size_t {
  odom,
  tf,
  tf_static,
  joint_states,
  diagnostics,
  discovery_info,
  typed_count
};

template <typename Message, typename PubSubType>
std::unique_ptr<Capture> make_typed(dds::DomainParticipant* participant,
                                    dds::Subscriber* subscriber, const std::string& topic,
                                    const dds::DataReaderQos& qos,
                                    const std::filesystem::path& csv_path, const char* header,
                                    RowWriter<Message> write_rows) {
  dds::DataReader* reader =
      create_reader(participant, subscriber, dds::TypeSupport(new PubSubType()), topic, qos);
  if (reader == nullptr) {
    std::fprintf(stderr, "ddsbot-ros2-probe: cannot create a reader on %s\n", topic.c_str());
    return nullptr;
  }
  return std::make_unique<TypedCapture<Message>>(reader, csv_path, header, write_rows);
}

}  // namespace

ProbeSession::ProbeSession(ProbeOptions options)
    : options_(std::move(options)), discovery_log_(options_.out_dir) {}

ProbeSession::~ProbeSession() {
  if (reader_thread_) {
    reader_thread_->stop();
  }
  delete_participants();
}

bool ProbeSession::start() {
  if (!create_participants() || !create_typed_captures() || !create_raw_captures() ||
      !create_cmd_vel_publisher()) {
    return false;
  }
  std::vector<Capture*> captures;
  for (const auto& capture : captures_) {
    captures.push_back(capture.get());
  }
  reader_thread_ = std::make_unique<ReaderThread>(std::move(captures));
  return write_ready_file();
}

bool ProbeSession::create_participants() {
  // The raw participant has no listener; the main one logs discovery and
  // ignores both, so each GUID is registered before its participant is enabled.
  raw_participant_ = create_disabled_participant(options_.domain_id, "ddsbot_ros2_probe_raw",
                                                 options_.localhost_only, nullptr);
  participant_ = create_disabled_participant(options_.domain_id, "ddsbot_ros2_probe",
                                             options_.localhost_only, &discovery_log_);
  if (participant_ == nullptr || raw_participant_ == nullptr) {
    std::fprintf(stderr, "ddsbot-ros2-probe: cannot create the DDS participants\n");
    return false;
  }
  discovery_log_.ignore_prefix(raw_participant_->guid().guidPrefix);
  discovery_log_.ignore_prefix(participant_->guid().guidPrefix);
  if (raw_participant_->enable() != ReturnCode_t::RETCODE_OK ||
      participant_->enable() != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "ddsbot-ros2-probe: cannot enable the DDS participants\n");
    return false;
  }
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  raw_subscriber_ = raw_participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  return subscriber_ != nullptr && raw_subscriber_ != nullptr;
}

bool ProbeSession::create_typed_captures() {
  namespace fs = std::filesystem;
  const fs::path out(options_.out_dir);
  const std::string& ns = options_.ros_namespace;
  const dds::DataReaderQos streaming = volatile_reader_qos(typed_history_depth);
  const dds::DataReaderQos latched = latched_reader_qos();
  captures_.resize(typed_count);
  captures_[odom] =
      make_typed<nav_msgs::msg::dds_::Odometry_, nav_msgs::msg::dds_::Odometry_PubSubType>(
          participant_, subscriber_, ros_topic(ns, "odom"), streaming, out / "odom.csv",
          odom_csv_header, write_odom_rows);
  captures_[tf] =
      make_typed<tf2_msgs::msg::dds_::TFMessage_, tf2_msgs::msg::dds_::TFMessage_PubSubType>(
          participant_, subscriber_, ros_topic(ns, "tf"), streaming, out / "tf.csv", tf_csv_header,
          write_tf_rows);
  captures_[tf_static] =
      make_typed<tf2_msgs::msg::dds_::TFMessage_, tf2_msgs::msg::dds_::TFMessage_PubSubType>(
          participant_, subscriber_, ros_topic(ns, "tf_static"), latched, out / "tf_static.csv",
          tf_csv_header, write_tf_rows);
  captures_[joint_states] = make_typed<sensor_msgs::msg::dds_::JointState_,
                                       sensor_msgs::msg::dds_::JointState_PubSubType>(
      participant_, subscriber_, ros_topic(ns, "joint_states"), streaming, out / "joint_states.csv",
      joint_states_csv_header, write_joint_state_rows);
  captures_[diagnostics] = make_typed<diagnostic_msgs::msg::dds_::DiagnosticArray_,
                                      diagnostic_msgs::msg::dds_::DiagnosticArray_PubSubType>(
      participant_, subscriber_, ros_topic(ns, "diagnostics"), streaming, out / "diagnostics.csv",
      diagnostics_csv_header, write_diagnostics_rows);
  // ROS 2's graph topic is global: no rt/ prefix, no namespace.
  captures_[discovery_info] =
      make_typed<rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_,
                 rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_PubSubType>(
          participant_, subscriber_, "ros_discovery_info", latched, out / "discovery_info.csv",
          discovery_info_csv_header, write_discovery_info_rows);
  for (const auto& capture : captures_) {
    if (!capture) {
      return false;
    }
  }
  return true;
}

bool ProbeSession::create_raw_captures() {
  struct RawTopic {
    const char* ros_name;
    const char* dds_type;
    const char* file;
  };
  const RawTopic topics[] = {
      {"odom", "nav_msgs::msg::dds_::Odometry_", "raw_odom.txt"},
      {"tf", "tf2_msgs::msg::dds_::TFMessage_", "raw_tf.txt"},
      {"joint_states", "sensor_msgs::msg::dds_::JointState_", "raw_joint_states.txt"},
  };
  const std::filesystem::path out(options_.out_dir);
  for (const RawTopic& topic : topics) {
    const std::string topic_name = ros_topic(options_.ros_namespace, topic.ros_name);
    dds::DataReader* reader = create_reader(raw_participant_, raw_subscriber_,
                                            dds::TypeSupport(new RawPayloadType(topic.dds_type)),
                                            topic_name, raw_reader_qos(raw_history_depth));
    if (reader == nullptr) {
      std::fprintf(stderr, "ddsbot-ros2-probe: cannot create a raw reader on %s\n",
                   topic_name.c_str());
      return false;
    }
    captures_.push_back(std::make_unique<RawCapture>(reader, out / topic.file, options_.raw_count));
  }
  return true;
}

bool ProbeSession::create_cmd_vel_publisher() {
  if (!options_.cmd_vel) {
    return true;
  }
  dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  if (publisher != nullptr) {
    cmd_vel_ = std::make_unique<CmdVelPublisher>(participant_, publisher,
                                                 ros_topic(options_.ros_namespace, "cmd_vel"),
                                                 options_.cmd_vel_type);
  }
  if (!cmd_vel_ || !cmd_vel_->is_ready()) {
    std::fprintf(stderr, "ddsbot-ros2-probe: cannot create the cmd_vel writer\n");
    return false;
  }
  return true;
}

// Holds the probe's own GUID prefixes, so a test can tell them apart. Written
// to a temporary name first, so that its appearance means it is complete.
bool ProbeSession::write_ready_file() const {
  if (options_.ready_file.empty()) {
    return true;
  }
  const std::string temporary = options_.ready_file + ".tmp";
  {
    std::ofstream file(temporary);
    file << "participant_guid_prefix=" << guid_prefix_hex(participant_->guid().guidPrefix) << "\n"
         << "raw_participant_guid_prefix=" << guid_prefix_hex(raw_participant_->guid().guidPrefix)
         << "\n";
    if (!file) {
      std::fprintf(stderr, "ddsbot-ros2-probe: cannot write %s\n", temporary.c_str());
      return false;
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, options_.ready_file, error);
  return !error;
}

void ProbeSession::run_until(const std::atomic<bool>& stop_requested) {
  const auto start = Clock::now();
  const auto duration = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.duration_s));
  const auto cmd_vel_period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.cmd_vel_rate_hz));
  auto next_cmd_vel = start;
  std::optional<Clock::time_point> matched_at;
  while (!stop_requested.load()) {
    const auto now = Clock::now();
    if (options_.duration_s > 0.0 && now - start >= duration) {
      break;
    }
    // The crash counts from the first command a reader could get: on a
    // loaded machine discovery alone may take longer than the delay.
    if (cmd_vel_ && !matched_at && cmd_vel_->matched()) matched_at = now;
    if (options_.crash_after_s > 0.0 && matched_at &&
        std::chrono::duration<double>(now - *matched_at).count() >= options_.crash_after_s) {
      std::raise(SIGKILL);
    }
    if (cmd_vel_ && now >= next_cmd_vel) {
      cmd_vel_->publish(*options_.cmd_vel);
      // On schedule, but after a stall restart from now rather than burst.
      next_cmd_vel = now - next_cmd_vel > cmd_vel_period ? now + cmd_vel_period
                                                         : next_cmd_vel + cmd_vel_period;
    }
    std::this_thread::sleep_for(poll_period);
  }
}

void ProbeSession::finish() {
  if (cmd_vel_) {
    cmd_vel_->publish(CmdVel{});  // leave the robot stopped
    cmd_vel_->wait_delivered(final_delivery_timeout_s);
  }
  if (reader_thread_) {
    reader_thread_->stop();
  }
  write_summary();
}

bool ProbeSession::write_summary() const {
  const std::filesystem::path path = std::filesystem::path(options_.out_dir) / "summary.json";
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return false;
  }
  const auto count = [this](TypedIndex index) { return captures_.at(index)->sample_count(); };
  std::fprintf(
      file,
      "{\"odom\":%zu,\"tf\":%zu,\"tf_static\":%zu,\"joint_states\":%zu,\"diagnostics\":%zu,"
      "\"discovery_info\":%zu,\"cmd_vel_published\":%zu,\"endpoints\":%zu,\"participants\":%zu}\n",
      count(odom), count(tf), count(tf_static), count(joint_states), count(diagnostics),
      count(discovery_info), cmd_vel_ ? cmd_vel_->published_count() : std::size_t{0},
      discovery_log_.endpoint_count(), discovery_log_.participant_count());
  return std::fclose(file) == 0;
}

void ProbeSession::delete_participants() {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  for (dds::DomainParticipant** participant : {&participant_, &raw_participant_}) {
    if (*participant != nullptr) {
      (*participant)->delete_contained_entities();
      factory->delete_participant(*participant);
      *participant = nullptr;
    }
  }
}

}  // namespace ros2_probe
