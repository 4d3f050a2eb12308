// ddsbot-recorder: records a run's topics into TSV and MAT files.
#include "config/config_loader.hpp"
#include "ddsbot_common/service_main.hpp"
#include "recorder_node.hpp"

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-recorder: records the wheel states and commands, setpoints, odometry and ground "
      "truth of a run into DIR/recording.tsv and DIR/recording.mat",
      "recorder");
  std::string out_dir;
  service.cli()
      .add_option("-o,--out", out_dir, "folder for the recording (created if missing)")
      ->required();
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    ddsbot::recorder::RecorderParams params{
        out_dir,
        {ddsbot::core::DiffDriveKinematics(config.robot), config.controller.setpoint_source,
         config.controller.setpoint_timeout_s},
        ddsbot::config::to_yaml(config)};
    return std::make_unique<ddsbot::recorder::RecorderNode>(std::move(params), io);
  });
}
