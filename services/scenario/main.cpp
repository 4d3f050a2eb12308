// ddsbot-scenario: publishes setpoints and body commands on the config's schedule.
#include <exception>

#include "ddsbot_common/log.hpp"
#include "ddsbot_common/service_main.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "scenario_node.hpp"

int main(int argc, char** argv) {
  ddsbot::dds::ShutdownSignal shutdown;
  ddsbot::ServiceMain service("ddsbot-scenario: setpoints and body commands on a schedule",
                              "scenario");
  if (auto code = service.start(argc, argv)) return *code;
  try {
    ddsbot::dds::Participant participant(service.domain_id(), service.name());
    ddsbot::scenario::ScenarioNode node(service.config(), service.name(), participant, shutdown);
    return node.run();
  } catch (const std::exception& e) {
    ddsbot::log::error("%s", e.what());
    return ddsbot::kExitRuntimeError;
  }
}
