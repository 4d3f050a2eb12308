// The serial link's thread: it opens the port (again and again, with
// backoff, while it is missing or after it went away), runs the Session on
// the bytes, and hands the node the samples, waking it through a
// GuardCondition. The node sends commands through it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <mutex>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ddsbot_uno_link/session.hpp"
#include "serial_port.hpp"

namespace ddsbot::gateway {

// Every value from the config (the robot file's hardware block and the
// gateway section, where the defaults are declared): none is defaulted here.
struct LinkParams {
  std::string port;
  int baud{};  // the rate to open the port at first: the firmware's boot rate
  SessionParams session;
  double reconnect_min_s{};
  double reconnect_max_s{};
};

struct LinkStatus {
  LinkState state = LinkState::closed;
  std::string why;  // the last problem, "" if none since linked
  LinkCounters counters;
  std::uint64_t reconnects = 0;  // port opened again after a loss
  bool ever_linked = false;
  double longest_outage_s = 0.0;  // from losing the link to having it again, or to now
  double outage_s = 0.0;          // down this long now, having been linked; 0 while linked
};

// What the gateway node needs of the link: the serial port's thread in the
// service, a fake in the node's unit tests.
class LinkPort {
 public:
  virtual ~LinkPort() = default;
  // The samples received since the last call; `board_reset` says whether a
  // new firmware session started before them.
  virtual std::vector<protocol::Telemetry> take_samples(bool& board_reset) = 0;
  // False while the link is not up (nothing is sent then).
  virtual bool send(const protocol::Command& command) = 0;
  virtual LinkStatus status() const = 0;
};

// A link that is never up (nothing is sent, nothing arrives): for a gateway
// built only to say its topics.
std::unique_ptr<LinkPort> idle_link();

class SerialLink final : public LinkPort {
 public:
  SerialLink(const LinkParams& params, eprosima::fastdds::dds::GuardCondition& wake);
  ~SerialLink() override;
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  std::vector<protocol::Telemetry> take_samples(bool& board_reset) override;
  bool send(const protocol::Command& command) override;
  LinkStatus status() const override;

 private:
  using Clock = std::chrono::steady_clock;
  void run();
  void try_open();
  void handle(const SessionOutput& out);
  void close_port(const std::string& why);
  // Notes the link leaving or reaching the linked state (the outage clock).
  void track_link_state();
  std::int64_t now_ns() const;

  LinkParams params_;
  eprosima::fastdds::dds::GuardCondition& wake_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;  // everything below
  Session session_;
  std::optional<SerialPort> port_;
  std::vector<protocol::Telemetry> samples_;
  bool board_reset_ = false;
  LinkStatus status_;
  Clock::time_point retry_at_{};
  double backoff_s_;
  // The rate the firmware is at: it boots at protocol::kBootBaud and switches when set
  // up. A board that kept running after the port went away is still at the
  // switched rate, so an attempt that hears nothing tries the other one next.
  int open_baud_;
  std::optional<Clock::time_point> down_since_;  // left the linked state then, not back yet
  bool was_linked_ = false;
  bool heard_ = false;                 // a valid frame since the port was opened
  Clock::time_point problem_since_{};  // the port has failed to open with status_.why
  bool problem_warned_ = false;
  std::uint64_t frames_at_open_ = 0;
  std::thread thread_;
};

}  // namespace ddsbot::gateway
