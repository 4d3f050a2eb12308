// After a path (straight, arc, spin in place), odometry matches the plant's
// ground truth within what encoder quantization allows.
#include <gtest/gtest.h>

#include <cmath>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

TEST(PathOdometry, MatchesGroundTruthWithinTheQuantizationBound) {
  const std::string dir = make_test_dir("path_odometry");
  const std::string config = write_graph(dir, R"(
plant: { clock: lockstep }
scenario:
  segments:
    - { type: straight, duration_s: 3.0, speed_m_s: 0.05 }
    - { type: arc, duration_s: 3.0, speed_m_s: 0.04, angular_rad_s: 0.4 }
    - { type: spin, duration_s: 2.0, angular_rad_s: 0.8 }
    - { type: stop, duration_s: 1.0 }
)" + default_services("never", 0.2));
  const LaunchResult run =
      run_launch(config, 122, {"--duration", "9", "--trace-dir", dir}, std::chrono::seconds(60));
  ASSERT_EQ(run.exit_code, 0) << run.text();

  const CsvTable plant = read_csv(dir + "/plant.csv");
  const CsvTable odometry = read_csv(dir + "/odometry.csv");
  ASSERT_EQ(plant.rows.size(), 901u);
  ASSERT_EQ(odometry.rows.size(), 901u);  // one pose per tick, paired by sequence number

  // Encoders floor each wheel's angle: error in (-q, 0], q = 2*pi/3200 rad.
  // Heading from counts telescopes, so |phi_odo - phi| <= r*q/b at every tick
  // (both wheels' errors share a sign range; their difference is within one q).
  const double r = 0.035;
  const double b = 0.20;
  const double q = 2.0 * M_PI / 3200.0;
  const double heading_bound = r * q / b;  // 0.3436 mrad
  // Position: the heading error tilts every step, at most L*r*q/b over a path of
  // length L; the distance error (within r*q) enters through summation by parts
  // as r*q*(1 + Phi), Phi the total turning. L and Phi come from the truth alone.
  double length_m = 0.0;
  double turning_rad = 0.0;
  double worst_ratio = 0.0;
  for (std::size_t i = 0; i < plant.rows.size(); ++i) {
    const auto& truth = plant.rows[i];
    const auto& odo = odometry.rows[i];
    ASSERT_EQ(odo[odometry.column("seq")], truth[plant.column("tick")]);
    if (i > 0) {
      const auto& before = plant.rows[i - 1];
      length_m += std::hypot(truth[plant.column("x_m")] - before[plant.column("x_m")],
                             truth[plant.column("y_m")] - before[plant.column("y_m")]);
      turning_rad += std::fabs(truth[plant.column("phi_rad")] - before[plant.column("phi_rad")]);
    }
    const double position_bound = length_m * heading_bound + r * q * (1.0 + turning_rad);
    const double position_error =
        std::hypot(odo[odometry.column("x_m")] - truth[plant.column("x_m")],
                   odo[odometry.column("y_m")] - truth[plant.column("y_m")]);
    const double heading_error = odo[odometry.column("phi_rad")] - truth[plant.column("phi_rad")];
    ASSERT_LE(std::fabs(heading_error), heading_bound) << "tick " << i;
    ASSERT_LE(position_error, position_bound) << "tick " << i;
    worst_ratio = std::max(worst_ratio, position_error / position_bound);
  }
  // The robot did move and turn: ~0.05*3 + 0.04*3 m at 81 % speed, ~0.4*3 + 0.8*2 rad.
  EXPECT_GT(length_m, 0.2);
  EXPECT_GT(turning_rad, 2.0);
  RecordProperty("worst_position_error_fraction_of_bound", std::to_string(worst_ratio));
  // The launcher's own summary compares the same: within the final bound.
  EXPECT_LE(run.summary["pose"]["position_error_m"].get<double>(),
            length_m * heading_bound + r * q * (1.0 + turning_rad))
      << run.text();
}

}  // namespace
}  // namespace ddsbot::testing
