// ddsbot-odometry: dead reckoning from the wheel encoders.
#include "ddsbot_node/service_main.hpp"
#include "odometry_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-odometry: pose from wheel encoders", "odometry");
  return service.run(argc, argv, [](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    const bool from_tick_digests =
        config.odometry.input == ddsbot::config::OdometryInput::automatic && config.lockstep();
    return std::make_unique<ddsbot::odometry::OdometryNode>(
        ddsbot::odometry::OdometryParams{config.robot, config.odometry.method, from_tick_digests},
        io);
  });
}
