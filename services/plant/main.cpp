// ddsbot-plant: the simulated robot, standing in for the serial hardware gateway.
#include "ddsbot_node/service_main.hpp"
#include "plant_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-plant: simulated wheels, encoders and ground truth", "plant");
  return service.run(argc, argv, [](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    return std::make_unique<ddsbot::plant::PlantNode>(
        ddsbot::plant::plant_params(config, io.context()), io);
  });
}
