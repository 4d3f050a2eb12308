// ddsbot-scenario: publishes setpoints and body commands on the config's schedule.
#include "ddsbot_node/service_main.hpp"
#include "scenario_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service("ddsbot-scenario: setpoints and body commands on a schedule",
                              "scenario");
  return service.run(argc, argv, [](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    return std::make_unique<ddsbot::scenario::ScenarioNode>(
        ddsbot::scenario::ScenarioParams{config.scenario.segments,
                                         config.robot.sample_period_ns(), config.lockstep()},
        io);
  });
}
