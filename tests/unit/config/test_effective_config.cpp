// The config as every process of a graph sees it: file, then flags and environment.
#include <gtest/gtest.h>

#include <cstdlib>

#include "ddsbot_config/effective_config.hpp"

namespace {

const std::string kSimYaml = std::string(DDSBOT_SOURCE_DIR) + "/config/sim.yaml";

TEST(EffectiveConfig, DomainComesFromTheFlagThenTheEnvironmentThenTheFile) {
  unsetenv("DDSBOT_DOMAIN_ID");
  EXPECT_EQ(
      ddsbot::config::load_effective_config(kSimYaml, std::nullopt, std::nullopt).dds.domain_id,
      17);
  setenv("DDSBOT_DOMAIN_ID", "42", 1);
  EXPECT_EQ(
      ddsbot::config::load_effective_config(kSimYaml, std::nullopt, std::nullopt).dds.domain_id,
      42);
  EXPECT_EQ(ddsbot::config::load_effective_config(kSimYaml, std::nullopt, 7).dds.domain_id, 7);
  unsetenv("DDSBOT_DOMAIN_ID");
}

TEST(EffectiveConfig, AMalformedEnvironmentIsAnErrorEvenWithTheFlag) {
  // A bad setting is reported, not silently shadowed by --domain.
  for (const char* bad : {"forty-two", "233", "-1", "17x"}) {
    setenv("DDSBOT_DOMAIN_ID", bad, 1);
    EXPECT_THROW(ddsbot::config::load_effective_config(kSimYaml, std::nullopt, std::nullopt),
                 std::invalid_argument)
        << bad;
    EXPECT_THROW(ddsbot::config::load_effective_config(kSimYaml, std::nullopt, 7),
                 std::invalid_argument)
        << bad;
  }
  unsetenv("DDSBOT_DOMAIN_ID");
}

// ROS 2's own variable sets the ROS 2 domain, as it does for every ROS 2
// program, and only that one: the graph's domain stays the file's.
TEST(EffectiveConfig, RosDomainIdSetsTheRos2DomainOnly) {
  unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(ddsbot::config::load_effective_config(kSimYaml, std::nullopt, 3).ros2.domain_id, 0);
  setenv("ROS_DOMAIN_ID", "31", 1);
  const auto config = ddsbot::config::load_effective_config(kSimYaml, std::nullopt, 3);
  EXPECT_EQ(config.ros2.domain_id, 31);
  EXPECT_EQ(config.dds.domain_id, 3);
  setenv("ROS_DOMAIN_ID", "300", 1);
  EXPECT_THROW(ddsbot::config::load_effective_config(kSimYaml, std::nullopt, 3),
               std::invalid_argument);
  unsetenv("ROS_DOMAIN_ID");
}

TEST(EffectiveConfig, ModeFlagOverridesTheFileAndOnlyLockstepSimulationWaits) {
  const auto simulated = ddsbot::config::load_effective_config(kSimYaml, std::nullopt, 1);
  EXPECT_EQ(simulated.mode, ddsbot::config::Mode::simulated);
  EXPECT_TRUE(simulated.lockstep());
  const auto hardware = ddsbot::config::load_effective_config(kSimYaml, std::string("hardware"), 1);
  EXPECT_EQ(hardware.mode, ddsbot::config::Mode::hardware);
  EXPECT_FALSE(hardware.lockstep());  // real hardware never waits for every answer
  ddsbot::config::Config realtime = simulated;
  realtime.plant.clock = ddsbot::config::PlantClock::realtime;
  EXPECT_FALSE(realtime.lockstep());
}

}  // namespace
