// SPDX-License-Identifier: GPL-3.0-or-later
// ddsbot-simavr: the firmware binary on a simulated ATmega328P, wired to a
// simulated robot, with its serial port as a pseudo-terminal that the
// gateway opens as it would /dev/ttyACM0.
#include <unistd.h>

#include <filesystem>

#include "ddsbot_node/service_main.hpp"
#include "simavr_node.hpp"

namespace {

// This build's firmware: bin/../firmware/ddsbot_uno.elf.
std::string default_elf() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return (self.parent_path().parent_path() / "firmware" / "ddsbot_uno.elf").string();
}

}  // namespace

int main(int argc, char** argv) {
  ddsbot::ServiceMain service(
      "ddsbot-simavr: the firmware on a simulated ATmega328P, driving a simulated robot", "simavr");
  std::string elf;
  service.cli().add_option("--firmware", elf,
                           "the firmware ELF (default: simavr.firmware, else "
                           "this build's firmware/ddsbot_uno.elf)");
  return service.run(argc, argv, [&](const ddsbot::config::Config& config, ddsbot::NodeIo& io) {
    ddsbot::simavr::SimulationOptions options;
    options.elf = !elf.empty()                      ? elf
                  : !config.simavr.firmware.empty() ? config.simavr.firmware
                                                    : default_elf();
    if (!config.hardware) {
      throw std::invalid_argument(
          "the robot file has no hardware: block: its port is where the simulated Uno's "
          "serial port goes");
    }
    options.port = config.hardware->port;
    options.robot = config.robot;
    options.simulation = config.plant.simulation;
    options.simavr = config.simavr;
    return std::make_unique<ddsbot::simavr::SimavrNode>(options, io);
  });
}
