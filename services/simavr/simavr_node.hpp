// SPDX-License-Identifier: GPL-3.0-or-later
// ddsbot-simavr's node: it runs the simulated Uno and publishes the true pose
// of every sample the firmware sends, on the plant's ground-truth topic.
#pragma once

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <memory>

#include "ddsbot_node/node.hpp"
#include "ddsbot_node/node_io.hpp"
#include "ddsbot_node/pty_link.hpp"
#include "msg/BodyPubSubTypes.h"
#include "uno_simulation.hpp"

namespace ddsbot::simavr {

class SimavrNode final : public Node {
 public:
  SimavrNode(const SimulationOptions& options, NodeIo& io);

  bool ready() override;
  Verdict react(Clock::time_point now) override;
  void shutdown() override;
  std::vector<std::string> report() const override;
  std::string status_detail() const override;

 private:
  eprosima::fastdds::dds::GuardCondition wake_;
  Output<msg::Pose2DPubSubType> truth_writer_;
  std::string port_;
  std::unique_ptr<PathClaim> claim_;  // held while the simulation (and its link) lives
  std::unique_ptr<UnoSimulation> simulation_;
};

}  // namespace ddsbot::simavr
