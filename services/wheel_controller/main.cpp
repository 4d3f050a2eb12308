// ddsbot-wheel-controller: one wheel's velocity controller (one process per wheel).
#include "controller_node.hpp"
#include "ddsbot_node/service_main.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-wheel-controller: one wheel's velocity controller",
                              "controller");
  std::string wheel;
  service.cli()
      .add_option("-w,--wheel", wheel, "which wheel this process controls")
      ->required()
      ->check(CLI::IsMember({"left", "right"}));
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    ddsbot::controller::ControllerParams params;
    params.robot = config.robot;
    params.settings = config.controller;
    // Edge timing measures better, where edges are timed: on the hardware.
    if (params.settings.velocity_estimator == ddsbot::core::VelocityEstimatorKind::automatic) {
      params.settings.velocity_estimator = config.mode == ddsbot::config::Mode::hardware
                                               ? ddsbot::core::VelocityEstimatorKind::edge_timing
                                               : ddsbot::core::VelocityEstimatorKind::difference;
    }
    params.side = wheel == "left" ? ddsbot::core::Side::left : ddsbot::core::Side::right;
    // Only the lockstep plant waits for every answer; real hardware never does.
    params.wait_for_reference = config.lockstep();
    // The lockstep scenario sends its references ahead (Scenario.idl).
    params.references_ahead = config.lockstep();
    params.launch_changes = io.context().launch_changes;
    return std::make_unique<ddsbot::controller::ControllerNode>(params, io);
  });
}
