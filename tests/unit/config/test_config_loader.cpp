// Tests for load_config(): the real sim.yaml, defaults, and every error kind
// with its exact message, because the messages are the user interface here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "ddsbot_config/closest_key.hpp"
#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_config/tables.hpp"
#include "robot_text.hpp"

namespace {

namespace cfg = ddsbot::config;
namespace fs = std::filesystem;

constexpr const char* kOneService =
    "services:\n"
    "  - { name: plant, executable: ddsbot-plant, clock: true }\n";

using ddsbot::testing::kRobotHardwareYaml;
using ddsbot::testing::kRobotYaml;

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
  void write_robot() { write("robot.yaml", std::string(kRobotYaml) + kRobotHardwareYaml); }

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
  using ddsbot::core::Side;
  EXPECT_EQ(c.path, path);
  EXPECT_EQ(c.mode, cfg::Mode::simulated);
  EXPECT_EQ(c.dds.domain_id, 17);

  EXPECT_DOUBLE_EQ(c.robot.wheel_radius_m, 0.035);
  EXPECT_DOUBLE_EQ(c.robot.wheel_base_m, 0.20);
  EXPECT_EQ(c.robot.counts_per_rev, 3200);
  EXPECT_DOUBLE_EQ(c.robot.pwm.battery_v, 7.8);
  EXPECT_EQ(c.robot.pwm.pwm_max, 255);
  EXPECT_DOUBLE_EQ(c.robot.sample_period_s, 0.01);
  EXPECT_DOUBLE_EQ(c.robot.motors[Side::left].gain_rad_per_v_s, 2.2);
  EXPECT_DOUBLE_EQ(c.robot.motors[Side::left].sigma_per_s, 5.0);
  EXPECT_DOUBLE_EQ(c.robot.motors[Side::right].gain_rad_per_v_s, 2.2);
  EXPECT_DOUBLE_EQ(c.robot.motors[Side::right].sigma_per_s, 5.0);

  EXPECT_EQ(c.plant.clock, cfg::PlantClock::lockstep);
  EXPECT_DOUBLE_EQ(c.plant.lockstep_timeout_s, 5.0);
  EXPECT_DOUBLE_EQ(c.plant.command_timeout_s, 0.05);
  EXPECT_EQ(c.plant.simulation.ground_truth_substeps, 20);
  EXPECT_FALSE(c.plant.simulation.noise.enabled);
  EXPECT_DOUBLE_EQ(c.plant.simulation.noise.power, 1.0e-4);
  EXPECT_DOUBLE_EQ(c.plant.simulation.noise.sample_time_s, 0.01);
  EXPECT_EQ(c.plant.simulation.noise.seed, 1u);

  EXPECT_DOUBLE_EQ(c.controller.kp_v_s_per_rad, 2.0);
  EXPECT_DOUBLE_EQ(c.controller.ki_v_per_rad, 0.0);
  EXPECT_FALSE(c.controller.feedforward);
  EXPECT_DOUBLE_EQ(c.controller.setpoint_timeout_s, 0.5);
  EXPECT_EQ(c.controller.setpoint_source, ddsbot::core::ReferenceSource::any);
  EXPECT_EQ(c.controller.velocity_estimator, ddsbot::core::VelocityEstimatorKind::automatic);
  EXPECT_EQ(c.odometry.method, ddsbot::core::IntegrationMethod::exact);

  using ddsbot::core::SegmentKind;
  ASSERT_EQ(c.scenario.segments.size(), 7u);
  EXPECT_EQ(c.scenario.segments[1].kind, SegmentKind::step);
  EXPECT_DOUBLE_EQ(c.scenario.segments[1].duration_s, 3.0);
  EXPECT_DOUBLE_EQ(c.scenario.segments[1].velocity_rad_s, 1.0);
  EXPECT_EQ(c.scenario.segments[4].kind, SegmentKind::arc);
  EXPECT_DOUBLE_EQ(c.scenario.segments[4].speed_m_s, 0.03);
  EXPECT_DOUBLE_EQ(c.scenario.segments[4].angular_rad_s, 0.3);
  EXPECT_EQ(c.scenario.segments[5].kind, SegmentKind::spin);
  EXPECT_EQ(c.scenario.segments[6].kind, SegmentKind::stop);

  EXPECT_DOUBLE_EQ(c.run.duration_s, 14.0);
  EXPECT_DOUBLE_EQ(c.run.startup_timeout_s, 20.0);
  EXPECT_EQ(c.run.trace_dir, "");

  ASSERT_EQ(c.services.size(), 6u);
  EXPECT_EQ(c.services[0].name, "plant");
  EXPECT_EQ(c.services[0].executable, "ddsbot-plant");
  EXPECT_EQ(c.services[0].restart, cfg::RestartPolicy::never);
  EXPECT_EQ(c.services[0].only_in_mode, cfg::Mode::simulated);
  EXPECT_TRUE(c.services[0].clock);
  EXPECT_EQ(c.services[1].name, "controller_left");
  EXPECT_EQ(c.services[1].args, (std::vector<std::string>{"--wheel", "left"}));
  EXPECT_EQ(c.services[1].restart, cfg::RestartPolicy::on_failure);
  EXPECT_EQ(c.services[1].max_restarts, 3);
  EXPECT_DOUBLE_EQ(c.services[1].backoff_s, 0.2);
  EXPECT_FALSE(c.services[1].only_in_mode.has_value());
  EXPECT_FALSE(c.services[1].clock);
  EXPECT_EQ(c.services[2].args, (std::vector<std::string>{"--wheel", "right"}));
  EXPECT_EQ(c.services[4].executable, "ddsbot-scenario");
  // Hardware mode swaps the plant for the serial gateway, which is then the clock.
  EXPECT_EQ(c.services[5].name, "gateway");
  EXPECT_EQ(c.services[5].only_in_mode, cfg::Mode::hardware);
  EXPECT_TRUE(c.services[5].clock);
}

TEST_F(ConfigLoaderTest, MissingKeysAndEmptySectionsTakeTheDeclaredDefaults) {
  write_robot();
  const std::string path =
      write("main.yaml", std::string("robot: robot.yaml\nplant:\n") + kOneService);
  const cfg::Config c = cfg::load_config(path);
  // The declared defaults, from the table (not from a struct initializer).
  EXPECT_EQ(c.mode, cfg::Mode::simulated);
  EXPECT_EQ(c.dds.domain_id, 0);
  EXPECT_EQ(c.plant.simulation.ground_truth_substeps, 20);
  EXPECT_DOUBLE_EQ(c.plant.lockstep_timeout_s, 5.0);
  EXPECT_DOUBLE_EQ(c.controller.kp_v_s_per_rad, 2.0);
  EXPECT_DOUBLE_EQ(c.run.duration_s, 14.0);
  EXPECT_TRUE(c.scenario.segments.empty());
  ASSERT_EQ(c.services.size(), 1u);
  EXPECT_EQ(c.services[0].max_restarts, 3);
  EXPECT_DOUBLE_EQ(c.services[0].backoff_s, 0.2);
  EXPECT_TRUE(c.services[0].args.empty());
}

TEST_F(ConfigLoaderTest, EveryRobotConstantIsRequired) {
  write("robot.yaml", "wheel_radius_m: 0.035\nmotors:\n  left: { sigma_per_s: 5 }\n");
  const std::string path = write("main.yaml", std::string("robot: robot.yaml\n") + kOneService);
  const std::string robot = (dir_ / "robot.yaml").string();
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                robot + ":1:1: wheel_base_m: missing required key 'wheel_base_m'",
                robot + ":1:1: counts_per_rev: missing required key 'counts_per_rev'",
                robot + ":1:1: battery_v: missing required key 'battery_v'",
                robot + ":1:1: pwm_max: missing required key 'pwm_max'",
                robot + ":1:1: sample_period_s: missing required key 'sample_period_s'",
                robot + ":3:3: motors.right: missing required key 'right'",
                robot + ":3:9: motors.left.gain_rad_per_v_s: missing required key "
                        "'gain_rad_per_v_s'"}));
}

TEST_F(ConfigLoaderTest, RobotConstantsMayBeInline) {
  const std::string path =
      write("main.yaml", std::string("robot:\n  wheel_radius_m: 0.05\n  wheel_base_m: 0.3\n"
                                     "  counts_per_rev: 64\n  battery_v: 12\n  pwm_max: 255\n"
                                     "  sample_period_s: 0.005\n  motors:\n"
                                     "    left: { gain_rad_per_v_s: 1, sigma_per_s: 2 }\n"
                                     "    right: { gain_rad_per_v_s: 3, sigma_per_s: 4 }\n") +
                             kOneService);
  const cfg::Config c = cfg::load_config(path);
  EXPECT_DOUBLE_EQ(c.robot.wheel_radius_m, 0.05);
  EXPECT_EQ(c.robot.counts_per_rev, 64);
  EXPECT_DOUBLE_EQ(c.robot.motors[ddsbot::core::Side::right].sigma_per_s, 4.0);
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
  EXPECT_EQ(c.scenario.segments[0].kind, ddsbot::core::SegmentKind::hold);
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
            (std::vector<std::string>{path + ":0:0: config file '" + path + "' does not exist"}));
}

TEST_F(ConfigLoaderTest, MissingRobotFileIsReportedAtTheRobotKey) {
  const std::string path =
      write("main.yaml", std::string("robot: missing/robot.yaml\n") + kOneService);
  const std::string robot = fs::absolute(dir_ / "missing/robot.yaml").lexically_normal().string();
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":1:8: robot: robot file '" + robot +
                                      "' does not exist"}));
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
  // (Parsing stops at the syntax error: no "missing key" follows it.)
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
  - { name: plant, executable: ddsbot-plant, clock: true }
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
  - { name: plant, executable: ddsbot-plant, args: --wheel, clock: true }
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

TEST_F(ConfigLoaderTest, RobotGivenAsSequenceIsATypeError) {
  const std::string path = write("main.yaml", std::string("robot: [0.035]\n") + kOneService);
  EXPECT_EQ(
      errors_of(path),
      (std::vector<std::string>{path + ":1:8: robot: expected a path to the robot file, or "
                                       "the robot as a map, got a sequence"}));
}

TEST_F(ConfigLoaderTest, OutOfRangeInBothFiles) {
  std::string robot_text = kRobotYaml;
  robot_text.replace(0, std::string("wheel_radius_m: 0.035").size(), "wheel_radius_m: -0.1");
  robot_text.replace(robot_text.find("counts_per_rev: 3200"), 20, "counts_per_rev: 0");
  robot_text.replace(robot_text.rfind("sigma_per_s: 5.0"), 16, "sigma_per_s: 0");
  const std::string robot = write("robot.yaml", robot_text);
  const std::string path = write("main.yaml", R"(robot: robot.yaml
dds: { domain_id: 233 }
controller:
  kp_v_s_per_rad: -1
  setpoint_timeout_s: 0
scenario:
  segments:
    - { type: square, period_s: 0 }
services:
  - { name: plant, executable: ddsbot-plant, max_restarts: 1001, backoff_s: -0.5, clock: true }
)");
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":2:19: dds.domain_id: must be >= 0 and <= 232 (got 233)",
                path + ":4:19: controller.kp_v_s_per_rad: must be >= 0 and <= 1000 (got -1)",
                path + ":5:23: controller.setpoint_timeout_s: must be > 0 and <= 60 (got 0)",
                path + ":8:33: scenario.segments[0].period_s: must be > 0 and <= 3600 (got 0)",
                path + ":10:60: services[0].max_restarts: must be >= 0 and <= 1000 (got 1001)",
                path + ":10:77: services[0].backoff_s: must be >= 0 and <= 3600 (got -0.5)",
                robot + ":1:17: wheel_radius_m: must be > 0 and <= 1 (got -0.1)",
                robot + ":3:17: counts_per_rev: must be >= 1 and <= 1000000 (got 0)",
                robot + ":9:48: motors.right.sigma_per_s: must be > 0 and <= 10000 (got 0)"}));
}

TEST_F(ConfigLoaderTest, HugeTimesAreRejectedBeforeTheyOverflowNanoseconds) {
  // 1e10 s is 1e19 ns: beyond int64. Every time and duration has a bound.
  write_robot();
  const std::string path = write("main.yaml", std::string(R"(robot: robot.yaml
plant: { lockstep_timeout_s: 1e10 }
controller: { setpoint_timeout_s: 1e10 }
run: { duration_s: 1e308 }
)") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":2:30: plant.lockstep_timeout_s: must be > 0 and <= 3600 (got 1e10)",
                path + ":3:35: controller.setpoint_timeout_s: must be > 0 and <= 60 (got 1e10)",
                path + ":4:20: run.duration_s: must be >= 0 and <= 10000000 (got 1e308)"}));
}

TEST_F(ConfigLoaderTest, NoisePowerIsBoundedSoGroundTruthStaysFinite) {
  write_robot();
  const std::string path =
      write("main.yaml",
            std::string("robot: robot.yaml\nplant: { noise: { power: 1.0e308 } }\n") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":2:26: plant.noise.power: must be >= 0 and <= 1 (got 1.0e308)"}));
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
                       "square, straight, arc, spin, stop, voltage (got 'jump')"}));
}

TEST_F(ConfigLoaderTest, ServiceSemanticErrors) {
  write_robot();
  const std::string path = write("main.yaml", R"(robot: robot.yaml
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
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
  std::string robot_text = kRobotYaml;
  robot_text.replace(robot_text.find("battery_v: 7.8"), 14, "battery_v: 0");
  robot_text.replace(robot_text.find("left: { gain_rad_per_v_s: 2.2"), 29, "left: { gain: 2");
  const std::string robot = write("robot.yaml", robot_text);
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
                        robot + ":4:12: battery_v: must be > 0 and <= 48 (got 0)",
                        robot + ":8:9: motors.left.gain_rad_per_v_s: missing required key "
                                "'gain_rad_per_v_s'",
                        robot + ":8:11: motors.left.gain: unknown key 'gain'"}));
}

TEST_F(ConfigLoaderTest, AGraphNeedsExactlyOneClockInItsMode) {
  write_robot();
  const std::string none = write("none.yaml", R"(robot: robot.yaml
services:
  - { name: controller, executable: ddsbot-wheel-controller }
)");
  EXPECT_EQ(errors_of(none),
            (std::vector<std::string>{
                none + ":3:5: services: mode 'simulated' needs exactly one service with 'clock: "
                       "true' (the one whose end ends the run, such as the plant); found none"}));
  const std::string two = write("two.yaml", R"(robot: robot.yaml
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: plant2, executable: ddsbot-plant, clock: true }
)");
  EXPECT_EQ(errors_of(two),
            (std::vector<std::string>{
                two + ":4:5: services: mode 'simulated' needs exactly one service with 'clock: "
                      "true' (the one whose end ends the run, such as the plant); found plant, "
                      "plant2"}));
  // The same file is fine once the mode leaves one of them out.
  const std::string modes = write("modes.yaml", R"(robot: robot.yaml
services:
  - { name: plant, executable: ddsbot-plant, clock: true, only_in_mode: simulated }
  - { name: gateway, executable: ddsbot-serial-gateway, clock: true, only_in_mode: hardware }
)");
  EXPECT_NO_THROW(cfg::load_config(modes));
  EXPECT_EQ(cfg::load_config(modes, cfg::Overrides{cfg::Mode::hardware}).mode, cfg::Mode::hardware);
}

TEST_F(ConfigLoaderTest, HardwareModeNeedsTheTelemetryToFitOnTheWire) {
  std::string robot_text = std::string(kRobotYaml) + kRobotHardwareYaml;
  robot_text.replace(robot_text.find("sample_period_s: 0.01"), 21, "sample_period_s: 0.004");
  const std::string robot = write("robot.yaml", robot_text);
  const std::string slow = write("slow.yaml", R"(mode: hardware
robot: robot.yaml
services:
  - { name: gateway, executable: ddsbot-serial-gateway, clock: true }
)");
  // A 55-byte frame of 10-bit bytes: 550 / 115200 = 4.77 ms > 4 ms; at
  // 1 Mbaud 0.55 ms. Reported at the robot file's hardware.baud (line 12).
  EXPECT_EQ(errors_of(slow),
            (std::vector<std::string>{
                robot + ":12:9: hardware.baud: 115200 baud carries a 55-byte telemetry frame in "
                        "4.77 ms, longer than the 4.00 ms sample period (robot.sample_period_s): "
                        "raise the baud rate (1000000 takes 0.55 ms) or lengthen the period"}));
  robot_text.replace(robot_text.find("baud: 115200"), 12, "baud: 1000000");
  write("robot.yaml", robot_text);
  EXPECT_NO_THROW(cfg::load_config(slow));
  // Simulated mode has no wire: the same robot is fine at any rate.
  robot_text.replace(robot_text.find("baud: 1000000"), 13, "baud: 115200");
  write("robot.yaml", robot_text);
  const std::string simulated = write("simulated.yaml", R"(robot: robot.yaml
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)");
  EXPECT_NO_THROW(cfg::load_config(simulated));
}

TEST_F(ConfigLoaderTest, StartingADiscoveryServerNeedsItsAddress) {
  // Once accepted silently, and nothing started.
  write_robot();
  const std::string path = write("graph.yaml", R"(robot: robot.yaml
dds:
  start_discovery_server: true
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)");
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{
                path + ":3:27: dds.start_discovery_server: true, but dds.discovery_server gives "
                       "no address to start it on (IPv4:PORT, such as 192.168.1.20:11811)"}));
}

// Shared memory alone reaches no other host: with peers or a discovery
// server, dds.transport shm is refused at its own line:column ("transport"
// at line 3, its value at column 14); on one host it is fine.
TEST_F(ConfigLoaderTest, SharedMemoryAloneIsForAGraphOnOneHost) {
  write_robot();
  const std::string services = "services:\n  - { name: plant, executable: ddsbot-plant, clock: true }\n";
  const std::string message =
      ":3:14: dds.transport: shm is shared memory only, which reaches no other host; a graph "
      "with dds.peers or dds.discovery_server needs udp or automatic";
  const std::string peers = write(
      "peers.yaml", "robot: robot.yaml\ndds:\n  transport: shm\n  peers: [10.0.0.1, 10.0.0.2]\n" + services);
  EXPECT_EQ(errors_of(peers), (std::vector<std::string>{peers + message}));
  const std::string server = write(
      "server.yaml",
      "robot: robot.yaml\ndds:\n  transport: shm\n  discovery_server: 10.0.0.1:11811\n" + services);
  EXPECT_EQ(errors_of(server), (std::vector<std::string>{server + message}));
  const std::string one_host = write("one_host.yaml", "robot: robot.yaml\ndds:\n  transport: shm\n" + services);
  EXPECT_EQ(cfg::load_config(one_host).dds.transport, cfg::DdsTransport::shm);
  // "  transport: " is 13 characters: the value at column 14 of line 3.
  const std::string secure = write(
      "secure.yaml", "robot: robot.yaml\ndds:\n  transport: shm\n  security: { keys: k }\n" + services);
  EXPECT_EQ(errors_of(secure),
            (std::vector<std::string>{secure +
                                      ":3:14: dds.transport: shm with dds.security: over shared "
                                      "memory alone Fast DDS 2.9.1's key exchange fails under "
                                      "load, and a service never matches the others; use "
                                      "automatic or udp"}));
  const std::string secure_automatic = write(
      "secure_automatic.yaml",
      "robot: robot.yaml\ndds:\n  transport: automatic\n  security: { keys: k }\n" + services);
  EXPECT_EQ(cfg::load_config(secure_automatic).dds.transport, cfg::DdsTransport::automatic);
}

// A bridge other machines can reach needs TLS and a token; a TLS pair is
// given whole. Each error points at the key it is about (line:column counted
// in the text below).
TEST_F(ConfigLoaderTest, ABridgeOffLoopbackNeedsTlsAndATokenAndTlsComesAsAPair) {
  write_robot();
  const std::string services = "services:\n  - { name: plant, executable: ddsbot-plant, clock: true }\n";
  const std::string open = write("open.yaml", "robot: robot.yaml\nbridge:\n  address: 0.0.0.0\n" + services);
  EXPECT_EQ(errors_of(open),
            (std::vector<std::string>{
                open + ":3:12: bridge.address: 0.0.0.0 lets other machines reach the bridge: it "
                       "then needs TLS and a token (bridge.tls_certificate, bridge.tls_key, "
                       "bridge.token_file; see docs/security.md), or bind 127.0.0.1"}));
  // TLS without a token is not enough off loopback either.
  const std::string no_token = write(
      "no_token.yaml", "robot: robot.yaml\nbridge:\n  address: 192.168.1.20\n  tls_certificate: c.pem\n"
                       "  tls_key: k.pem\n" + services);
  ASSERT_EQ(errors_of(no_token).size(), 1u);
  EXPECT_EQ(errors_of(no_token)[0].rfind(no_token + ":3:12: bridge.address: 192.168.1.20 lets", 0), 0u);
  // "  tls_certificate: c.pem": the value at column 20.
  const std::string half = write("half.yaml", "robot: robot.yaml\nbridge:\n  tls_certificate: c.pem\n" + services);
  EXPECT_EQ(errors_of(half), (std::vector<std::string>{
                                 half + ":3:20: bridge.tls_certificate: bridge.tls_certificate and "
                                        "bridge.tls_key go together: give both, or neither"}));
  // Off loopback with all three, and on loopback with none: both load.
  const std::string closed = write(
      "closed.yaml", "robot: robot.yaml\nbridge:\n  address: 0.0.0.0\n  tls_certificate: c.pem\n"
                     "  tls_key: k.pem\n  token_file: t\n" + services);
  EXPECT_EQ(cfg::load_config(closed).bridge.token_file, "t");
  const std::string local = write("local.yaml", "robot: robot.yaml\nbridge:\n  address: 127.0.0.1\n" + services);
  EXPECT_TRUE(cfg::load_config(local).bridge.tls_certificate.empty());
}

TEST_F(ConfigLoaderTest, HardwareModeTakesThePortAndTheWheelDirectionsFromTheRobotFile) {
  const std::string robot = write("robot.yaml", std::string(kRobotYaml) + kRobotHardwareYaml);
  const std::string graph = write("graph.yaml", R"(mode: hardware
robot: robot.yaml
services:
  - { name: gateway, executable: ddsbot-serial-gateway, clock: true }
)");
  const cfg::Config c = cfg::load_config(graph);
  ASSERT_TRUE(c.hardware.has_value());
  EXPECT_EQ(c.hardware->port, "/dev/ttyACM0");
  EXPECT_EQ(c.hardware->baud, 115200);
  EXPECT_FALSE(c.hardware->invert_left_encoder);
  EXPECT_TRUE(c.hardware->invert_right_encoder);
  EXPECT_FALSE(c.hardware->invert_left_motor);
  EXPECT_TRUE(c.hardware->invert_right_motor);
  // The effective config carries the block inside robot:, so a service reads the same.
  EXPECT_NE(cfg::to_yaml(c).find("invert_right_motor: true"), std::string::npos);
  // Without the block, hardware mode is refused at the robot file's map.
  write("robot.yaml", kRobotYaml);
  EXPECT_EQ(errors_of(graph),
            (std::vector<std::string>{
                robot + ":1:1: hardware: hardware mode needs the robot's hardware: block in its "
                        "robot file (port, baud and which wheels are mirrored: "
                        "invert_left_encoder, invert_right_encoder, invert_left_motor, "
                        "invert_right_motor); see config/robot.yaml"}));
  // Simulated mode does not need it.
  EXPECT_NO_THROW(cfg::load_config(graph, cfg::Overrides{cfg::Mode::simulated}));
  // In the block, no wheel direction is defaulted: each missing one is named.
  write("robot.yaml", std::string(kRobotYaml) + "hardware:\n  port: /dev/ttyACM0\n");
  const std::vector<std::string> missing = errors_of(graph);
  ASSERT_EQ(missing.size(), 4u);
  EXPECT_NE(missing[0].find("hardware.invert_left_encoder"), std::string::npos) << missing[0];
  // The old graph-config keys are unknown now, with their new place in the message's spirit.
  write("robot.yaml", std::string(kRobotYaml) + kRobotHardwareYaml);
  const std::string old = write("old.yaml", R"(mode: hardware
robot: robot.yaml
gateway: { port: /dev/ttyUSB0 }
services:
  - { name: gateway, executable: ddsbot-serial-gateway, clock: true }
)");
  const std::vector<std::string> old_errors = errors_of(old);
  ASSERT_EQ(old_errors.size(), 1u);
  EXPECT_NE(old_errors[0].find("gateway.port: unknown key 'port'"), std::string::npos)
      << old_errors[0];
}

TEST_F(ConfigLoaderTest, OnlyRegularFilesOfBoundedSizeAreRead) {
  const std::string path = write("main.yaml", std::string("robot: /dev/zero\n") + kOneService);
  EXPECT_EQ(errors_of(path),
            (std::vector<std::string>{path + ":1:8: robot: robot file "
                                             "'/dev/zero' is not a regular file"}));
  EXPECT_EQ(errors_of(dir_.string()),
            (std::vector<std::string>{dir_.string() + ":0:0: config file '" + dir_.string() +
                                      "' is not a regular file"}));
  const std::string big = write("big.yaml", std::string(cfg::kMaxConfigBytes + 1, '#'));
  EXPECT_EQ(errors_of(big), (std::vector<std::string>{big + ":0:0: config file '" + big +
                                                      "' is 1048577 bytes; a config may have at "
                                                      "most 1048576"}));
}

TEST_F(ConfigLoaderTest, ManyUnknownKeysCostLinearWork) {
  // Four times the keys must cost four times the work, not sixteen (as when
  // each key was compared with every other). The work is counted, not
  // timed: a time ratio once failed (9.08 against 8) while apt ran beside.
  write_robot();
  const auto work_for = [&](int keys) {
    std::string text = std::string("robot: robot.yaml\n") + kOneService;
    for (int i = 0; i < keys; ++i) text += "k" + std::to_string(i) + ": 1\n";
    const std::string path = write("many" + std::to_string(keys) + ".yaml", text);
    const std::size_t before = cfg::edit_distances_computed();
    try {
      cfg::load_config(path);
      ADD_FAILURE() << "unknown keys were accepted";
    } catch (const cfg::ConfigErrors& e) {
      EXPECT_EQ(e.errors().size(), static_cast<std::size_t>(keys));
      // The message lists the first 50 and counts the rest.
      EXPECT_NE(
          std::string(e.what()).find("... and " + std::to_string(keys - 50) + " more errors"),
          std::string::npos);
    }
    return cfg::edit_distances_computed() - before;
  };
  const std::size_t small = work_for(10000);
  const std::size_t large = work_for(40000);
  // Each unknown key is compared with the top level's declared keys only.
  const std::size_t declared = cfg::graph_table().params().size();
  EXPECT_EQ(small, 10000u * declared);
  EXPECT_EQ(large, 4 * small);
}

TEST_F(ConfigLoaderTest, TheEffectiveConfigReadsBackAsItself) {
  // The launcher hands this text to every service; it must load to the same
  // config, every double to the bit.
  const cfg::Config original =
      cfg::load_config(std::string(DDSBOT_SOURCE_DIR) + "/config/sim.yaml");
  const std::string text = cfg::to_yaml(original);
  const cfg::Config reread = cfg::load_config(write("effective.yaml", text));
  EXPECT_EQ(cfg::to_yaml(reread), text);
  EXPECT_EQ(reread.robot.wheel_radius_m, original.robot.wheel_radius_m);
  EXPECT_EQ(reread.plant.simulation.noise.power, original.plant.simulation.noise.power);
  EXPECT_EQ(reread.scenario.segments.size(), original.scenario.segments.size());
  EXPECT_EQ(reread.services[5].only_in_mode, cfg::Mode::hardware);
  EXPECT_FALSE(reread.services[1].only_in_mode.has_value());
  // A value with no short decimal form survives too.
  cfg::Config odd = original;
  odd.controller.kp_v_s_per_rad = 0.1 + 0.2;  // 0.30000000000000004
  EXPECT_EQ(cfg::load_config(write("odd.yaml", cfg::to_yaml(odd))).controller.kp_v_s_per_rad,
            0.1 + 0.2);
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
  EXPECT_STREQ(cfg::to_string(ddsbot::core::IntegrationMethod::euler), "euler");
  EXPECT_STREQ(cfg::to_string(ddsbot::core::SegmentKind::straight), "straight");
  EXPECT_STREQ(cfg::to_string(ddsbot::core::ReferenceSource::body), "body");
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

namespace {

TEST_F(ConfigLoaderTest, TheServicesListMayBeAFileOfItsOwn) {
  write_robot();
  write("graph/services.yaml",
        "- { name: plant, executable: ddsbot-plant, clock: true }\n"
        "- { name: odometry, executable: ddsbot-odometry }\n");
  const std::string path = write("main.yaml", "robot: robot.yaml\nservices: graph/services.yaml\n");
  const cfg::Config c = cfg::load_config(path);
  ASSERT_EQ(c.services.size(), 2u);
  EXPECT_EQ(c.services[1].name, "odometry");
  EXPECT_EQ(c.services[1].line, 2);
  EXPECT_EQ(c.services[1].file, (dir_ / "graph/services.yaml").string());
}

TEST_F(ConfigLoaderTest, AServicesFilesErrorsNameThatFile) {
  write_robot();
  const std::string services =
      write("services.yaml",
            "- { name: plant, executable: ddsbot-plant, clock: true }\n"
            "- { name: odometry, executable: ddsbot-odometry, restrat: never }\n");
  const std::string path = write("main.yaml", "robot: robot.yaml\nservices: services.yaml\n");
  const std::vector<std::string> errors = errors_of(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind(services + ":2:", 0), 0u) << errors[0];
  EXPECT_NE(errors[0].find("restrat"), std::string::npos) << errors[0];
  // A missing file is reported at the key, as for the robot file.
  const std::string missing = write("missing.yaml", "robot: robot.yaml\nservices: nope.yaml\n");
  const std::string nope = fs::absolute(dir_ / "nope.yaml").lexically_normal().string();
  EXPECT_EQ(errors_of(missing),
            (std::vector<std::string>{missing + ":2:11: services: services file '" + nope +
                                      "' does not exist"}));
}

TEST_F(ConfigLoaderTest, TrueMotorsAreAbsentUnlessGivenAndThenNeedBothWheels) {
  write_robot();
  const cfg::Config plain =
      cfg::load_config(write("plain.yaml", std::string("robot: robot.yaml\n") + kOneService));
  EXPECT_FALSE(plain.plant.simulation.true_motors.has_value());
  const cfg::Config given = cfg::load_config(write("given.yaml", std::string(R"(robot: robot.yaml
plant:
  true_motors:
    left: { gain_rad_per_v_s: 1.9, sigma_per_s: 4.5 }
    right: { gain_rad_per_v_s: 2.5, sigma_per_s: 15 }
)") + kOneService));
  ASSERT_TRUE(given.plant.simulation.true_motors.has_value());
  EXPECT_DOUBLE_EQ((*given.plant.simulation.true_motors)[ddsbot::core::Side::right].sigma_per_s,
                   15.0);
  // The effective config carries them, and reads back the same.
  EXPECT_EQ(cfg::to_yaml(cfg::load_config(write("again.yaml", cfg::to_yaml(given)))),
            cfg::to_yaml(given));
  const std::vector<std::string> errors =
      errors_of(write("half.yaml", std::string(R"(robot: robot.yaml
plant:
  true_motors:
    left: { gain_rad_per_v_s: 1.9, sigma_per_s: 4.5 }
)") + kOneService));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("plant.true_motors.right"), std::string::npos) << errors[0];
}

TEST_F(ConfigLoaderTest, AVoltageSegmentReadsItsVoltage) {
  write_robot();
  const cfg::Config c = cfg::load_config(write("main.yaml", std::string(R"(robot: robot.yaml
scenario:
  segments:
    - { type: voltage, duration_s: 2.0, voltage_v: 3.0 }
)") + kOneService));
  ASSERT_EQ(c.scenario.segments.size(), 1u);
  EXPECT_EQ(c.scenario.segments[0].kind, ddsbot::core::SegmentKind::voltage);
  EXPECT_DOUBLE_EQ(c.scenario.segments[0].voltage_v, 3.0);
  // A speed is not a voltage segment's key.
  const std::vector<std::string> errors =
      errors_of(write("bad.yaml", std::string(R"(robot: robot.yaml
scenario:
  segments:
    - { type: voltage, velocity_rad_s: 1.0 }
)") + kOneService));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("velocity_rad_s"), std::string::npos) << errors[0];
}

TEST_F(ConfigLoaderTest, EveryShippedExperimentLoads) {
  for (const char* name : {"open_loop_step", "closed_loop_step", "square_path", "figure_eight"}) {
    const std::string path =
        std::string(DDSBOT_SOURCE_DIR) + "/config/experiments/" + name + ".yaml";
    EXPECT_NO_THROW(cfg::load_config(path)) << path;
  }
}

}  // namespace

namespace {

TEST_F(ConfigLoaderTest, PeersAreIpv4AddressesAndHostsAreLabels) {
  write_robot();
  const cfg::Config c = cfg::load_config(write("ok.yaml", std::string(R"(robot: robot.yaml
dds:
  peers: [192.168.1.20, 192.168.1.21]
services:
  - { name: plant, executable: ddsbot-plant, clock: true, host: robot }
)")));
  EXPECT_EQ(c.dds.peers, (std::vector<std::string>{"192.168.1.20", "192.168.1.21"}));
  EXPECT_EQ(c.services[0].host, "robot");
  const std::string bad = write("bad.yaml", std::string(R"(robot: robot.yaml
dds:
  peers: [192.168.1.20, robot.local]
services:
  - { name: plant, executable: ddsbot-plant, clock: true, host: "my robot" }
)"));
  const std::vector<std::string> errors = errors_of(bad);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], bad + ":3:25: dds.peers[1]: expected an IPv4 address such as 192.168.1.20 "
                             "(got 'robot.local')");
  EXPECT_NE(errors[1].find("services[0].host"), std::string::npos) << errors[1];
}

TEST_F(ConfigLoaderTest, Ros2NamesAreRos2sAndTheRobotNameIsOneToken) {
  write("robot_a.yaml", std::string(kRobotYaml) + "name: robot_a\n");
  const cfg::Config c = cfg::load_config(write("ok.yaml", std::string(R"(robot: robot_a.yaml
ros2:
  namespace: /fleet/{robot}
  discovery: localhost
  cmd_vel_stamped: false
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)")));
  EXPECT_EQ(c.robot_name, "robot_a");
  EXPECT_EQ(c.ros2.ros_namespace, "/fleet/{robot}");
  EXPECT_EQ(cfg::with_robot_name(c.ros2.ros_namespace, c.robot_name), "/fleet/robot_a");
  EXPECT_EQ(c.ros2.frame_prefix, "{robot}/");  // the default
  EXPECT_EQ(c.ros2.discovery, cfg::Ros2Discovery::localhost);
  EXPECT_FALSE(c.ros2.cmd_vel_stamped);

  write("robot_bad.yaml", std::string(kRobotYaml) + "name: 2nd robot\n");
  const std::string bad = write("bad.yaml", std::string(R"(robot: robot_bad.yaml
ros2:
  namespace: robot_a/
  frame_prefix: robot_a
  base_frame: "base link"
  domain_id: 300
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)"));
  const std::vector<std::string> errors = errors_of(bad);
  ASSERT_EQ(errors.size(), 5u) << ::testing::PrintToString(errors);
  EXPECT_EQ(errors[0], bad + ":3:14: ros2.namespace: expected / or an absolute ROS 2 namespace "
                             "such as /robot_a (tokens of letters, digits and _, not starting "
                             "with a digit; {robot} for robot.name), got 'robot_a/'");
  EXPECT_EQ(errors[1], bad + ":4:17: ros2.frame_prefix: expected empty or a prefix ending in / "
                             "such as robot_a/ ({robot} for robot.name), got 'robot_a'");
  EXPECT_NE(errors[2].find(":5:15: ros2.base_frame: expected a frame id"), std::string::npos)
      << errors[2];
  EXPECT_NE(errors[3].find(":6:14: ros2.domain_id:"), std::string::npos) << errors[3];
  EXPECT_NE(errors[4].find("robot_bad.yaml"), std::string::npos) << errors[4];
  EXPECT_NE(errors[4].find("name: expected a ROS 2 name token such as robot_a"), std::string::npos)
      << errors[4];
}

// controller.limits, as docs/live.md and docs/model-and-control.md write it.
TEST_F(ConfigLoaderTest, TheLimiterIsConfiguredUnderControllerLimits) {
  write_robot();
  const cfg::Config c = cfg::load_config(write("ok.yaml", std::string(R"(robot: robot.yaml
controller:
  limits:
    linear: { max_speed: 0.3, max_reverse_speed: 0.1, max_acceleration: 0.5, max_deceleration: 1.0 }
    angular: { max_speed: 2.0, max_jerk: 40.0 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)")));
  EXPECT_EQ(c.controller.limits.linear.max_speed, 0.3);
  EXPECT_EQ(c.controller.limits.linear.max_reverse_speed, 0.1);
  EXPECT_EQ(c.controller.limits.linear.max_acceleration, 0.5);
  EXPECT_EQ(c.controller.limits.linear.max_deceleration, 1.0);
  EXPECT_EQ(c.controller.limits.angular.max_speed, 2.0);
  EXPECT_EQ(c.controller.limits.angular.max_jerk, 40.0);
  EXPECT_EQ(c.controller.limits.angular.max_acceleration, 0.0);  // the default: no limit
  const std::string bad = write("bad.yaml", std::string(R"(robot: robot.yaml
controller:
  limits:
    linear: { max_speed: -1 }
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
)"));
  const std::vector<std::string> errors = errors_of(bad);
  ASSERT_EQ(errors.size(), 1u) << ::testing::PrintToString(errors);
  EXPECT_NE(errors[0].find(bad + ":4:26: controller.limits.linear.max_speed:"), std::string::npos)
      << errors[0];
}

}  // namespace
