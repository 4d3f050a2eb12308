// The command line refuses what it cannot run before anything starts, and
// `check` says exactly what `launch` would.
#include <gtest/gtest.h>

#include <filesystem>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

LaunchResult ddsbot(const std::vector<std::string>& args) {
  std::vector<std::string> argv{bin_path("ddsbot")};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, std::chrono::seconds(30));
}

TEST(CommandLine, DurationIsCheckedAgainstItsDeclaration) {
  const std::string sim = source_path("config/sim.yaml");
  const struct {
    const char* value;
    const char* message;
  } cases[] = {
      {"abc", "error: --duration: expected a finite number (s), got 'abc'"},
      {"nan", "error: --duration: expected a finite number (s), got 'nan'"},
      {"1e308",
       "error: --duration: must be >= 0 and <= 10000000 s, like run.duration_s (got "
       "1e308)"},
      {"-1", "error: --duration: must be >= 0 and <= 10000000 s, like run.duration_s (got -1)"},
  };
  for (const auto& c : cases) {
    const LaunchResult run = ddsbot({"launch", sim, "--domain", "170", "--duration", c.value});
    EXPECT_EQ(run.exit_code, 2) << c.value << "\n" << run.text();
    EXPECT_TRUE(run.has_line(c.message)) << run.text();
    EXPECT_TRUE(run.pids.empty()) << run.text();
    EXPECT_LT(run.text().size(), 300u) << "a readable message, not a 309-digit range";
  }
}

// The effective config's `robot:` block, every line of it (the constants
// and the hardware block), as `check --effective` prints it.
std::string robot_block(const LaunchResult& check) {
  std::string block;
  bool inside = false;
  for (const std::string& line : check.lines) {
    if (line == "robot:") inside = true;
    else if (inside && !line.empty() && line[0] != ' ') break;
    if (inside) block += line + "\n";
  }
  return block;
}

TEST(CommandLine, EveryShippedExperimentDrivesTheRobotOfHardwareYaml) {
  // On the robot (--mode hardware) an experiment must use the robot's own
  // port, rate, wheel directions and constants: those of hardware.yaml. An
  // experiment that drops the inversions drives a mirrored robot in a spin
  // while odometry reports a straight run.
  const LaunchResult reference =
      ddsbot({"check", source_path("config/hardware.yaml"), "--effective"});
  ASSERT_EQ(reference.exit_code, 0) << reference.text();
  const std::string robot = robot_block(reference);
  ASSERT_NE(robot.find("    invert_right_motor: true\n"), std::string::npos) << robot;
  ASSERT_NE(robot.find("    invert_right_encoder: true\n"), std::string::npos) << robot;
  std::size_t experiments = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_path("config/experiments"))) {
    if (entry.path().extension() != ".yaml") continue;
    const LaunchResult check =
        ddsbot({"check", entry.path().string(), "--mode", "hardware", "--effective"});
    EXPECT_EQ(check.exit_code, 0) << entry.path() << "\n" << check.text();
    EXPECT_EQ(robot_block(check), robot) << entry.path();
    ++experiments;
  }
  EXPECT_GE(experiments, 4u);
}

TEST(CommandLine, EveryShippedGraphConfigChecks) {
  // Every config/*.yaml and config/experiments/*.yaml is a graph a user may
  // launch, but the robot files and the shared services list.
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(source_path("config"))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".yaml" || name == "robot.yaml" ||
        name == "simulated_uno.yaml" || name == "services.yaml") {
      continue;
    }
    const LaunchResult run = ddsbot({"check", entry.path().string()});
    EXPECT_EQ(run.exit_code, 0) << entry.path() << "\n" << run.text();
    ++checked;
  }
  // sim, hardware, simavr; open_loop_step, closed_loop_step, square_path, figure_eight
  EXPECT_GE(checked, 7);
}

TEST(CommandLine, CheckRefusesWhatLaunchRefuses) {
  const std::string dir = make_test_dir("check_agrees");
  const std::string modes_dir = make_test_dir("check_agrees_modes");
  const std::string unknown = write_graph(dir, R"(
services:
  - { name: plant, executable: ddsbot-plant, clock: true }
  - { name: helper, executable: ddsbot-no-such-program }
)");
  const std::string expected = unknown +
                               ":5:5: services[1].executable: program "
                               "'ddsbot-no-such-program' not found next to the "
                               "launcher or on PATH (mode simulated)";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", unknown},
        std::vector<std::string>{"launch", unknown, "--domain", "171"}}) {
    const LaunchResult run = ddsbot(args);
    EXPECT_EQ(run.exit_code, 2) << run.text();
    EXPECT_TRUE(run.has_line(expected)) << run.text();
  }
  // A program only hardware mode starts is checked in that mode, by both.
  const std::string modes = write_graph(modes_dir, R"(
services:
  - { name: plant, executable: ddsbot-plant, clock: true, only_in_mode: simulated }
  - { name: gateway, executable: ddsbot-no-such-gateway, clock: true, only_in_mode: hardware }
)");
  EXPECT_EQ(ddsbot({"check", modes}).exit_code, 0);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", modes, "--mode", "hardware"},
        std::vector<std::string>{"launch", modes, "--mode", "hardware", "--domain", "171"}}) {
    const LaunchResult run = ddsbot(args);
    EXPECT_EQ(run.exit_code, 2) << run.text();
    EXPECT_TRUE(
        run.has_line("services[1].executable: program 'ddsbot-no-such-gateway' not found "
                     "next to the launcher or on PATH (mode hardware)"))
        << run.text();
  }
}

TEST(CommandLine, AnUnusableTraceFolderIsRefusedBeforeAnythingStarts) {
  const std::string dir = make_test_dir("bad_trace_dir");
  write_file(dir + "/a_file", "not a folder");
  const LaunchResult run = ddsbot({"launch", source_path("config/sim.yaml"), "--domain", "172",
                                   "--trace-dir", dir + "/a_file/traces"});
  EXPECT_EQ(run.exit_code, 2) << run.text();
  EXPECT_TRUE(run.has_line("--trace-dir:0:0: cannot create folder '" + dir + "/a_file/traces'"))
      << run.text();
  EXPECT_TRUE(run.pids.empty()) << run.text();
}

TEST(CommandLine, AGraphWithoutAClockIsRefused) {
  // It would never end: nothing in it ends the run.
  const std::string dir = make_test_dir("no_clock");
  const std::string config = write_graph(dir, R"(
services:
  - { name: controller_left, executable: ddsbot-wheel-controller, args: [--wheel, left] }
)");
  const LaunchResult run = ddsbot({"launch", config, "--domain", "173", "--duration", "5"});
  EXPECT_EQ(run.exit_code, 2) << run.text();
  EXPECT_TRUE(
      run.has_line("services: mode 'simulated' needs exactly one service with 'clock: "
                   "true'"))
      << run.text();
}

TEST(CommandLine, ParamsPrintsEveryKeyAndCheckPrintsTheEffectiveConfig) {
  const LaunchResult params = ddsbot({"params"});
  EXPECT_EQ(params.exit_code, 0) << params.text();
  for (const char* key :
       {"plant.lockstep_timeout_s", "run.duration_s", "scenario.segments[].type",
        "services[].clock", "motors.<wheel>.gain_rad_per_v_s", "wheel_radius_m"}) {
    EXPECT_TRUE(params.has_line(std::string("  ") + key + " ")) << key << "\n" << params.text();
  }
  const LaunchResult check = ddsbot({"check", source_path("config/sim.yaml"), "--effective"});
  EXPECT_EQ(check.exit_code, 0) << check.text();
  EXPECT_TRUE(check.has_line("  startup_timeout_s: 20")) << check.text();
  EXPECT_TRUE(check.has_line("ok (5 services in mode simulated)")) << check.text();
}

}  // namespace
}  // namespace ddsbot::testing

namespace ddsbot::testing {
namespace {

TEST(CommandLine, HostNeedsARunIdAndALabelTheConfigHas) {
  const std::string dir = make_test_dir("host_option");
  const std::string config = write_graph(dir, R"(
services:
  - { name: plant, executable: ddsbot-plant, clock: true, host: robot }
  - { name: odometry, executable: ddsbot-odometry, host: laptop }
)");
  const LaunchResult no_id = ddsbot({"launch", config, "--host", "robot"});
  EXPECT_EQ(no_id.exit_code, 2) << no_id.text();
  EXPECT_TRUE(no_id.has_line("error: --host needs --run-id")) << no_id.text();
  const LaunchResult unknown = ddsbot({"launch", config, "--host", "kitchen", "--run-id", "x1"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.text();
  EXPECT_TRUE(unknown.has_line(
      "error: --host kitchen: no service of mode simulated has `host: kitchen` (hosts in the "
      "config: robot, laptop)"))
      << unknown.text();
}

TEST(CommandLine, OnlyNeedsARunIdAndNamesOfTheGraphsServices) {
  const std::string dir = make_test_dir("only_option");
  const std::string config = write_graph(dir, default_services("never", 0.2));
  const LaunchResult no_id = ddsbot({"launch", config, "--only", "plant"});
  EXPECT_EQ(no_id.exit_code, 2) << no_id.text();
  EXPECT_TRUE(
      no_id.has_line("error: --only needs --run-id: the rest of the graph must join the "
                     "same run (e.g. --run-id lab-1 here and for the other services)"))
      << no_id.text();
  const LaunchResult unknown =
      ddsbot({"launch", config, "--only", "plant,planet", "--run-id", "x1"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.text();
  EXPECT_TRUE(unknown.has_line(
      "error: --only planet: no service of mode simulated is named 'planet' (services: plant, "
      "controller_left, controller_right, odometry, scenario)"))
      << unknown.text();
  const LaunchResult both =
      ddsbot({"launch", config, "--only", "plant", "--host", "robot", "--run-id", "x1"});
  EXPECT_EQ(both.exit_code, 2) << both.text();
  EXPECT_TRUE(both.has_line("--host excludes --only")) << both.text();
}

TEST(CommandLine, PeersWithoutThisHostAreRefusedBeforeAnythingStarts) {
  const std::string dir = make_test_dir("peers_elsewhere");
  const std::string config = write_graph(dir, std::string(R"(
dds:
  peers: [203.0.113.7, 203.0.113.8]
)") + default_services("never", 0.2));
  const LaunchResult run = ddsbot({"check", config});
  EXPECT_EQ(run.exit_code, 2) << run.text();
  EXPECT_TRUE(run.has_line("dds.peers: none of them is an address of this host")) << run.text();
}

}  // namespace
}  // namespace ddsbot::testing
