// Who the graph's own writers of a wheel's commands are, from the config's
// services: what the plant and the gateway admit on their command topics.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ddsbot_node/service_roster.hpp"

namespace {

using ddsbot::core::Side;
namespace cfg = ddsbot::config;

cfg::ServiceSpec service(std::string name, std::string executable, std::vector<std::string> args = {},
                         std::optional<cfg::Mode> only_in_mode = std::nullopt) {
  cfg::ServiceSpec spec;
  spec.name = std::move(name);
  spec.executable = std::move(executable);
  spec.args = std::move(args);
  spec.only_in_mode = only_in_mode;
  return spec;
}

TEST(WheelCommandWriters, AreEachWheelsControllerAndAReplayInTheConfigsMode) {
  cfg::Config config;
  config.mode = cfg::Mode::simulated;
  config.services = {
      service("plant", "ddsbot-plant", {}, cfg::Mode::simulated),
      service("controller_left", "ddsbot-wheel-controller", {"--wheel", "left"}),
      // As CLI11 reads them too: the short flag, and --flag=value; a path.
      service("c_right", "/opt/ddsbot/bin/ddsbot-wheel-controller", {"-w", "right"}),
      service("c_right2", "ddsbot-wheel-controller", {"--wheel=right"}),
      // Not in this mode: not a writer.
      service("hw_left", "ddsbot-wheel-controller", {"--wheel", "left"}, cfg::Mode::hardware),
      service("replay", "ddsbot-replay"),
      // Neither a controller nor a replay, whatever its arguments.
      service("odometry", "ddsbot-odometry", {"--wheel", "left"}),
  };
  EXPECT_EQ(ddsbot::wheel_command_writers(config, Side::left),
            (std::set<std::string>{"controller_left", "replay"}));
  EXPECT_EQ(ddsbot::wheel_command_writers(config, Side::right),
            (std::set<std::string>{"c_right", "c_right2", "replay"}));
  config.mode = cfg::Mode::hardware;
  EXPECT_EQ(ddsbot::wheel_command_writers(config, Side::left),
            (std::set<std::string>{"controller_left", "hw_left", "replay"}));
}

TEST(WheelCommandWriters, AGraphWithoutAControllerHasNone) {
  cfg::Config config;
  config.services = {service("plant", "ddsbot-plant"), service("mine", "my-controller")};
  EXPECT_TRUE(ddsbot::wheel_command_writers(config, Side::left).empty());
}

}  // namespace
