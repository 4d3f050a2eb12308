// ddsbot-teleop: drive a running graph from the terminal (`ddsbot teleop`).
#include "ddsbot_node/service_main.hpp"
#include "teleop_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-teleop: keys to the body command of a running graph (--run-id), 20 times a "
      "second; w/s forward speed, a/d turn, space stop, q quit",
      "teleop");
  ddsbot::teleop::TeleopSteps steps;
  service.cli().add_option("--speed-step", steps.linear_step_m_s, "forward speed per key, m/s")
      ->capture_default_str()->check(CLI::Range(0.001, 10.0));
  service.cli().add_option("--turn-step", steps.angular_step_rad_s, "turn rate per key, rad/s")
      ->capture_default_str()->check(CLI::Range(0.001, 50.0));
  service.cli().add_option("--max-speed", steps.max_linear_m_s, "the fastest it asks for, m/s")
      ->capture_default_str()->check(CLI::Range(0.001, 100.0));
  service.cli().add_option("--max-turn", steps.max_angular_rad_s, "the fastest turn it asks for, rad/s")
      ->capture_default_str()->check(CLI::Range(0.001, 100.0));
  return service.run(argc, argv, [&](const ddsbot::config::Config&, ddsbot::NodeIo& io) {
    return std::make_unique<ddsbot::teleop::TeleopNode>(steps, io);
  });
}
