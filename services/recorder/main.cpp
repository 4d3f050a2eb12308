// ddsbot-recorder: records every topic of a run into DIR/recording.mcap.
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_node/service_main.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "recorder_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-recorder: records every topic of a run, as it comes, into DIR/recording.mcap "
      "(ddsbot launch and ddsbot record then derive recording.tsv and recording.mat from it)",
      "recorder");
  std::string out_dir;
  bool force = false;
  bool lossless = false;
  service.cli()
      .add_option("-o,--out", out_dir, "folder for the recording (created if missing)")
      ->required();
  service.cli().add_flag("--force", force,
                         "replace another run's recording in the folder (and the files derived "
                         "from it: identified.yaml, the figures)");
  service.cli().add_flag("--lossless", lossless,
                         "a wheel state that never came fails the run (in lockstep the clock "
                         "waits for the recorder, so none should)");
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    // Part of the graph: there before tick 0, so a missing head is a loss
    // (a restarted recorder's). Joining a running graph: it starts there.
    ddsbot::recorder::RecorderParams params{
        out_dir,
        {{ddsbot::core::DiffDriveKinematics(config.robot), config.controller.setpoint_source,
          config.controller.setpoint_timeout_s},
         config.robot.sample_period_ns(),
         io.context().in_graph},
        "",
        "",
        false,
        false,
        ddsbot::config::to_string(config.mode),
        std::nullopt};
    params.effective_config = ddsbot::config::to_yaml(config);
    params.run_id = io.context().run_id;
    params.force = force;
    params.lossless = lossless;
    // Every service of the graph has a batch writer (ServiceMain), this one
    // too, and its own reader matches it: all of them, itself included.
    if (io.graph_batches()) {
      params.batch_writers = static_cast<int>(ddsbot::active_services(config).size());
    }
    return std::make_unique<ddsbot::recorder::RecorderNode>(std::move(params), io);
  });
}
