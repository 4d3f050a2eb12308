// ddsbot-odometry: dead reckoning from the wheel encoders.
#include <exception>

#include "ddsbot_common/csv_trace.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/service_main.hpp"
#include "ddsbot_dds/shutdown_signal.hpp"
#include "odometry_node.hpp"

int main(int argc, char** argv) {
  ddsbot::dds::ShutdownSignal shutdown;
  ddsbot::ServiceMain service("ddsbot-odometry: pose from wheel encoders", "odometry");
  if (auto code = service.start(argc, argv)) return *code;
  try {
    ddsbot::dds::Participant participant(service.domain_id(), service.name());
    ddsbot::odometry::OdometryNode node(service.config(), service.name(), participant, shutdown,
                                        ddsbot::trace_path(service.trace_dir(), service.name()));
    return node.run();
  } catch (const std::exception& e) {
    ddsbot::log::error("%s", e.what());
    return ddsbot::kExitRuntimeError;
  }
}
