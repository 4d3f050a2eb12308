// Who the graph's own writers of a wheel's commands are, from the config's
// services: what the plant and the gateway admit on their command topics;
// and whether the graph's services batch their samples for a reader.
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

TEST(GraphBatches, OnlyInLockstepWithoutSecurityEachKindForItsReader) {
  using ddsbot::graph_batches;
  cfg::Config config;
  config.mode = cfg::Mode::simulated;
  config.plant.clock = cfg::PlantClock::lockstep;
  config.services = {service("plant", "ddsbot-plant"), service("odometry", "ddsbot-odometry")};
  // Nobody reads batches: none are sent.
  EXPECT_FALSE(graph_batches(config).for_recorder);
  EXPECT_FALSE(graph_batches(config).for_live_view);
  config.services.push_back(service("recorder", "/opt/ddsbot/bin/ddsbot-recorder"));
  EXPECT_TRUE(graph_batches(config).for_recorder);
  EXPECT_FALSE(graph_batches(config).for_live_view);
  EXPECT_TRUE(ddsbot::has_recorder(config));
  // A bridge alone: only the thinned live batches.
  config.services.back() = service("bridge", "ddsbot-foxglove-bridge");
  EXPECT_FALSE(graph_batches(config).for_recorder);
  EXPECT_TRUE(graph_batches(config).for_live_view);
  EXPECT_FALSE(ddsbot::has_recorder(config));
  config.services.push_back(service("recorder", "ddsbot-recorder"));
  EXPECT_TRUE(graph_batches(config).for_recorder);
  EXPECT_TRUE(graph_batches(config).for_live_view);
  config.services.pop_back();
  // A bridge only in hardware mode reads nothing of this graph.
  config.services.back() = service("bridge", "ddsbot-foxglove-bridge", {}, cfg::Mode::hardware);
  EXPECT_FALSE(graph_batches(config).for_live_view);
  config.services.back() = service("recorder", "ddsbot-recorder");
  config.services.push_back(service("bridge", "ddsbot-foxglove-bridge"));
  // Real time, or DDS Security: never.
  config.plant.clock = cfg::PlantClock::realtime;
  EXPECT_FALSE(graph_batches(config).for_recorder);
  EXPECT_FALSE(graph_batches(config).for_live_view);
  config.plant.clock = cfg::PlantClock::lockstep;
  config.dds.security.keys = "/keys";
  EXPECT_FALSE(graph_batches(config).for_recorder);
  EXPECT_FALSE(graph_batches(config).for_live_view);
}

}  // namespace
