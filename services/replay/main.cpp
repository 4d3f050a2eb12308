// ddsbot-replay: a recording's topics published again into a run, as its clock.
#include "ddsbot_node/service_main.hpp"
#include "replay_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-replay: publishes a recording's topics (by default the wheel states and "
      "commands) again, each sample as recorded, paced by its stamps; the graph's clock",
      "replay");
  ddsbot::replay::ReplayParams params;
  service.cli().add_option("--file", params.file, "the recording.mcap to replay")->required();
  service.cli()
      .add_option("--topics", params.topics, "the topics to publish (default: the wheel states and commands)")
      ->delimiter(',');
  service.cli()
      .add_option("--rate", params.rate, "times real time")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1000.0));
  service.cli().add_flag("--lockstep", params.lockstep,
                         "one recorded tick at a time, the next once --answers have answered it");
  service.cli()
      .add_option("--answers", params.answers,
                  "lockstep: the replayed services' outputs that answer each tick")
      ->delimiter(',');
  service.cli()
      .add_option("--answer-timeout", params.answer_timeout_s,
                  "lockstep: fail when a tick has no answer for this long, s")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  return service.run(argc, argv, [&](const ddsbot::config::Config&, ddsbot::NodeIo& io) {
    return std::make_unique<ddsbot::replay::ReplayNode>(params, io);
  });
}
