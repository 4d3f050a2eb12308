// ddsbot design's prediction against the real graph: the closed-loop step
// in lockstep with the designed gain, tick for tick; and the whole chain of
// the experiments on the simulated robot: record an open-loop step, identify
// it, design from the result.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

namespace column = recording::column;
using core::Side;

// The course's step (3.5) with the course's noise, seeded, and a command that
// takes effect 2 ms after its sample: everything the prediction must mirror.
const char* const kSections = R"(
plant:
  clock: lockstep
  command_delay_s: 0.002
  noise: { enabled: true, power: 1.0e-4, sample_time_s: 0.01, seed: 7 }
scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }
)";

// The number after `key: ` on the line of the output that has it.
double value_after(const LaunchResult& result, const std::string& key) {
  for (const std::string& line : result.lines) {
    const std::size_t at = line.find(key + ": ");
    if (at != std::string::npos) return std::stod(line.substr(at + key.size() + 2));
  }
  ADD_FAILURE() << "no '" << key << "' in:\n" << result.text();
  return std::nan("");
}

TEST(DesignCheck, PredictionReproducesTheLockstepRunExactly) {
  const std::string dir = make_test_dir("design_check");
  const std::string services = default_services("never", 0.2);
  const std::string model_config = dir + "/model.yaml";
  write_file(model_config, graph_config(std::string(kSections) + services));

  const LaunchResult design =
      run_program({bin_path("ddsbot"), "design", "--gain", "2.2", "--sigma", "5", "--config",
                   model_config, "--prediction-out", dir + "/prediction.tsv"},
                  std::chrono::seconds(30));
  ASSERT_EQ(design.exit_code, 0) << design.text();
  // 4/2.2 = 1.818, +5 % = 1.909, up to two digits: the course's 2.0.
  const double kp = value_after(design, "kp_v_s_per_rad");
  EXPECT_EQ(kp, 2.0);

  const std::string graph = write_graph(
      dir, std::string(kSections) + "controller: { kp_v_s_per_rad: " + std::to_string(kp) +
               ", ki_v_per_rad: " + std::to_string(value_after(design, "ki_v_per_rad")) + " }\n" +
               services);
  const LaunchResult run =
      run_launch(graph, 123, {"--duration", "4", "--trace-dir", dir}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();

  // Exact, not within a tolerance: the prediction runs the same core code
  // (DiffDrivePlant, WheelControlLoop) on the same doubles (the config is
  // handed on with 17 digits, both files print round-trip exact), with the
  // same noise generator and seed, in the same order, and IEEE arithmetic is
  // deterministic. Any difference is a tick or a reference out of step with
  // the graph: what this test is for.
  const recording::Recording predicted = recording::read_recording(dir + "/prediction.tsv");
  const CsvTable plant = read_csv(dir + "/plant.csv");
  ASSERT_EQ(plant.rows.size(), 401u);
  ASSERT_EQ(predicted.rows(), 401u);
  for (Side side : core::kSides) {
    const std::string wheel = core::name(side);
    const auto& true_rad_s = predicted.at(column::wheel(side, column::kPredictedVelocity));
    const auto& applied_v = predicted.at(column::wheel(side, column::kVoltage));
    const auto& counts = predicted.at(column::wheel(side, column::kCounts));
    const auto& command_v = predicted.at(column::wheel(side, column::kCommand));
    for (std::size_t k = 0; k < plant.rows.size(); ++k) {
      const auto& row = plant.rows[k];
      ASSERT_EQ(row[plant.column(wheel + "_true_rad_s")], true_rad_s[k]) << wheel << " tick " << k;
      ASSERT_EQ(row[plant.column(wheel + "_applied_v")], applied_v[k]) << wheel << " tick " << k;
      ASSERT_EQ(row[plant.column(wheel + "_counts")], counts[k]) << wheel << " tick " << k;
      // The plant's row k shows the command it stepped with: the answer to state k-1.
      const double requested = k == 0 ? 0.0 : command_v[k - 1];
      ASSERT_EQ(row[plant.column(wheel + "_requested_v")], requested) << wheel << " tick " << k;
    }
    // And what the controller measured and commanded, state by state.
    const CsvTable controller = read_csv(dir + "/controller_" + wheel + ".csv");
    const auto& measured = predicted.at(column::wheel(side, column::kVelocity));
    ASSERT_EQ(controller.rows.size(), 401u);
    for (const auto& row : controller.rows) {
      const auto k = static_cast<std::size_t>(row[controller.column("state_seq")]);
      ASSERT_EQ(row[controller.column("voltage_v")], command_v[k]) << wheel << " state " << k;
      if (k > 0) {
        ASSERT_EQ(row[controller.column("measured_rad_s")], measured[k]) << wheel << " state " << k;
      }
    }
  }
}

TEST(DesignCheck, RecordIdentifyDesignOnTheSimulatedRobot) {
  // config/experiments/open_loop_step.yaml: 3 V from 1 s to 3 s on motors
  // whose truth (left K = 2.05, sigma = 4.6; right 2.35, 5.4) differs from
  // robot.yaml's model, with the course's noise. sysid must find the truth
  // within 2 % (its spread there is 0.1-0.2 % for K, 0.5-1 % for sigma).
  const std::string dir = make_test_dir("record_identify_design");
  const LaunchResult run = run_launch(source_path("config/experiments/open_loop_step.yaml"), 191,
                                      {"--out", dir + "/step"}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();

  const LaunchResult sysid =
      run_program({bin_path("ddsbot"), "sysid", dir + "/step/recording.mat", "--battery-v", "7.8"},
                  std::chrono::seconds(30));
  ASSERT_EQ(sysid.exit_code, 0) << sysid.text();
  const std::string identified = read_file(dir + "/step/identified.yaml");
  const auto number_after = [&](const std::string& wheel, const std::string& key) {
    const std::size_t line = identified.find("  " + wheel + ": ");
    EXPECT_NE(line, std::string::npos) << identified;
    return std::stod(identified.substr(identified.find(key + ": ", line) + key.size() + 2));
  };
  EXPECT_NEAR(number_after("left", "gain_rad_per_v_s"), 2.05, 0.02 * 2.05) << identified;
  EXPECT_NEAR(number_after("left", "sigma_per_s"), 4.6, 0.02 * 4.6) << identified;
  EXPECT_NEAR(number_after("right", "gain_rad_per_v_s"), 2.35, 0.02 * 2.35) << identified;
  EXPECT_NEAR(number_after("right", "sigma_per_s"), 5.4, 0.02 * 5.4) << identified;

  // The weaker left motor sets the gain: 4/2.05 = 1.951, +5 % = 2.049, up: 2.1.
  const LaunchResult design =
      run_program({bin_path("ddsbot"), "design", "--model", dir + "/step/identified.yaml"},
                  std::chrono::seconds(30));
  ASSERT_EQ(design.exit_code, 0) << design.text();
  EXPECT_EQ(value_after(design, "kp_v_s_per_rad"), 2.1) << design.text();

  // The MCAP the tables were derived from says the same: sysid reads it to
  // the same constants, and design takes it as its model.
  const LaunchResult from_mcap =
      run_program({bin_path("ddsbot"), "sysid", dir + "/step/recording.mcap", "--battery-v",
                   "7.8", "--out", dir + "/from_mcap.yaml"},
                  std::chrono::seconds(30));
  ASSERT_EQ(from_mcap.exit_code, 0) << from_mcap.text();
  const std::string mcap_identified = read_file(dir + "/from_mcap.yaml");
  const auto strip_source = [](const std::string& text) { return text.substr(text.find('\n')); };
  EXPECT_EQ(strip_source(mcap_identified), strip_source(identified));
  const LaunchResult design_mcap =
      run_program({bin_path("ddsbot"), "design", "--model", dir + "/step/recording.mcap"},
                  std::chrono::seconds(30));
  ASSERT_EQ(design_mcap.exit_code, 0) << design_mcap.text();
  EXPECT_EQ(value_after(design_mcap, "kp_v_s_per_rad"), 2.1) << design_mcap.text();
}

TEST(DesignCheck, ARefusedProposalNamesTheLargestFractionThatWorks) {
  const auto design = [](const std::vector<std::string>& args) {
    std::vector<std::string> argv{bin_path("ddsbot"), "design", "--config",
                                  source_path("config/sim.yaml")};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_program(argv, std::chrono::seconds(30));
  };
  const LaunchResult refused = design({"--gain", "2.2", "--sigma", "5", "--fraction", "0.99"});
  EXPECT_EQ(refused.exit_code, 1) << refused.text();
  EXPECT_FALSE(refused.has_line("paste into your graph config")) << refused.text();
  std::string fraction;
  for (const std::string& line : refused.lines) {
    const std::string key = "the largest fraction that works: --fraction ";
    if (line.rfind(key, 0) == 0) fraction = line.substr(key.size(), 5);
  }
  ASSERT_FALSE(fraction.empty()) << refused.text();
  // Kp <= 7.8 V on a 1 rad/s error keeps the command below the battery:
  // f/(1-f) <= 7.8*2.2/1.05 = 16.34, f <= 0.942.
  EXPECT_LE(std::stod(fraction), 0.943);
  EXPECT_GE(std::stod(fraction), 0.9);
  const LaunchResult works = design({"--gain", "2.2", "--sigma", "5", "--fraction", fraction});
  EXPECT_EQ(works.exit_code, 0) << works.text();
  EXPECT_TRUE(works.has_line("paste into your graph config (e.g. config/sim.yaml):"));
  const LaunchResult weak = design({"--gain", "1e-6", "--sigma", "5"});
  EXPECT_EQ(weak.exit_code, 1) << weak.text();
  EXPECT_TRUE(weak.has_line("  Kp = 4.2e+06 is above controller.kp_v_s_per_rad's range (<= 1000)"))
      << weak.text();
}

}  // namespace
}  // namespace ddsbot::testing
