// ddsbot-foxglove-bridge: the run, live, over Foxglove's WebSocket protocol,
// and the live page at http://ADDRESS:PORT/.
#include "bridge_node.hpp"
#include "config_parameters.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_node/service_main.hpp"
#include "live_page.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-foxglove-bridge: every topic of the run to Foxglove (ws://127.0.0.1:8765 by "
      "default, bridge.address and bridge.port) and the live page in a browser; drives the "
      "robot from a client only with bridge.allow_drive",
      "bridge");
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    ddsbot::bridge::BridgeParams params;
    params.bridge = config.bridge;
    params.parameters = ddsbot::bridge::config_parameters(ddsbot::config::to_yaml(config));
    params.robot = {config.robot.wheel_radius_m, config.robot.wheel_base_m};
    params.lockstep = config.lockstep();
    params.from_batches = io.live_batches();
    params.page_html = ddsbot::bridge::live_page_html();
    return std::make_unique<ddsbot::bridge::BridgeNode>(std::move(params), io);
  });
}
