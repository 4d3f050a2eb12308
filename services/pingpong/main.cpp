// ddsbot-pingpong: the raw DDS round trip for `ddsbot bench`.
#include "ddsbot_node/service_main.hpp"
#include "pingpong_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-pingpong: one WheelState sample at a time, there and back, with the graph's own "
      "QoS and transport (--role ping measures, --role echo answers)",
      "pingpong");
  std::string role = "ping";
  ddsbot::bench::PingPongParams params;
  service.cli().add_option("--role", role, "ping or echo")->check(CLI::IsMember({"ping", "echo"}));
  service.cli()
      .add_option("--samples", params.samples, "round trips measured (ping)")
      ->check(CLI::Range(1, 10'000'000));
  service.cli().add_flag("--reliable", params.reliable,
                         "reliable QoS instead of the control path's best effort");
  service.cli()
      .add_option("--warmup", params.warmup, "round trips first, not measured (ping)")
      ->check(CLI::Range(0, 1'000'000));
  return service.run(argc, argv, [&](const ddsbot::config::Config&, ddsbot::NodeIo& io) {
    params.role = role == "echo" ? ddsbot::bench::Role::echo : ddsbot::bench::Role::ping;
    return std::make_unique<ddsbot::bench::PingPongNode>(params, io);
  });
}
