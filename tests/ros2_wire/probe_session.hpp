// One run of the probe: its DDS entities, its captures and its output files.
//
// Two participants: the decoding readers live in the main one, the raw
// readers in a second one, because a participant can hold a topic once and a
// type name once, and the raw readers must use ROS 2's type names with a type
// of their own.
#pragma once

#include <atomic>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <memory>
#include <vector>

#include "captures.hpp"
#include "cmd_vel_publisher.hpp"
#include "discovery_log.hpp"
#include "probe_options.hpp"
#include "reader_thread.hpp"

namespace ros2_probe {

class ProbeSession {
 public:
  explicit ProbeSession(ProbeOptions options);
  ~ProbeSession();
  ProbeSession(const ProbeSession&) = delete;
  ProbeSession& operator=(const ProbeSession&) = delete;

  // Creates every entity and the ready file; false (with a message on
  // stderr) when something could not be created.
  bool start();
  // Publishes cmd_vel on schedule until stop_requested or the duration ends.
  void run_until(const std::atomic<bool>& stop_requested);
  // Zero twist, last samples, summary.json.
  void finish();

 private:
  bool create_participants();
  bool create_typed_captures();
  bool create_raw_captures();
  bool create_cmd_vel_publisher();
  bool write_ready_file() const;
  bool write_summary() const;
  void delete_participants();

  ProbeOptions options_;
  DiscoveryLog discovery_log_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::DomainParticipant* raw_participant_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Subscriber* raw_subscriber_ = nullptr;
  std::vector<std::unique_ptr<Capture>> captures_;  // typed first, in summary order
  std::unique_ptr<CmdVelPublisher> cmd_vel_;
  std::unique_ptr<ReaderThread> reader_thread_;
};

}  // namespace ros2_probe
