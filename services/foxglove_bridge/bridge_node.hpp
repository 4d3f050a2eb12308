// The Foxglove bridge: every topic of the run, as the recorder taps it (the
// samples' CDR bytes, each topic a channel with its IDL schema), forwarded
// to every WebSocket client subscribed to it; and what Foxglove's 3D panel
// draws (the robot's frames and outline, in its JSON schemas). Clients may
// drive (the body command only, with bridge.allow_drive) and read every
// effective parameter. The graph never waits for a client (ws_server.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/GuardCondition.hpp>

#include "ddsbot_config/config.hpp"
#include "ddsbot_core/rate_limiter.hpp"
#include "ddsbot_foxglove/session.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/topic_tap.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/ParameterPubSubTypes.h"
#include "scene_messages.hpp"
#include "ws_server.hpp"

namespace ddsbot::bridge {

struct BridgeParams {
  config::BridgeSection bridge;
  std::vector<foxglove::Parameter> parameters;  // the effective config, key by key
  RobotOutline robot;
  bool lockstep = false;  // the clock's message time is the run's time (capability "time")
  // Part of a lockstep graph: the per-tick topics come in the services'
  // live batches (ddsbot/live/batch, NodeIo::batch_for_live_view).
  bool from_batches = false;
  std::string page_html;
};

// The JSON channels' ids come after the tapped topics'.
inline constexpr std::uint32_t kFirstJsonChannel = 1000;
inline constexpr const char* kTransformTopic = "ddsbot/foxglove/tf";
inline constexpr const char* kSceneTopic = "ddsbot/foxglove/scene";

class BridgeNode final : public Node, private foxglove::Host {
 public:
  BridgeNode(BridgeParams params, NodeIo& io);
  ~BridgeNode() override;

  Wake wake() const override { return Wake::batched; }
  // In lockstep, samples wake the bridge at most every 20 ms, as often as a
  // screen shows a new picture: the run goes many times faster than real
  // time, and the clients get each channel thinned to bridge.max_rate_hz
  // anyway. A client's command or parameter wakes it at once (wake_). In
  // real time, every arrival: a frame waits for nothing.
  Clock::duration react_interval() const override {
    return params_.lockstep ? kLockstepReactInterval : Clock::duration::zero();
  }
  static constexpr std::chrono::milliseconds kLockstepReactInterval{20};
  Verdict start(Clock::time_point now) override;
  Verdict react(Clock::time_point now) override;
  std::optional<Clock::time_point> deadline() const override;
  void shutdown() override;
  std::string status_detail() const override;
  std::vector<std::string> report() const override;

  // The channels a client is offered (tests).
  const std::vector<foxglove::ServerChannel>& channels() const { return channels_; }

 private:
  // foxglove::Host, called on the server's thread.
  std::vector<foxglove::Parameter> parameters(const std::vector<std::string>& names) const override;
  std::string set_parameter(const foxglove::Parameter& parameter) override;
  std::string publish(const std::string& topic, const std::string& encoding,
                      const std::string& payload) override;

  // now_ns: the steady clock, for bridge.max_rate_hz.
  void forward(const TappedSample& sample, std::uint64_t log_time_ns, std::int64_t now_ns);
  void publish_scene(std::uint64_t log_time_ns);
  void drive();

  BridgeParams params_;
  NodeIo& io_;
  std::unique_ptr<TopicTap> tap_;
  std::vector<foxglove::ServerChannel> channels_;
  std::unique_ptr<WsServer> server_;
  std::optional<Output<msg::BodyCommandPubSubType>> body_;
  eprosima::fastdds::dds::GuardCondition wake_;
  std::mutex inbox_mutex_;
  std::vector<msg::BodyCommand> inbox_;  // from clients, for the node's thread
  std::vector<foxglove::Parameter> changes_inbox_;  // setParameters, for the node's thread
  Output<msg::ParameterChangePubSubType> changes_;
  std::uint64_t change_seq_ = 0;
  mutable std::mutex parameters_mutex_;  // params_.parameters: the server's thread reads them
  std::int64_t newest_stamp_ns_ = 0;     // message time: the newest wheel state's
  std::int64_t time_sent_ns_ = 0;        // the newest the clients were sent (lockstep's time)
  std::uint64_t body_seq_ = 0;
  std::uint64_t forwarded_ = 0;
  // bridge.max_rate_hz: one per tapped topic, and one per frame's transform.
  std::vector<core::RateLimiter> rates_;
  core::RateLimiter odometry_frame_rate_{0.0, 1.0};
  core::RateLimiter truth_frame_rate_{0.0, 1.0};
  std::uint64_t thinned_ = 0;  // samples the rate kept from the clients
  std::uint64_t driven_ = 0;
  Clock::time_point next_scene_{};
  CsvTrace trace_;  // one row at the end: what the clients got, and lost
  std::int64_t wall_offset_ns_ = 0;  // steady -> wall clock, for the frames' log times
  std::size_t left_state_ = 0, right_state_ = 0, odometry_ = 0, truth_ = 0, change_ = 0;  // tap indexes
  std::size_t digest_ = static_cast<std::size_t>(-1);
};

}  // namespace ddsbot::bridge
