// identified.yaml: written by the pure library, read back by the design
// command, and taken as it is by a robot constants file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "ddsbot_config/config_loader.hpp"
#include "ddsbot_identification/identified_yaml.hpp"
#include "commands/model_file.hpp"
#include "scratch_dir.hpp"
#include "step_data.hpp"
#include "commands/sysid.hpp"

namespace ddsbot::testing {
namespace {

std::string fresh_dir(const std::string& name) { return scratch_dir("sysid_" + name); }

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

sysid::Identification fitted(double k, double sigma) {
  sysid::Identification id;
  id.motor = {k, sigma};
  id.gain_std = 0.0026;
  id.sigma_std = 0.037;
  id.delay_s = 0.0012;
  id.fit_percent = 99.94;
  id.velocity_fit_percent = 95.6;
  id.samples = 401;
  id.usable = true;
  return id;
}

TEST(IdentifiedYaml, ReadsBackToFiveDigits) {
  const std::string path = fresh_dir("read_back") + "/identified.yaml";
  write(path, sysid::identified_yaml("run.mat",
                                     {{fitted(2.201234, 5.003149), fitted(1.87654321, 15.04321)}}));
  const auto motors = launcher::read_motors(path);
  EXPECT_DOUBLE_EQ(motors[core::Side::left].gain_rad_per_v_s, 2.2012);
  EXPECT_DOUBLE_EQ(motors[core::Side::left].sigma_per_s, 5.0031);
  EXPECT_DOUBLE_EQ(motors[core::Side::right].gain_rad_per_v_s, 1.8765);
  EXPECT_DOUBLE_EQ(motors[core::Side::right].sigma_per_s, 15.043);
}

TEST(IdentifiedYaml, SaysWhereItComesFromAndHowWellItFits) {
  const std::string text = sysid::identified_yaml("run.mat", {{fitted(2.2, 5.0), std::nullopt}});
  EXPECT_EQ(text.rfind("# identified by ddsbot sysid from run.mat on 401 samples; fit 99.9 % / "
                       "95.6 %\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("  left: { gain_rad_per_v_s: 2.2, sigma_per_s: 5 }   # +- 0.0026, 0.037; "
                      "delay 1.2 ms\n"),
            std::string::npos)
      << text;
  // The course's `data` has one wheel; robot.yaml needs two.
  EXPECT_NE(text.find("  right: { gain_rad_per_v_s: 2.2, sigma_per_s: 5 }   # not in the "
                      "recording: the left wheel's values\n"),
            std::string::npos)
      << text;
  EXPECT_THROW(sysid::identified_yaml("x", {}), std::invalid_argument);
}

TEST(IdentifiedYaml, IsAMotorsBlockARobotFileTakesAsItIs) {
  const std::string dir = fresh_dir("robot_file");
  write(dir + "/robot.yaml",
        "wheel_radius_m: 0.035\nwheel_base_m: 0.20\ncounts_per_rev: 3200\nbattery_v: 7.8\n"
        "pwm_max: 255\nsample_period_s: 0.01\n" +
            sysid::identified_yaml("run.mat", {{fitted(2.05, 4.6), fitted(2.35, 5.4)}}));
  write(dir + "/graph.yaml",
        "robot: robot.yaml\nservices:\n  - { name: plant, executable: ddsbot-plant, clock: true "
        "}\n");
  const config::Config config = config::load_config(dir + "/graph.yaml");
  EXPECT_DOUBLE_EQ(config.robot.motors[core::Side::left].sigma_per_s, 4.6);
  EXPECT_DOUBLE_EQ(config.robot.motors[core::Side::right].gain_rad_per_v_s, 2.35);
  // And design reads the motors of that graph config through its robot file.
  EXPECT_DOUBLE_EQ(launcher::read_motors(dir + "/graph.yaml")[core::Side::right].sigma_per_s, 5.4);
}

TEST(ModelFile, ReadsTheRepositorysRobot) {
  const auto motors = launcher::read_motors(DDSBOT_SOURCE_DIR "/config/robot.yaml");
  EXPECT_DOUBLE_EQ(motors[core::Side::left].gain_rad_per_v_s, 2.2);
  EXPECT_DOUBLE_EQ(motors[core::Side::right].sigma_per_s, 5.0);
}

TEST(ModelFile, ErrorsNameTheFileAndTheKey) {
  const std::string dir = fresh_dir("model_errors");
  write(dir + "/no_motors.yaml", "wheel_radius_m: 0.035\n");
  write(dir + "/no_sigma.yaml", "motors:\n  left: { gain_rad_per_v_s: 2.2 }\n  right: {}\n");
  write(dir + "/negative.yaml",
        "motors:\n  left: { gain_rad_per_v_s: -2.2, sigma_per_s: 5 }\n"
        "  right: { gain_rad_per_v_s: 2.2, sigma_per_s: 5 }\n");
  const std::pair<const char*, const char*> cases[] = {
      {"/no_motors.yaml", "no motors: block"},
      {"/no_sigma.yaml", "motors.left: no sigma_per_s"},
      {"/negative.yaml", "motors.left.gain_rad_per_v_s: must be > 0"},
      {"/missing.yaml", "cannot read"}};
  for (const auto& [file, fragment] : cases) {
    try {
      launcher::read_motors(dir + file);
      ADD_FAILURE() << file;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(dir + file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

TEST(SysidCommand, AFolderStandsForTheRecordingInIt) {
  // `ddsbot sysid DIR` once said "unknown recording type ''".
  const std::filesystem::path dir = fresh_dir("folder");
  EXPECT_EQ(::ddsbot::launcher::run_sysid(::ddsbot::launcher::SysidRequest{dir.string(), "", 0.0, ""}), 2);
  recording::write_tsv(record_step(StepRun{}), (dir / "recording.tsv").string());
  EXPECT_EQ(::ddsbot::launcher::run_sysid(::ddsbot::launcher::SysidRequest{dir.string(), "", 0.0, ""}), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "identified.yaml"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ddsbot::testing
