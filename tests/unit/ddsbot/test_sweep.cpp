// `ddsbot sweep`'s pure pieces: the plan (keys, values, combinations, the
// limits), the per-run config, and the metrics read back from a run's traces,
// against values worked out by hand below.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "commands/sweep_config.hpp"
#include "commands/sweep_metrics.hpp"
#include "commands/sweep_plan.hpp"

namespace ddsbot::launcher {
namespace {

namespace fs = std::filesystem;

std::vector<config::ParamDoc> docs() {
  const auto doc = [](const char* path, const char* type, bool integral = false) {
    config::ParamDoc d;
    d.path = path;
    d.type = type;
    d.integral = integral;
    return d;
  };
  config::ParamDoc kp = doc("controller.kp_v_s_per_rad", "number");
  kp.bounds = config::Range::between(0.0, 1000.0);
  kp.range = ">= 0 and <= 1000";
  return {kp, doc("plant.noise.seed", "integer", true),
          doc("controller.feedforward", "bool"), doc("robot.motors.<wheel>.sigma_per_s", "number"),
          doc("scenario.segments[].velocity_rad_s", "number")};
}

std::string error_of(const std::string& text) {
  try {
    parse_axis(text, docs());
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepPlan, ARangeIncludesBothEndsAsWritten) {
  // 0 + 3 * 0.1 is 0.30000000000000004 in binary: the value set is 0.3.
  EXPECT_EQ(parse_axis("controller.kp_v_s_per_rad=0:0.1:0.3", docs()).values,
            (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
  // (2 - 1) / 0.4 = 2.5 steps: 1, 1.4, 1.8, and not 2.2.
  EXPECT_EQ(parse_axis("controller.kp_v_s_per_rad=1:0.4:2", docs()).values,
            (std::vector<double>{1.0, 1.4, 1.8}));
  EXPECT_EQ(parse_axis("controller.kp_v_s_per_rad=2:1:2", docs()).values, (std::vector<double>{2.0}));
  EXPECT_EQ(parse_axis("controller.kp_v_s_per_rad=1,2.5,4", docs()).values,
            (std::vector<double>{1.0, 2.5, 4.0}));
  const SweepAxis seed = parse_axis("plant.noise.seed=1:2:7", docs());
  EXPECT_TRUE(seed.integral);
  EXPECT_EQ(seed.values, (std::vector<double>{1, 3, 5, 7}));
  EXPECT_EQ(value_text(7, true), "7");
  EXPECT_EQ(value_text(0.1 + 0.2, false), "0.3");
}

TEST(SweepPlan, KeysNameDeclaredParametersAsTheConfigSpellsThem) {
  EXPECT_EQ(declared_path("robot.motors.left.sigma_per_s"), "robot.motors.<wheel>.sigma_per_s");
  EXPECT_EQ(declared_path("plant.true_motors.right.gain_rad_per_v_s"),
            "plant.true_motors.<wheel>.gain_rad_per_v_s");
  EXPECT_EQ(declared_path("scenario.segments[12].velocity_rad_s"), "scenario.segments[].velocity_rad_s");
  EXPECT_EQ(parse_axis("robot.motors.right.sigma_per_s=4,5", docs()).key, "robot.motors.right.sigma_per_s");
  EXPECT_EQ(parse_axis("scenario.segments[1].velocity_rad_s=1", docs()).values, (std::vector<double>{1}));
}

TEST(SweepPlan, EveryBadAxisIsRefusedSayingWhy) {
  EXPECT_EQ(error_of("controller.kp_v_s_per_ra=1,2"),
            "controller.kp_v_s_per_ra: no such key (did you mean controller.kp_v_s_per_rad?); "
            "`ddsbot params` lists every key");
  EXPECT_NE(error_of("robot.motors.lft.sigma_per_s=1").find("did you mean robot.motors.left.sigma_per_s?"),
            std::string::npos);
  EXPECT_EQ(error_of("controller.feedforward=0,1"),
            "controller.feedforward: not a number (it is bool): only numeric keys can be swept");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=3:1:1"),
            "controller.kp_v_s_per_rad: 3:1:1 has no values (its end is below its start)");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=1:0:3"),
            "controller.kp_v_s_per_rad: the step of 1:0:3 must be more than 0");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=1:x:3"),
            "controller.kp_v_s_per_rad: 'x' is not a number (in 1:x:3)");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=1,,2"), "controller.kp_v_s_per_rad: '' is not a number");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=nan"), "controller.kp_v_s_per_rad: 'nan' is not a number");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=1:2"),
            "controller.kp_v_s_per_rad: 1:2 is neither A:STEP:B nor V1,V2,...");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad="), "controller.kp_v_s_per_rad: no values");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad"),
            "--set controller.kp_v_s_per_rad: give KEY=A:STEP:B or KEY=V1,V2,...");
  EXPECT_EQ(error_of("plant.noise.seed=1.5"), "plant.noise.seed: an integer, not 1.5");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=0:500:1500"),
            "controller.kp_v_s_per_rad: 1500 is out of its range (>= 0 and <= 1000)");
  EXPECT_EQ(error_of("controller.kp_v_s_per_rad=0:1e-12:1"),
            "controller.kp_v_s_per_rad: 0:1e-12:1 has more values than any sweep can run");
}

SweepAxis axis(const char* key, std::vector<double> values) { return {key, std::move(values), false}; }

TEST(SweepPlan, CombinationsVaryTheLastKeyFastestWithTheSeedsOfOneTogether) {
  SweepPlan plan;
  plan.axes = {axis("a", {1, 2}), axis("b", {10, 20, 30})};
  plan.seeds = 2;
  ASSERT_EQ(run_count(plan), 12u);  // 2 * 3 combinations, 2 seeds each
  const std::vector<SweepPoint> points = expand(plan);
  ASSERT_EQ(points.size(), 12u);
  const std::vector<std::vector<double>> order = {{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}};
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].index, i);
    EXPECT_EQ(points[i].values, order[i / 2]);
    EXPECT_EQ(points[i].seed, static_cast<std::int64_t>(i % 2 + 1));
  }
  plan.seeds = 1;
  EXPECT_EQ(expand(plan)[4].seed, 0);  // one seed: the config's own
}

TEST(SweepPlan, APlanIsCheckedWhole) {
  SweepPlan plan;
  const auto error = [&](bool force) {
    try {
      check_plan(plan, force);
    } catch (const SweepError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(false), "nothing to sweep: give --set KEY=A:STEP:B at least once");
  plan.axes = {axis("a", std::vector<double>(101, 1.0)), axis("b", std::vector<double>(100, 1.0))};
  EXPECT_EQ(error(false), "the sweep makes 10100 runs, more than 10000: check the steps, or pass --force");
  EXPECT_EQ(error(true), "");
  plan.axes = {axis("a", std::vector<double>(100, 1.0)), axis("b", std::vector<double>(100, 1.0))};
  EXPECT_EQ(error(false), "");  // exactly the limit
  plan.axes = {axis("a", {1}), axis("a", {2})};
  EXPECT_EQ(error(false), "a: swept twice");
  plan.axes = {axis(kSeedKey, {1, 2})};
  plan.seeds = 3;
  EXPECT_EQ(error(false), "plant.noise.seed: --seeds sets it; give one or the other");
  // A product past SIZE_MAX saturates rather than wraps to a small count.
  plan.seeds = 1;
  plan.axes.assign(5, axis("k", std::vector<double>(10'000, 0.0)));  // 10^20 runs
  EXPECT_EQ(run_count(plan), std::numeric_limits<std::size_t>::max());
}

TEST(SweepConfig, EachKeyIsSetWhereItIsAndNothingElseChanges) {
  const std::string yaml =
      "controller:\n  kp_v_s_per_rad: 2\n  ki_v_per_rad: 0\n"
      "plant:\n  noise:\n    seed: 1\n"
      "scenario:\n  segments:\n    - {type: hold, velocity_rad_s: 0}\n"
      "    - {type: step, velocity_rad_s: 1}\n";
  const YAML::Node out = YAML::Load(with_values(
      yaml, {{"controller.kp_v_s_per_rad", "2.5"},
             {"scenario.segments[1].velocity_rad_s", "0.5"},
             {"plant.true_motors.left.gain_rad_per_v_s", "2.4"}}));
  EXPECT_EQ(out["controller"]["kp_v_s_per_rad"].as<double>(), 2.5);
  EXPECT_EQ(out["controller"]["ki_v_per_rad"].as<double>(), 0.0);
  EXPECT_EQ(out["scenario"]["segments"][1]["velocity_rad_s"].as<double>(), 0.5);
  EXPECT_EQ(out["scenario"]["segments"][1]["type"].as<std::string>(), "step");
  EXPECT_EQ(out["scenario"]["segments"][0]["velocity_rad_s"].as<double>(), 0.0);
  EXPECT_EQ(out["plant"]["noise"]["seed"].as<int>(), 1);
  // A map that was not there is made: the loader then judges it.
  EXPECT_EQ(out["plant"]["true_motors"]["left"]["gain_rad_per_v_s"].as<double>(), 2.4);
  try {
    with_values(yaml, {{"scenario.segments[5].velocity_rad_s", "1"}});
    ADD_FAILURE() << "no error for a list item that is not there";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "scenario.segments[5].velocity_rad_s: scenario.segments has 2 items, no [5]");
  }
  EXPECT_THROW(with_values(yaml, {{"controller.kp_v_s_per_rad.x", "1"}}), std::invalid_argument);
}

// A run's traces, written by hand: 21 ticks of 0.1 s; the reference steps
// from 0 to 1 rad/s at tick 5.
void write_traces(const fs::path& dir) {
  fs::create_directories(dir);
  const double left[21] = {0, 0, 0, 0, 0, 0, 0.5, 0.9, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  const double right[21] = {0, 0, 0, 0, 0, 0, 0.8, 1.2, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  std::ofstream plant(dir / "plant.csv");
  plant << "tick,t_s,left_applied_v,left_true_rad_s,right_applied_v,right_true_rad_s,x_m,y_m,phi_rad\n";
  for (int k = 0; k <= 20; ++k) {
    plant << k << ',' << k / 10.0 << ",0," << left[k] << ",0," << right[k] << ",0,0,"
          << (k == 20 ? -3.0 : 0.0) << '\n';
  }
  for (const char* side : {"left", "right"}) {
    std::ofstream controller(dir / (std::string("controller_") + side + ".csv"));
    controller << "state_seq,t_s,reference_rad_s,measured_rad_s,voltage_v,reason\n";
    for (int k = 0; k <= 20; ++k) {
      const double volts = k < 5 ? 0.0 : k == 5 ? 2.0 : k == 6 ? -2.5 : 0.5;
      controller << k << ',' << k / 10.0 << ',' << (k < 5 ? 0 : 1) << ",0," << volts << ",0\n";
    }
  }
  std::ofstream odometry(dir / "odometry.csv");
  odometry << "seq,t_s,x_m,y_m,phi_rad,linear_m_s,angular_rad_s\n";
  for (int k = 0; k <= 20; ++k) {
    odometry << k << ',' << k / 10.0 << ',' << (k == 20 ? 0.3 : 0.0) << ','
             << (k == 20 ? 0.4 : 0.0) << ',' << (k == 20 ? 3.0 : 0.0) << ",0,0\n";
  }
}

TEST(SweepMetrics, TheTracesGiveTheStepMetricsWorkedOutByHand) {
  const fs::path dir = fs::temp_directory_path() / ("ddsbot_sweep_metrics_" + std::to_string(getpid()));
  write_traces(dir);
  const RunMetrics m = metrics_from_traces(dir.string(), 7.8);
  fs::remove_all(dir);
  const sysid::StepMetrics& left = m.wheels[core::Side::left];
  ASSERT_TRUE(left.found);
  EXPECT_DOUBLE_EQ(left.step_time_s, 0.5);  // tick 5's reference is the first to differ
  // The last 0.75 s (half the 1.5 s window) are all 1 rad/s.
  EXPECT_DOUBLE_EQ(left.final_rad_s, 1.0);
  EXPECT_DOUBLE_EQ(left.steady_state_error_rad_s, 0.0);
  // 10 %: between 0 (t 0.5) and 0.5 (t 0.6), a fifth of the way: 0.52 s;
  // 90 %: reached at 0.7 s. Rise 0.18 s.
  EXPECT_NEAR(left.rise_time_s, 0.18, 1e-12);
  // Last outside 1 +- 0.05 at tick 7 (0.9): settled from 0.8 s, 0.3 s after the step.
  EXPECT_NEAR(left.settling_time_s, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(left.overshoot_percent, 0.0);
  EXPECT_DOUBLE_EQ(left.peak_voltage_v, 2.5);  // |-2.5 V| at tick 6
  EXPECT_DOUBLE_EQ(left.command_noise_rms_v, 0.0);
  const sysid::StepMetrics& right = m.wheels[core::Side::right];
  // 10 %: 0.1/0.8 of the way from t 0.5: 0.5125 s; 90 %: between 0.8 (t 0.6)
  // and 1.2 (t 0.7), a quarter of the way: 0.625 s. Rise 0.1125 s.
  EXPECT_NEAR(right.rise_time_s, 0.1125, 1e-12);
  EXPECT_NEAR(right.overshoot_percent, 20.0, 1e-9);  // 1.2 over a final 1.0
  // Pose: (0.3, 0.4) from (0, 0) is 0.5 m; heading 3 - (-3) = 6 rad, which
  // wraps to 6 - 2 pi.
  EXPECT_NEAR(m.pose_error_m, 0.5, 1e-12);
  EXPECT_NEAR(m.heading_error_rad, 6.0 - 2.0 * M_PI, 1e-12);
}

TEST(SweepMetrics, AMissingTraceIsNamed) {
  const fs::path dir = fs::temp_directory_path() / ("ddsbot_sweep_empty_" + std::to_string(getpid()));
  fs::create_directories(dir);
  try {
    metrics_from_traces(dir.string(), 7.8);
    ADD_FAILURE() << "no error without traces";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plant.csv"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ddsbot::launcher
