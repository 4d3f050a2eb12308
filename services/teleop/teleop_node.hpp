// `ddsbot teleop`'s node: keys from the terminal to the body command, 20
// times a second, stamped with the newest wheel state's stamp (message
// time); the commanded and the odometry's speeds on one status line. When it
// ends, however, it sends a zero command; if it dies, the controllers'
// setpoint timeout stops the wheels.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"
#include "teleop_keys.hpp"

namespace ddsbot::teleop {

inline constexpr auto kPublishPeriod = std::chrono::milliseconds(50);

class Terminal;  // raw mode for the keys (terminal.hpp)

class TeleopNode final : public Node {
 public:
  TeleopNode(TeleopSteps steps, NodeIo& io);
  ~TeleopNode() override;

  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;
  std::optional<Clock::time_point> deadline() const override { return next_publish_; }
  void shutdown() override;

 private:
  void publish(const TeleopTwist& twist);

  TeleopSteps steps_;
  std::unique_ptr<Terminal> terminal_;
  Input<msg::WheelStatePubSubType> state_;
  Input<msg::OdometryEstimatePubSubType> odometry_;
  Output<msg::BodyCommandPubSubType> body_;
  TeleopTwist twist_;
  std::string pending_;
  std::int64_t newest_stamp_ns_ = 0;
  double measured_linear_ = 0, measured_angular_ = 0;
  std::uint64_t seq_ = 0;
  std::optional<Clock::time_point> next_publish_;
};

}  // namespace ddsbot::teleop
