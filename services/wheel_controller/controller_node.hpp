// One wheel's velocity controller: event-driven on that wheel's state. Its
// references: the wheel's setpoints and the body commands, and in lockstep
// the scenario's references ahead (Scenario.idl), all into one tracker.
#pragma once

#include "ddsbot_config/config.hpp"
#include "ddsbot_node/csv_trace.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_core/wheel_control_loop.hpp"
#include "msg/BodyPubSubTypes.h"
#include "msg/ParameterPubSubTypes.h"
#include "msg/ScenarioPubSubTypes.h"
#include "msg/WheelPubSubTypes.h"

namespace ddsbot::controller {

// What the controller service needs, and nothing more.
struct ControllerParams {
  core::RobotParams robot;
  core::ControllerSettings settings;
  core::Side side = core::Side::left;
  bool wait_for_reference = false;  // lockstep: answer only once the reference is in
  bool references_ahead = false;    // lockstep: also read the scenario's references ahead
  // launch --set's changes to have before READY (ServiceContext::launch_changes).
  int launch_changes = 0;
};

class ControllerNode final : public Node {
 public:
  ControllerNode(const ControllerParams& params, NodeIo& io);
  Verdict react(Clock::time_point now) override;
  // Once it has every change `launch --set` wrote: the launcher writes them
  // before the run, but nothing else makes this reader match its writer
  // before the clock starts, and a change that came after its tick would
  // apply late, or, in a lockstep run shorter than the matching, never.
  bool ready() override;
  std::string status_detail() const override;

 private:
  void take_changes();
  void drain_inputs();
  void publish_ready_commands();

  core::Side side_;
  core::WheelControlLoop loop_;
  Input<msg::WheelStatePubSubType> state_reader_;
  Input<msg::WheelSetpointPubSubType> setpoint_reader_;
  Input<msg::BodyCommandPubSubType> body_reader_;
  // Live tuning: every change, reliably (a lost one would leave the wheels
  // tuned apart).
  Input<msg::ParameterChangePubSubType> change_reader_;
  Input<msg::ReferencesAheadPubSubType> ahead_reader_;
  core::ControllerSettings settings_;  // as the newest change left them
  Output<msg::WheelCommandPubSubType> command_writer_;
  CsvTrace trace_;
  std::uint64_t command_seq_ = 0;
  int launch_changes_ = 0;  // expected
  int launch_changes_taken_ = 0;
  log::Throttle zero_log_;
};

}  // namespace ddsbot::controller
