// Live tuning: a gain changed at a stamped tick (launch --set, ddsbot set)
// applies from exactly that tick in both controllers, two lockstep runs with
// the same changes give the same traces, and a value outside its declared
// range is refused with check's message before anything starts.
#include <gtest/gtest.h>

#include <cmath>

#include "launch_harness.hpp"

namespace ddsbot::testing {
namespace {

TEST(LiveTuning, AGainSetAtATickAppliesFromThatTickAndTwoRunsAgree) {
  const std::string dir = make_test_dir("live_tuning");
  std::string texts;
  for (const char* run : {"a", "b"}) {
    const LaunchResult r = run_launch(source_path("config/sim.yaml"), 171,
                                      {"--duration", "12", "--set", "controller.kp_v_s_per_rad=4@5",
                                       "--trace-dir", dir + "/" + run},
                                      std::chrono::seconds(60));
    ASSERT_EQ(r.exit_code, 0) << r.text();
    texts += "run " + std::string(run) + ":\n" + r.text();
  }
  for (const char* trace : {"plant.csv", "controller_left.csv", "controller_right.csv", "odometry.csv"}) {
    EXPECT_EQ(read_file(dir + "/a/" + trace), read_file(dir + "/b/" + trace)) << trace;
  }
  // P only: voltage = Kp * (reference - measured) where it does not
  // saturate; Kp is 2 V*s/rad before tick 500 (t = 5 s) and 4 from it, in
  // both wheels.
  for (const char* side : {"left", "right"}) {
    const CsvTable t = read_csv(dir + "/a/controller_" + std::string(side) + ".csv");
    int before = 0, after = 0;
    for (const auto& row : t.rows) {
      const double error = row[t.column("reference_rad_s")] - row[t.column("measured_rad_s")];
      const double volts = row[t.column("voltage_v")];
      if (std::fabs(error) < 1e-6 || std::fabs(volts) >= 11.9 || row[t.column("reason")] != 0) continue;
      const double kp = volts / error;
      if (row[t.column("state_seq")] < 500) {
        EXPECT_NEAR(kp, 2.0, 1e-9) << side << " tick " << row[0];
        ++before;
      } else {
        EXPECT_NEAR(kp, 4.0, 1e-9) << side << " tick " << row[0];
        ++after;
      }
    }
    EXPECT_GT(before, 50) << side;
    EXPECT_GT(after, 50) << side;
  }
  if (::testing::Test::HasFailure()) ADD_FAILURE() << texts;
}

TEST(LiveTuning, AValueOutsideItsRangeOrAKeyNotLiveIsRefusedWithChecksMessage) {
  const std::string config = source_path("config/sim.yaml");
  const LaunchResult set = run_program({bin_path("ddsbot"), "set", config, "controller.kp_v_s_per_rad",
                                        "5000", "--run-id", "no-such-run"},
                                       std::chrono::seconds(30));
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_NE(set.text().find("controller.kp_v_s_per_rad: must be >= 0 and <= 1000 (got 5000)"),
            std::string::npos) << set.text();
  const LaunchResult fixed = run_program({bin_path("ddsbot"), "set", config, "robot.wheel_base_m",
                                          "0.3", "--run-id", "no-such-run"},
                                         std::chrono::seconds(30));
  EXPECT_EQ(fixed.exit_code, 2);
  EXPECT_NE(fixed.text().find("not live-tunable"), std::string::npos) << fixed.text();
  const LaunchResult launch = run_launch(config, 172, {"--set", "controller.ki_v_per_rad=-1@2"},
                                         std::chrono::seconds(30));
  EXPECT_EQ(launch.exit_code, 2);
  EXPECT_NE(launch.text().find("controller.ki_v_per_rad: must be >= 0"), std::string::npos) << launch.text();
  const LaunchResult malformed = run_launch(config, 172, {"--set", "controller.ki_v_per_rad=1"},
                                            std::chrono::seconds(30));
  EXPECT_EQ(malformed.exit_code, 2);
}

}  // namespace
}  // namespace ddsbot::testing
