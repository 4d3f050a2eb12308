// Config -> core parameters, checked on the real default config.
#include <gtest/gtest.h>

#include <cmath>

#include "config/config_loader.hpp"
#include "ddsbot_common/params.hpp"

namespace {

using namespace ddsbot;

config::Config default_config() {
  return config::load_config(std::string(DDSBOT_SOURCE_DIR) + "/config/sim.yaml");
}

TEST(Params, NoiseStdDevIsTheSeedsBandLimitedWhiteNoise) {
  config::Config c = default_config();
  EXPECT_EQ(params::plant(c).noise_std_rad_s, 0.0);  // disabled by default
  c.plant.noise.enabled = true;
  // Simulink's band-limited white noise: variance = power / Ts = 1e-4 / 0.01 = 0.01.
  EXPECT_NEAR(params::plant(c).noise_std_rad_s, 0.1, 1e-15);
}

TEST(Params, DefaultGainMeetsTheSeedsTwentyPercentRule) {
  const config::Config c = default_config();
  // K*Kp = 2.2*2.0 = 4.4 -> 4.4/5.4 = 0.8148: within 20 % of the setpoint.
  EXPECT_NEAR(params::p_steady_state_fraction(c, core::Side::left), 4.4 / 5.4, 1e-15);
  EXPECT_GE(params::p_steady_state_fraction(c, core::Side::right), 0.8);
}

TEST(Params, FeedforwardIsOneOverK) {
  config::Config c = default_config();
  EXPECT_EQ(params::wheel_loop(c, core::Side::left).controller.feedforward_v_s_per_rad, 0.0);
  c.controller.feedforward = true;
  c.robot.right.gain_rad_per_v_s = 2.5;
  EXPECT_NEAR(params::wheel_loop(c, core::Side::left).controller.feedforward_v_s_per_rad, 1 / 2.2,
              1e-15);
  EXPECT_NEAR(params::wheel_loop(c, core::Side::right).controller.feedforward_v_s_per_rad, 0.4,
              1e-15);
}

TEST(Params, OnlyTheSimulatedLockstepClockMakesControllersWait) {
  config::Config c = default_config();
  EXPECT_TRUE(params::wheel_loop(c, core::Side::left).wait_for_reference);
  c.plant.clock = config::PlantClock::realtime;
  EXPECT_FALSE(params::wheel_loop(c, core::Side::left).wait_for_reference);
  c.plant.clock = config::PlantClock::lockstep;
  c.mode = config::Mode::hardware;
  EXPECT_FALSE(params::wheel_loop(c, core::Side::left).wait_for_reference);
}

TEST(Params, SegmentsKeepTheirKindAndValues) {
  const config::Config c = default_config();
  const std::vector<core::Segment> segments = params::segments(c.scenario);
  ASSERT_EQ(segments.size(), 7u);
  EXPECT_EQ(segments[1].kind, core::SegmentKind::step);
  EXPECT_EQ(segments[1].velocity_rad_s, 1.0);
  EXPECT_EQ(segments[4].kind, core::SegmentKind::arc);
  EXPECT_EQ(segments[4].angular_rad_s, 0.3);
  EXPECT_EQ(segments[6].kind, core::SegmentKind::stop);
}

}  // namespace

#include <cstdlib>

#include "ddsbot_common/service_main.hpp"

namespace {

TEST(EffectiveConfig, DomainComesFromTheFlagThenTheEnvironmentThenTheFile) {
  const std::string path = std::string(DDSBOT_SOURCE_DIR) + "/config/sim.yaml";
  unsetenv("DDSBOT_DOMAIN_ID");
  EXPECT_EQ(ddsbot::load_effective_config(path, std::nullopt, std::nullopt).domain_id, 17);
  setenv("DDSBOT_DOMAIN_ID", "42", 1);
  EXPECT_EQ(ddsbot::load_effective_config(path, std::nullopt, std::nullopt).domain_id, 42);
  EXPECT_EQ(ddsbot::load_effective_config(path, std::nullopt, 7).domain_id, 7);
  setenv("DDSBOT_DOMAIN_ID", "forty-two", 1);
  EXPECT_THROW(ddsbot::load_effective_config(path, std::nullopt, std::nullopt),
               std::invalid_argument);
  setenv("DDSBOT_DOMAIN_ID", "233", 1);  // DDS domain ids stop at 232 for UDP ports
  EXPECT_THROW(ddsbot::load_effective_config(path, std::nullopt, std::nullopt),
               std::invalid_argument);
  unsetenv("DDSBOT_DOMAIN_ID");
}

TEST(EffectiveConfig, ModeFlagOverridesTheFile) {
  const std::string path = std::string(DDSBOT_SOURCE_DIR) + "/config/sim.yaml";
  EXPECT_EQ(ddsbot::load_effective_config(path, std::nullopt, 1).mode,
            ddsbot::config::Mode::simulated);
  EXPECT_EQ(ddsbot::load_effective_config(path, std::string("hardware"), 1).mode,
            ddsbot::config::Mode::hardware);
}

}  // namespace
