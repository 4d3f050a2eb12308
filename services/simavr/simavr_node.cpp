// SPDX-License-Identifier: GPL-3.0-or-later
#include "simavr_node.hpp"

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/pty_link.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::simavr {

namespace {
const char* const kTraceHeader =
    "t_s,left_pwm,right_pwm,left_counts,right_counts,left_true_rad_s,right_true_rad_s,"
    "watchdog,command_seq,sim_s";
}

SimavrNode::SimavrNode(const SimulationOptions& options, NodeIo& io)
    : truth_writer_(
          io.writer<msg::Pose2DPubSubType>(topics::kGroundTruth, dds::Writers::exclusive)),
      port_(options.port) {
  // Asked only for its topics: no board, no port, no claim.
  if (io.context().describe_only) return;
  claim_ = std::make_unique<PathClaim>(kPortClaim, options.port);
  // Before anything runs: a path that is not ours is refused with exit 2.
  if (!claim_->claimed()) {
    throw ConfigRefused("hardware.port " + port_ +
                        ": another simulated Uno (ddsbot-simavr) runs on this port");
  }
  const PtyLinkCheck there = check_pty_link(port_);
  if (there.state == PtyLinkState::not_a_link) {
    throw ConfigRefused("hardware.port " + port_ +
                        ": the simulated Uno links its serial port there, but " + there.why +
                        "; choose a path of its own (such as /tmp/ddsbot-simavr-uno)");
  }
  io.wake_on(wake_);
  simulation_ = std::make_unique<UnoSimulation>(options, io.trace(kTraceHeader), wake_);
}

bool SimavrNode::ready() {
  wake_.set_trigger_value(false);
  return simulation_->running();
}

std::string SimavrNode::status_detail() const {
  return "ATmega328P at 16 MHz, serial port " + port_;
}

Verdict SimavrNode::react(Clock::time_point) {
  wake_.set_trigger_value(false);
  for (const TruthSample& sample : simulation_->take_truth()) {
    msg::Pose2D truth = convert::to_msg(sample.pose, 0.0, 0.0, sample.seq, sample.stamp_ns);
    truth_writer_.write(truth);
  }
  return Verdict::carry_on();
}

void SimavrNode::shutdown() { simulation_->stop(); }

std::vector<std::string> SimavrNode::report() const { return simulation_->report(); }

}  // namespace ddsbot::simavr
