// The course's closed-loop velocity step (section 3.5) through the real process
// graph, in lockstep; and lockstep's promise: two runs, identical outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

const char* const kStepSections = R"(
plant: { clock: lockstep }
scenario:
  segments:
    - { type: hold, duration_s: 1.0, velocity_rad_s: 0.0 }
    - { type: step, duration_s: 3.0, velocity_rad_s: 1.0 }
)";

std::string step_config(const std::string& dir) {
  return write_graph(dir, std::string(kStepSections) + default_services("never", 0.2));
}

TEST(ClosedLoopStep, FollowsTheAnalyticClosedLoopResponse) {
  const std::string dir = make_test_dir("closed_loop_step");
  const LaunchResult run = run_launch(
      step_config(dir), 120, {"--duration", "4", "--trace-dir", dir}, std::chrono::seconds(60));
  ASSERT_FALSE(run.timed_out) << run.text();
  ASSERT_EQ(run.exit_code, 0) << run.text();
  const CsvTable plant = read_csv(dir + "/plant.csv");
  ASSERT_EQ(plant.rows.size(), 401u);  // ticks 0..400 at 10 ms

  // Continuous closed loop of w' = sigma*(K*u - w), u = Kp*(r - w):
  //   w(t) = L/(1+L) * r * (1 - exp(-sigma*(1+L)*(t - 1))),  L = K*Kp = 2.2*2 = 4.4,
  //   steady state 4.4/5.4 = 0.814815 rad/s, pole sigma*(1+L) = 27 1/s.
  const double loop_gain = 2.2 * 2.0;
  const double steady = loop_gain / (1.0 + loop_gain);
  // Tolerance from quantization: the difference quotient of integer counts is
  // off by up to one count per tick, q = 2*pi/3200/0.01 = 0.19635 rad/s, and the
  // closed loop passes a measurement error on with gain L/(1+L): 0.8148 * 0.19635
  // = 0.16 rad/s. (The one-tick sampling delay of the transient fits within it.)
  const double tolerance = steady * (2.0 * M_PI / 3200.0 / 0.01);
  const std::size_t t_col = plant.column("t_s");
  for (const char* wheel : {"left_true_rad_s", "right_true_rad_s"}) {
    const std::size_t w_col = plant.column(wheel);
    double settled_sum = 0.0;
    int settled_n = 0;
    for (const auto& row : plant.rows) {
      const double t = row[t_col];
      const double expected =
          t <= 1.0 ? 0.0 : steady * (1.0 - std::exp(-5.0 * (1.0 + loop_gain) * (t - 1.0)));
      ASSERT_NEAR(row[w_col], expected, tolerance) << wheel << " at t=" << t;
      if (t > 3.0) {
        settled_sum += row[w_col];
        ++settled_n;
      }
    }
    // Over the last second the limit cycle averages out. What is left: the mean
    // of the quantized measurement is off by at most 2 counts over 100 ticks,
    // 2*0.0019635/1 s = 0.0039 rad/s, times L/(1+L) -> 0.0032 rad/s; and half a
    // PWM step, 7.8/255/2 = 0.0153 V, moves the steady state by K/(1+L)*0.0153
    // = 0.0062 rad/s. Sum: 0.0094 rad/s.
    EXPECT_NEAR(settled_sum / settled_n, steady, 0.0094) << wheel;
  }
  // The launcher's summary reports the same settle window, from its own
  // reading of the states (the tick digests), to the same bound.
  for (const char* wheel : {"left", "right"}) {
    EXPECT_NEAR(run.segment_mean(2, wheel), steady, 0.0094) << wheel << "\n" << run.summary.dump(1);
  }
  EXPECT_EQ(run.verdict(), "complete");
  EXPECT_GT(run.summary["sim_per_wall"].get<double>(), 0.0);
}

TEST(Lockstep, TwoRunsProduceIdenticalOutputs) {
  const std::string dir = make_test_dir("lockstep_twice");
  const std::string config =
      write_graph(dir, std::string(kNoisyLockstepPath) + default_services("never", 0.2));
  const char* const traces[] = {"plant", "controller_left", "controller_right", "odometry"};
  std::string first[4];
  for (int run_index = 0; run_index < 2; ++run_index) {
    const std::string trace_dir = dir + "/run" + std::to_string(run_index);
    const LaunchResult run = run_launch(config, 121, {"--duration", "3", "--trace-dir", trace_dir},
                                        std::chrono::seconds(60));
    ASSERT_EQ(run.exit_code, 0) << run.text();
    for (int i = 0; i < 4; ++i) {
      const std::string text = read_file(trace_dir + "/" + traces[i] + ".csv");
      ASSERT_GT(text.size(), 1000u) << traces[i];
      if (run_index == 0) {
        first[i] = text;
      } else {
        EXPECT_EQ(text, first[i]) << traces[i] << ".csv differs between two lockstep runs";
      }
    }
  }
}

// In lockstep odometry reads the counts from the clock's tick digests, 64
// ticks a sample, instead of both wheels' states every tick. Nothing may
// change but when its estimates go out: its trace equals that of a run that
// read the wheel states, to the byte.
TEST(Lockstep, OdometryFromTickDigestsEqualsOdometryFromWheelStates) {
  const std::string digests_dir = make_test_dir("odometry_from_digests");
  const std::string states_dir = make_test_dir("odometry_from_states");
  const std::string services = default_services("never", 0.2);
  const std::string digests = write_graph(digests_dir, std::string(kNoisyLockstepPath) + services);
  const std::string states =
      write_graph(states_dir, std::string(kNoisyLockstepPath) +
                                  "odometry: { input: wheel-states }\n" + services);
  const LaunchResult from_digests = run_launch(
      digests, 185, {"--duration", "3", "--trace-dir", digests_dir}, std::chrono::seconds(60));
  ASSERT_EQ(from_digests.exit_code, 0) << from_digests.text();
  EXPECT_TRUE(
      from_digests.has_line(
          "[odometry] ready: reads ddsbot/monitor/ticks; writes ddsbot/odometry"))
      << from_digests.text();
  const LaunchResult from_states = run_launch(
      states, 185, {"--duration", "3", "--trace-dir", states_dir}, std::chrono::seconds(60));
  ASSERT_EQ(from_states.exit_code, 0) << from_states.text();
  const std::string expected = read_file(states_dir + "/odometry.csv");
  // Ticks 0 .. 300, one row each, after the header.
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 302) << expected.substr(0, 200);
  EXPECT_EQ(read_file(digests_dir + "/odometry.csv"), expected);
}

// The control path is best effort; a sample lost on the wire leaves a tick
// unanswered, and the plant sends that tick's states again. Every 50th tick
// here loses its states and then both wheels' first answers (so the repair
// takes two re-sends: one for the states, one for the commands, which the
// controllers repeat), and the outputs stay those of a run that lost nothing.
TEST(Lockstep, LostSamplesAreSentAgainAndChangeNothing) {
  const std::string clean_dir = make_test_dir("lockstep_clean");
  const std::string lossy_dir = make_test_dir("lockstep_lossy");
  const std::string services = default_services("never", 0.2);
  const std::string clean = write_graph(clean_dir, std::string(kNoisyLockstepPath) + services);
  std::string lossy_text = std::string(kNoisyLockstepPath) + services;
  const std::string clock_line = "  clock: lockstep\n";
  lossy_text.replace(lossy_text.find(clock_line), clock_line.size(),
                     clock_line + "  faults: { lose_samples_every_ticks: 50 }\n");
  const std::string lossy = write_graph(lossy_dir, lossy_text);
  const LaunchResult reference = run_launch(
      clean, 141, {"--duration", "3", "--trace-dir", clean_dir}, std::chrono::seconds(60));
  ASSERT_EQ(reference.exit_code, 0) << reference.text();
  const LaunchResult run = run_launch(lossy, 141, {"--duration", "3", "--trace-dir", lossy_dir},
                                      std::chrono::seconds(60));
  ASSERT_EQ(run.exit_code, 0) << run.text();
  for (const char* trace : {"plant", "controller_left", "controller_right", "odometry"}) {
    const std::string expected = read_file(clean_dir + "/" + trace + ".csv");
    ASSERT_GT(expected.size(), 1000u) << trace;
    EXPECT_EQ(read_file(lossy_dir + "/" + trace + ".csv"), expected) << trace;
  }
  // Ticks 50, 100, ..., 300 (the last is answered too): two re-sends each,
  // and perhaps a few more for tick 0 while the graph matches.
  std::uint64_t resends = 0;
  for (const std::string& line : run.lines) {
    std::sscanf(line.c_str(), "[plant] lockstep: %lu re-sends", &resends);
  }
  EXPECT_GE(resends, 12u) << run.text();
  EXPECT_LE(resends, 12u + 40u) << run.text();
}

}  // namespace
}  // namespace ddsbot::testing
