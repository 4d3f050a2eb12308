// ddsbot-serial-gateway: the Arduino's serial link as the graph's wheel states
// and commands, standing in for the plant in hardware mode.
#include <cstdint>
#include <iterator>
#include <vector>

#include "ddsbot_core/stamp.hpp"
#include "ddsbot_node/service_main.hpp"
#include "ddsbot_protocol.h"
#include "gateway_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-serial-gateway: the Arduino's serial link as DDS topics",
                              "gateway");
  std::string port;
  int baud = 0;
  service.cli().add_option("-p,--port", port,
                           "serial port (default: the robot file's hardware.port)");
  service.cli()
      .add_option("-b,--baud", baud, "baud rate (default: the robot file's hardware.baud)")
      ->check(CLI::IsMember(std::vector<std::uint32_t>(std::begin(ddsbot::protocol::kBauds),
                                                       std::end(ddsbot::protocol::kBauds))));
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    if (!config.hardware) {
      throw std::invalid_argument(
          "the robot file has no hardware: block (port, baud, wheel directions)");
    }
    ddsbot::gateway::GatewayParams params{config.robot, *config.hardware, config.gateway,
                                          std::nullopt, {}};
    for (ddsbot::core::Side side : ddsbot::core::kSides) {
      params.command_writers[side] = ddsbot::wheel_command_writers(config, side);
    }
    if (!port.empty()) params.hardware.port = port;
    if (baud != 0) params.hardware.baud = baud;
    if (io.context().clock && io.context().duration_s > 0.0) {
      params.last_tick =
          ddsbot::core::ticks_in(io.context().duration_s, config.robot.sample_period_ns());
    }
    if (io.context().describe_only) {
      // No port is opened just to say which topics the gateway has.
      return std::make_unique<ddsbot::gateway::GatewayNode>(params, io,
                                                            ddsbot::gateway::idle_link());
    }
    return std::make_unique<ddsbot::gateway::GatewayNode>(params, io);
  });
}
