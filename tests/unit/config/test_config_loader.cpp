// Tests for load_config(): the real sim.yaml, defaults, and every error kind
// with its exact message, because the messages are the user interface here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "config/closest_key.hpp"
#include "config/config_loader.hpp"

namespace {

namespace cfg = ddsbot::config;
namespace fs = std::filesystem;

constexpr const char* kOneService =
    "services:\n"
    "  - { name: plant, executable: ddsbot-plant }\n";

class ConfigLoaderTest : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(testing::TempDir()) /
           ("ddsbot_config_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Writes `text` to `name` in the test's directory and returns its path.
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  // A valid robot file, so that main-file tests see only their own errors.
  void write_robot() { write("robot.yaml", "wheel_radius_m: 0.035\n"); }

  // The errors load_config() reports for `path`, as "file:line:column: ..." lines.
  static std::vector<std::string> errors_of(const std::string& path) {
    std::vector<std::string> out;
    try {
      cfg::load_config(path);
      ADD_FAILURE() << path << " loaded without errors";
    } catch (const cfg::ConfigErrors& e) {
      for (const cfg::ConfigError& error : e.errors()) out.push_back(error.to_string());
    }
    return out;
  }

  fs::path dir_;
};

TEST_F(ConfigLoaderTest, RealSimYamlLoads) {
  const std::string path = std::string(DDSBOT_SOURCE_DIR) + "/config/sim.yaml";
  const cfg::Config c = cfg::load_config(path);
  EXPECT_EQ(c.path, path);
  EXPECT_EQ(c.mode, cfg::Mode::simulated);
  EXPECT_EQ(c.domain_id, 17);

  EXPECT_DOUBLE_EQ(c.robot.wheel_radius_m, 0.035);
  EXPECT_DOUBLE_EQ(c.robot.wheel_base_m, 0.20);
  EXPECT_EQ(c.robot.counts_per_rev, 3200);
  EXPECT_DOUBLE_EQ(c.robot.battery_v, 7.8);
  EXPECT_EQ(c.robot.pwm_max, 255);
  EXPECT_DOUBLE_EQ(c.robot.sample_period_s, 0.01);
  EXPECT_DOUBLE_EQ(c.robot.left.gain_rad_per_v_s, 2.2);
  EXPECT_DOUBLE_EQ(c.robot.left.sigma_per_s, 5.0);
  EXPECT_DOUBLE_EQ(c.robot.right.gain_rad_per_v_s, 2.2);
  EXPECT_DOUBLE_EQ(c.robot.right.sigma_per_s, 5.0);

  EXPECT_EQ(c.plant.clock, cfg::PlantClock::lockstep);
  EXPECT_DOUBLE_EQ(c.plant.lockstep_timeout_s, 5.0);
  EXPECT_DOUBLE_EQ(c.plant.command_timeout_s, 0.05);
  EXPECT_DOUBLE_EQ(c.plant.startup_timeout_s, 20.0);
  EXPECT_EQ(c.plant.ground_truth_substeps, 20);
  EXPECT_FALSE(c.plant.noise.enabled);
  EXPECT_DOUBLE_EQ(c.plant.noise.power, 1.0e-4);
  EXPECT_DOUBLE_EQ(c.plant.noise.sample_time_s, 0.01);
  EXPECT_EQ(c.plant.noise.seed, 1u);

  EXPECT_DOUBLE_EQ(c.controller.kp_v_s_per_rad, 2.0);
  EXPECT_DOUBLE_EQ(c.controller.ki_v_per_rad, 0.0);
  EXPECT_FALSE(c.controller.feedforward);
  EXPECT_DOUBLE_EQ(c.controller.setpoint_timeout_s, 0.5);
  EXPECT_EQ(c.controller.setpoint_source, cfg::SetpointSource::any);
  EXPECT_EQ(c.controller.velocity_estimator, "difference");
  EXPECT_EQ(c.odometry.method, cfg::OdometryMethod::exact);

  ASSERT_EQ(c.scenario.segments.size(), 7u);
  EXPECT_EQ(c.scenario.segments[1].type, cfg::SegmentType::step);
  EXPECT_DOUBLE_EQ(c.scenario.segments[1].duration_s, 3.0);
  EXPECT_DOUBLE_EQ(c.scenario.segments[1].velocity_rad_s, 1.0);
  EXPECT_EQ(c.scenario.segments[4].type, cfg::SegmentType::arc);
  EXPECT_DOUBLE_EQ(c.scenario.segments[4].speed_m_s, 0.03);
  EXPECT_DOUBLE_EQ(c.scenario.segments[4].angular_rad_s, 0.3);
  EXPECT_EQ(c.scenario.segments[5].type, cfg::SegmentType::spin);
  EXPECT_EQ(c.scenario.segments[6].type, cfg::SegmentType::stop);

  EXPECT_DOUBLE_EQ(c.run.duration_s, 14.0);
  EXPECT_EQ(c.run.trace_dir, "");

  ASSERT_EQ(c.services.size(), 6u);
  EXPECT_EQ(c.services[0].name, "plant");
  EXPECT_EQ(c.services[0].executable, "ddsbot-plant");
  EXPECT_EQ(c.services[0].restart, cfg::RestartPolicy::never);
  EXPECT_EQ(c.services[0].only_in_mode, cfg::Mode::simulated);
  EXPECT_EQ(c.services[1].name, "controller_left");
  EXPECT_EQ(c.services[1].args, (std::vector<std::string>{"--wheel", "left"}));
  EXPECT_EQ(c.services[1].restart, cfg::RestartPolicy::on_failure);
  EXPECT_EQ(c.services[1].max_restarts, 3);
  EXPECT_DOUBLE_EQ(c.services[1].backoff_s, 0.2);
  EXPECT_FALSE(c.services[1].only_in_mode.has_value());
  EXPECT_EQ(c.services[2].args, (std::vector<std::string>{"--wheel", "right"}));
  EXPECT_EQ(c.services[4].executable, "ddsbot-scenario");
  // Hardware mode swaps the plant for the serial gateway.
  EXPECT_EQ(c.services[5].name, "gateway");
  EXPECT_EQ(c.services[5].only_in_mode, cfg::Mode::hardware);
}

TEST_F(ConfigLoaderTest, MissingKeysAndEmptySectionsKeepDefaults) {
  write("robot.yaml", "counts_per_rev: 64\n");
  const std::string path =
      write("main.yaml", std::string("robot: robot.yaml\nplant:\n") + kOneService);
  const cfg::Config c = cfg::load_config(path);
  const cfg::Config d;
  EXPECT_EQ(c.robot.counts_per_rev, 64);
  EXPECT_DOUBLE_EQ(c.robot.wheel_radius_m, d.robot.wheel_radius_m);
  EXPECT_EQ(c.mode, d.mode);
  EXPECT_EQ(c.domain_id, d.domain_id);
  EXPECT_EQ(c.plant.ground_truth_substeps, d.plant.ground_truth_substeps);
  EXPECT_DOUBLE_EQ(c.controller.kp_v_s_per_rad, d.controller.kp_v_s_per_rad);
  EXPECT_TRUE(c.scenario.segments.empty());
  ASSERT_EQ(c.services.size(), 1u);
  EXPECT_EQ(c.services[0].max_restarts, 3);
  EXPECT_TRUE(c.services[0].args.empty());
}

TEST_F(ConfigLoaderTest, RobotPathIsRelativeToTheMainFile) {
  write("shared/robot.yaml", "pwm_max: 1023\ncounts_per_rev: 010\n");
  const std::string path =
      write("graphs/main.yaml", std::string("robot: ../shared/robot.yaml\n") + kOneService);
  const cfg::Config c = cfg::load_config(path);
  EXPECT_EQ(c.robot.pwm_max, 1023);
  EXPECT_EQ(c.robot.counts_per_rev, 10);  // decimal, not octal
}

TEST_F(ConfigLoaderTest, EverySegmentTypeReadsItsFields) {
  write_robot();
  const std::string path = write("main.yaml", std::string(R"(robot: robot.yaml
scenario:
  segments:
    - { duration_s: 2.0, velocity_rad_s: 0.5 }
    - { type: ramp, duration_s: 2.0, from_rad_s: -1, to_rad_s: 1 }
    - { type: square, duration_s: 4.0, low_rad_s: 0.2, high_rad_s: 0.8, period_s: 2 }
    - { type: straight, speed_m_s: 0.05 }
)") + kOneService);
  const cfg::Config c = cfg::load_config(path);
  ASSERT_EQ(c.scenario.segments.size(), 4u);
  EXPECT_EQ(c.scenario.segments[0].type, cfg::SegmentType::hold);
  EXPECT_DOUBLE_EQ(c.scenario.segments[0].velocity_rad_s, 0.5);
  EXPECT_DOUBLE_EQ(c.scenario.segments[1].from_rad_s, -1.0);
  EXPECT_DOUBLE_EQ(c.scenario.segments[1].to_rad_s, 1.0);
  EXPECT_DOUBLE_EQ(c.scenario.segments[2].high_rad_s, 0.8);
  EXPECT_DOUBLE_EQ(c.scenario.segments[2].period_s, 2.0);
  EXPECT_DOUBLE_EQ(c.scenario.segments[3].speed_m_s, 0.05);
  EXPECT_DOUBLE_EQ(c.scenario.segments[3].duration_s, 1.0);
}

TEST_F(ConfigLoaderTest, MissingMainFile) {
  const std::string path = (dir_ / "absent.yaml").string();
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":0:0: cannot open config file '" + path + "'"}));
}

TEST_F(ConfigLoaderTest, MissingRobotFileIsReportedAtTheRobotKey) {
  const std::string path =
      write("main.yaml", std::string("robot: missing/robot.yaml\n") + kOneService);
  const std::string robot = fs::absolute(dir_ / "missing/robot.yaml").lexically_normal().string();
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":1:8: robot: cannot open robot constants file '" +
                                      robot + "'"}));
}

TEST_F(ConfigLoaderTest, SyntaxErrorInMainFile) {
  write_robot();
  const std::string path =
      write("main.yaml", "robot: robot.yaml\ncontroller:\n  kp_v_s_per_rad: [1, 2\n");
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":4:1: end of sequence flow not found"}));
}

TEST_F(ConfigLoaderTest, SyntaxErrorInRobotFileNamesTheRobotFile) {
  const std::string robot = write("robot.yaml", "wheel_radius_m: 0.035\n battery_v: 7.8\n");
  const std::string path = write("main.yaml", std::string("robot: robot.yaml\n") + kOneService);
  EXPECT_EQ(errors_of(path), (std::vector<std::string>{robot + ":2:11: illegal map value"}));
}

TEST_F(ConfigLoaderTest, UnknownKeySuggestsTheClosestKnownKey) {
  write_robot();
  const std::string path = write("main.yaml", std::string(R"(robot: robot.yaml
controller:
  kp_v_s_per_rd: 2.0
)") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":3:3: controller.kp_v_s_per_rd: unknown key 'kp_v_s_per_rd'; "
                       "did you mean 'kp_v_s_per_rad'?"}));
}

TEST_F(ConfigLoaderTest, UnknownKeyWithNothingCloseHasNoSuggestion) {
  write_robot();
  const std::string path =
      write("main.yaml", std::string("robot: robot.yaml\ntelemetry: {}\n") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":2:1: telemetry: unknown key 'telemetry'"}));
}

TEST_F(ConfigLoaderTest, UnknownKeyPathsIndexSequences) {
  write_robot();
  const std::string path = write("main.yaml", R"(robot: robot.yaml
scenario:
  segments:
    - { type: hold, duration_s: 1.0 }
    - { type: stop }
    - { type: straight, duration_s: 2.0, sped_m_s: 0.1 }
services:
  - { name: plant, executable: ddsbot-plant }
  - { name: odometry, executable: ddsbot-odometry, restrat: never }
)");
  EXPECT_EQ(
      errors_of(path),
      (std::vector<std::string>{
          path + ":6:42: scenario.segments[2].sped_m_s: unknown key 'sped_m_s'; did you mean "
                 "'speed_m_s'?",
          path + ":9:52: services[1].restrat: unknown key 'restrat'; did you mean 'restart'?"}));
}

TEST_F(ConfigLoaderTest, DuplicateKey) {
  write_robot();
  const std::string path = write(
      "main.yaml",
      std::string("robot: robot.yaml\nrun:\n  duration_s: 5\n  duration_s: 6\n") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":4:3: run.duration_s: duplicate key 'duration_s'"}));
}

TEST_F(ConfigLoaderTest, WrongTypes) {
  write_robot();
  const std::string path = write("main.yaml", R"(robot: robot.yaml
plant:
  clock: fast
  ground_truth_substeps: 2.5
  noise: [1, 2]
controller:
  kp_v_s_per_rad: fast
  feedforward: maybe
scenario:
  segments: { type: hold }
services:
  - { name: plant, executable: ddsbot-plant, args: --wheel }
)");
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":3:10: plant.clock: expected one of: lockstep, realtime (got 'fast')",
                path + ":4:26: plant.ground_truth_substeps: expected an integer, got '2.5'",
                path + ":5:10: plant.noise: expected a map, got a sequence",
                path + ":7:19: controller.kp_v_s_per_rad: expected a number, got 'fast'",
                path + ":8:16: controller.feedforward: expected true or false, got 'maybe'",
                path + ":10:13: scenario.segments: expected a sequence, got a map",
                path + ":12:52: services[0].args: expected a sequence, got '--wheel'"}));
}

TEST_F(ConfigLoaderTest, NonFiniteNumbersAreRejected) {
  write_robot();
  const std::string path = write(
      "main.yaml", std::string("robot: robot.yaml\nrun: { duration_s: .inf }\n") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":2:20: run.duration_s: expected a finite number, got '.inf'"}));
}

TEST_F(ConfigLoaderTest, RobotGivenAsMapIsATypeError) {
  const std::string path =
      write("main.yaml", std::string("robot: { wheel_radius_m: 0.035 }\n") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":1:8: robot: expected a path to the robot constants file, got a map"}));
}

TEST_F(ConfigLoaderTest, OutOfRangeInBothFiles) {
  const std::string robot = write("robot.yaml", R"(wheel_radius_m: -0.1
counts_per_rev: 0
motors:
  right:
    sigma_per_s: 0
)");
  const std::string path = write("main.yaml", R"(robot: robot.yaml
dds: { domain_id: 233 }
controller:
  kp_v_s_per_rad: -1
  setpoint_timeout_s: 0
scenario:
  segments:
    - { type: square, period_s: 0 }
services:
  - { name: plant, executable: ddsbot-plant, max_restarts: 1001, backoff_s: -0.5 }
)");
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":2:19: dds.domain_id: must be >= 0 and <= 232 (got 233)",
                path + ":4:19: controller.kp_v_s_per_rad: must be >= 0 (got -1)",
                path + ":5:23: controller.setpoint_timeout_s: must be > 0 (got 0)",
                path + ":8:33: scenario.segments[0].period_s: must be > 0 (got 0)",
                path + ":10:60: services[0].max_restarts: must be >= 0 and <= 1000 (got 1001)",
                path + ":10:77: services[0].backoff_s: must be >= 0 (got -0.5)",
                robot + ":1:17: wheel_radius_m: must be > 0 and <= 1 (got -0.1)",
                robot + ":2:17: counts_per_rev: must be >= 1 and <= 1000000 (got 0)",
                robot + ":5:18: motors.right.sigma_per_s: must be > 0 (got 0)"}));
}

TEST_F(ConfigLoaderTest, SegmentKeyNotUsedByItsType) {
  write_robot();
  const std::string path = write("main.yaml", std::string(R"(robot: robot.yaml
scenario:
  segments:
    - { type: hold, duration_s: 1.0 }
    - { type: stop, duration_s: 1.0 }
    - { type: step, duration_s: 3.0, speed_m_s: 0.1 }
)") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":6:38: scenario.segments[2].speed_m_s: key 'speed_m_s' is not used "
                       "by a 'step' segment; it uses: duration_s, velocity_rad_s"}));
}

TEST_F(ConfigLoaderTest, UnknownSegmentTypeIsTheOnlyError) {
  write_robot();
  const std::string path = write("main.yaml", std::string(R"(robot: robot.yaml
scenario:
  segments:
    - { type: jump, speed_m_s: 0.1 }
)") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":4:15: scenario.segments[0].type: expected one of: hold, step, ramp, "
                       "square, straight, arc, spin, stop (got 'jump')"}));
}

TEST_F(ConfigLoaderTest, ServiceSemanticErrors) {
  write_robot();
  const std::string path = write("main.yaml", R"(robot: robot.yaml
services:
  - { name: plant, executable: ddsbot-plant }
  - { name: plant, executable: ddsbot-plant2 }
  - { name: "", executable: x }
  - { name: odo, executable: "" }
  - { name: "my plant", executable: x }
  - { executable: x }
)");
  EXPECT_EQ(errors_of(path), (std::vector<std::string>{
                                 path + ":4:13: services[1].name: duplicate service name 'plant' "
                                        "(first used at line 3, column 13)",
                                 path + ":5:13: services[2].name: must not be empty",
                                 path + ":6:30: services[3].executable: must not be empty",
                                 path + ":7:13: services[4].name: must contain only letters, "
                                        "digits, '_' and '-' (got 'my plant')",
                                 path + ":8:5: services[5].name: missing required key 'name'"}));
}

TEST_F(ConfigLoaderTest, RequiredTopLevelKeys) {
  write_robot();
  EXPECT_EQ(errors_of(write("empty_list.yaml", "robot: robot.yaml\nservices: []\n")),
            (std::vector<std::string>{(dir_ / "empty_list.yaml").string() +
                                      ":2:11: services: must list at least one service"}));
  const std::string path = write("nothing.yaml", "mode: hardware\n");
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":1:1: robot: missing required key 'robot'",
                                      path + ":1:1: services: missing required key 'services'"}));
}

TEST_F(ConfigLoaderTest, ReportsEveryErrorInOnePass) {
  const std::string robot = write("robot.yaml", "battery_v: 0\nmotors: { left: { gain: 2 } }\n");
  const std::string path = write("main.yaml", R"(mode: simulted
robot: robot.yaml
dds: { domain_id: x }
odometry: { methd: euler }
services:
  - { name: a, executable: b }
  - { name: a, executable: c }
)");
  const std::vector<std::string> errors = errors_of(path);
  EXPECT_EQ(errors, (std::vector<std::string>{
                        path + ":1:7: mode: expected one of: simulated, hardware (got 'simulted')",
                        path + ":3:19: dds.domain_id: expected an integer, got 'x'",
                        path + ":4:13: odometry.methd: unknown key 'methd'; did you mean 'method'?",
                        path + ":7:13: services[1].name: duplicate service name 'a' (first used at "
                               "line 6, column 13)",
                        robot + ":1:12: battery_v: must be > 0 and <= 48 (got 0)",
                        robot + ":2:19: motors.left.gain: unknown key 'gain'"}));
}

TEST(ConfigErrors, WhatJoinsEveryError) {
  const cfg::ConfigErrors e({{"a.yaml", 1, 2, "k", "first"}, {"b.yaml", 0, 0, "", "second"}});
  EXPECT_STREQ(e.what(), "a.yaml:1:2: k: first\nb.yaml:0:0: second");
  ASSERT_EQ(e.errors().size(), 2u);
  EXPECT_EQ(e.errors()[1].file, "b.yaml");
}

TEST(ConfigEnums, ToStringUsesTheFileSpelling) {
  EXPECT_STREQ(cfg::to_string(cfg::Mode::hardware), "hardware");
  EXPECT_STREQ(cfg::to_string(cfg::PlantClock::realtime), "realtime");
  EXPECT_STREQ(cfg::to_string(cfg::RestartPolicy::on_failure), "on-failure");
  EXPECT_STREQ(cfg::to_string(cfg::OdometryMethod::euler), "euler");
  EXPECT_STREQ(cfg::to_string(cfg::SegmentType::straight), "straight");
  EXPECT_STREQ(cfg::to_string(cfg::SetpointSource::body), "body");
}

TEST(ClosestKey, SuggestsOnlyPlausibleTypos) {
  EXPECT_EQ(cfg::edit_distance("mdoe", "mode"), 1u);
  EXPECT_EQ(cfg::edit_distance("kitten", "sitting"), 3u);
  const std::vector<std::string> keys{"mode", "robot", "services"};
  EXPECT_EQ(cfg::closest_key("mdoe", keys), "mode");
  EXPECT_EQ(cfg::closest_key("sevrices", keys), "services");
  EXPECT_EQ(cfg::closest_key("foo", keys), std::nullopt);
}

}  // namespace
