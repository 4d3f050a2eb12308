// ddsbot-plant: the simulated robot, standing in for the serial hardware gateway.
#include <exception>

#include "ddsbot_common/csv_trace.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/service_main.hpp"
#include "ddsbot_dds/participant.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "plant_node.hpp"

int main(int argc, char** argv) {
  ddsbot::dds::ShutdownSignal shutdown;
  ddsbot::ServiceMain service("ddsbot-plant: simulated wheels, encoders and ground truth", "plant");
  ddsbot::plant::PlantRunOptions options;
  service.cli().add_option("--until", options.until_s,
                           "stop after this many simulated seconds (default: run until stopped)");
  service.cli().add_option("--wait-for", options.wait_for,
                           "also wait for READY from this service (the launcher passes itself)");
  if (auto code = service.start(argc, argv)) return *code;
  try {
    options.trace_path = ddsbot::trace_path(service.trace_dir(), service.name());
    ddsbot::dds::Participant participant(service.domain_id(), service.name());
    ddsbot::plant::PlantNode node(service.config(), service.name(), participant, shutdown, options);
    return node.run();
  } catch (const std::exception& e) {
    ddsbot::log::error("%s", e.what());
    return ddsbot::kExitRuntimeError;
  }
}
