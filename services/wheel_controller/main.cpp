// ddsbot-wheel-controller: one wheel's velocity controller (one process per wheel).
#include <exception>

#include "controller_node.hpp"
#include "ddsbot_common/csv_trace.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/service_main.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"

int main(int argc, char** argv) {
  ddsbot::dds::ShutdownSignal shutdown;
  ddsbot::ServiceMain service("ddsbot-wheel-controller: one wheel's velocity controller",
                              "controller");
  std::string wheel;
  service.cli()
      .add_option("-w,--wheel", wheel, "which wheel this process controls")
      ->required()
      ->check(CLI::IsMember({"left", "right"}));
  if (auto code = service.start(argc, argv)) return *code;
  const auto side = wheel == "left" ? ddsbot::core::Side::left : ddsbot::core::Side::right;
  try {
    ddsbot::dds::Participant participant(service.domain_id(), service.name());
    ddsbot::controller::ControllerNode node(
        service.config(), side, service.name(), participant, shutdown,
        ddsbot::trace_path(service.trace_dir(), service.name()));
    return node.run();
  } catch (const std::exception& e) {
    ddsbot::log::error("%s", e.what());
    return ddsbot::kExitRuntimeError;
  }
}
