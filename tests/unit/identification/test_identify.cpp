// System identification on records made by the core's simulated robot: the
// course §3.3 step (0 V, 3 V from 1 s to 3 s, 0 V to 4 s) through 8-bit PWM,
// 3200-count encoders and the course's noise, for several true motors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_identification/identify.hpp"
#include "step_data.hpp"

namespace ddsbot::testing {
namespace {

using core::MotorParams;
using core::Side;
namespace col = recording::column;

sysid::Identification identify_wheel(const StepRun& run, Side side,
                                     const sysid::IdentifyOptions& options = {}) {
  return sysid::identify(sysid::wheel_series(record_step(run), side), options);
}

bool has_warning(const sysid::Identification& id, const std::string& fragment) {
  for (const std::string& w : id.warnings) {
    if (w.find(fragment) != std::string::npos) return true;
  }
  return false;
}

// Within 2 %, and within 4 of the fit's own standard deviations (which the
// coverage test below shows to be honest). The fit's spread over noise seeds
// is 0.1-0.2 % for K and 0.5-1 % for sigma (40 seeds: worst 0.5 % and 2.2 %),
// so 2 % is 2 to 4 of sigma's standard deviations: the seeds here are fixed
// and the tests deterministic.
void expect_recovered(const sysid::Identification& id, const MotorParams& truth,
                      const std::string& what) {
  EXPECT_TRUE(id.usable) << what;
  EXPECT_TRUE(id.warnings.empty()) << what << ": " << id.warnings.front();
  EXPECT_NEAR(id.motor.gain_rad_per_v_s, truth.gain_rad_per_v_s, 0.02 * truth.gain_rad_per_v_s)
      << what;
  EXPECT_NEAR(id.motor.sigma_per_s, truth.sigma_per_s, 0.02 * truth.sigma_per_s) << what;
  EXPECT_LT(std::abs(id.motor.gain_rad_per_v_s - truth.gain_rad_per_v_s), 4.0 * id.gain_std)
      << what;
  EXPECT_LT(std::abs(id.motor.sigma_per_s - truth.sigma_per_s), 4.0 * id.sigma_std) << what;
  EXPECT_EQ(id.samples, 401u) << what;
  // The position is smooth against its quantization and noise: ~3 mrad of a
  // 13 rad travel. The difference quotient carries one count per tick,
  // 0.196 rad/s, of a 6.6 rad/s speed: a lower but still high fit.
  EXPECT_GT(id.fit_percent, 99.5) << what;
  EXPECT_GT(id.velocity_fit_percent, 90.0) << what;
}

TEST(Identify, RecoversTheCourseMotor) {
  StepRun run;
  expect_recovered(identify_wheel(run, Side::left), {2.2, 5.0}, "course motor");
}

TEST(Identify, RecoversDifferentLeftAndRightMotors) {
  StepRun run;
  run.motors = {{MotorParams{1.8, 4.0}, MotorParams{2.6, 6.0}}};
  expect_recovered(identify_wheel(run, Side::left), {1.8, 4.0}, "left");
  expect_recovered(identify_wheel(run, Side::right), {2.6, 6.0}, "right");
}

TEST(Identify, RecoversAFastMotor) {
  // 1/sigma = 67 ms: under 7 samples to the 63 % point.
  StepRun run;
  run.motors = {{MotorParams{2.2, 15.0}, MotorParams{2.2, 15.0}}};
  run.seed = 3;
  expect_recovered(identify_wheel(run, Side::left), {2.2, 15.0}, "sigma = 15");
}

TEST(Identify, RecoversMotorAndCommandDelay) {
  StepRun run;
  run.command_delay_s = 0.002;
  run.seed = 4;
  const sysid::Identification id = identify_wheel(run, Side::left);
  expect_recovered(id, {2.2, 5.0}, "2 ms command delay");
  EXPECT_NEAR(id.delay_s, 0.002, 3.0 * id.delay_std_s);
}

TEST(Identify, StandardDeviationsAreHonest) {
  // Over 40 noise seeds the truth must lie within one reported standard
  // deviation about 68 % of the time (a binomial spread of 7 % about it):
  // 50 to 85 %. (Least squares on the plain positions, which ignores that
  // the noise is a random walk there, reported deviations 5 times too small
  // for sigma and 30 times for K.) The mean error, the bias, must be small.
  StepRun run;
  int k_inside = 0, sigma_inside = 0;
  double sigma_error_sum = 0.0;
  const int seeds = 40;
  for (int seed = 1; seed <= seeds; ++seed) {
    run.seed = static_cast<std::uint64_t>(seed);
    const sysid::Identification id = identify_wheel(run, Side::left);
    k_inside += std::abs(id.motor.gain_rad_per_v_s - 2.2) < id.gain_std;
    sigma_inside += std::abs(id.motor.sigma_per_s - 5.0) < id.sigma_std;
    sigma_error_sum += id.motor.sigma_per_s - 5.0;
  }
  EXPECT_GE(k_inside, 20);
  EXPECT_LE(k_inside, 34);
  EXPECT_GE(sigma_inside, 20);
  EXPECT_LE(sigma_inside, 34);
  // sigma's spread is ~0.03 1/s, its mean over 40 seeds ~0.005: 0.03 is 6 of those.
  EXPECT_LT(std::abs(sigma_error_sum / seeds), 0.03);
}

TEST(Identify, FindsTheDelayToAFractionOfASampleWithoutNoise) {
  // Without noise what is left is quantization: one count, 2*pi/3200 =
  // 1.96 mrad, at the step's 6.6 rad/s is 0.3 ms of time. Tolerance 0.5 ms.
  StepRun run;
  run.noise = false;
  for (double delay_s : {0.0, 0.002, 0.0075}) {
    run.command_delay_s = delay_s;
    const sysid::Identification id = identify_wheel(run, Side::left);
    EXPECT_NEAR(id.delay_s, delay_s, 5e-4) << delay_s;
    EXPECT_NEAR(id.motor.sigma_per_s, 5.0, 0.01) << delay_s;
  }
}

// The course's own data: its Arduino loop prints, per row, the speed over
// the last period and the voltage it has just set, which applies until the
// next row. That is ddsbot's voltage column shifted one row early.
recording::Recording course_layout(const StepRun& run, Side side) {
  const recording::Recording original = record_step(run);
  std::vector<double> just_set = original.at(col::wheel(side, col::kVoltage));
  just_set.erase(just_set.begin());
  just_set.push_back(just_set.back());
  recording::Recording course;
  course.add(col::kTime, original.at(col::kTime));
  course.add("left_voltage_v", just_set);
  course.add("left_velocity_rad_s", original.at(col::wheel(side, col::kVelocity)));
  course.voltage_applied = recording::VoltageApplied::from_sample;
  return course;
}

TEST(Identify, TheCoursesConventionShowsNoDelay) {
  // The motors of a student's stepData.mat (K 1.7, sigma 7.5 and K 2.6,
  // sigma 4.0, no delay): read with ddsbot's convention they showed 12.8 and
  // 9.5 ms of delay. Read as they were written, none (quantization leaves
  // 0.3 ms, as above), and the constants to 2 %.
  StepRun run;
  run.noise = false;
  run.motors = {{core::MotorParams{1.7, 7.5}, {2.6, 4.0}}};
  for (Side side : core::kSides) {
    const recording::Recording course = course_layout(run, side);
    const sysid::Identification id = sysid::identify(sysid::wheel_series(course, Side::left));
    EXPECT_LT(id.delay_s, 5e-4) << core::name(side);
    EXPECT_NEAR(id.motor.gain_rad_per_v_s, run.motors[side].gain_rad_per_v_s,
                0.02 * run.motors[side].gain_rad_per_v_s)
        << core::name(side);
    EXPECT_NEAR(id.motor.sigma_per_s, run.motors[side].sigma_per_s,
                0.02 * run.motors[side].sigma_per_s)
        << core::name(side);
    // Read the other way, the same numbers need one sample of delay.
    recording::Recording misread = course;
    misread.voltage_applied = recording::VoltageApplied::until_sample;
    const sysid::Identification wrong = sysid::identify(sysid::wheel_series(misread, Side::left));
    EXPECT_NEAR(wrong.delay_s, 0.010, 1e-3) << core::name(side);
  }
}

TEST(Identify, CourseLayoutWithVelocityOnly) {
  // MATLAB's `data`: t, V, omega. The position comes back as the running sum
  // of omega*dt, which undoes the difference quotient: the encoder positions
  // to rounding (1e-12 rad over 400 sums of ~0.07 rad).
  StepRun run;
  run.seed = 5;
  const recording::Recording full = record_step(run);
  recording::Recording seed;
  for (const char* name : {col::kTime, "left_voltage_v", "left_velocity_rad_s"}) {
    seed.add(name, full.at(name));
  }
  const sysid::WheelSeries series = sysid::wheel_series(seed, Side::left);
  const std::vector<double>& encoder = full.at(col::wheel(Side::left, col::kPosition));
  for (std::size_t i = 0; i < encoder.size(); ++i) {
    ASSERT_NEAR(series.position_rad[i], encoder[i], 1e-12) << i;
  }
  expect_recovered(sysid::identify(series), {2.2, 5.0}, "velocity only");
}

TEST(Identify, WarnsOfAVoltageThatNeverChanges) {
  recording::Recording r = record_step(StepRun{});
  recording::Recording constant;
  constant.add(col::kTime, r.at(col::kTime));
  constant.add("left_voltage_v", std::vector<double>(r.rows(), 3.0));
  constant.add("left_position_rad", r.at("left_position_rad"));
  const sysid::Identification id = sysid::identify(sysid::wheel_series(constant, Side::left));
  EXPECT_FALSE(id.usable);
  EXPECT_TRUE(has_warning(id, "no step")) << id.warnings.front();
}

TEST(Identify, WarnsOfSaturationButStillFits) {
  // 9 V asked of a 7.8 V battery: the PWM gives 7.8 V, recorded as such.
  StepRun run;
  run.step_v = 9.0;
  sysid::IdentifyOptions options;
  options.battery_v = 7.8;
  const sysid::Identification id = identify_wheel(run, Side::left, options);
  EXPECT_TRUE(has_warning(id, "saturated"));
  EXPECT_TRUE(id.usable);
  EXPECT_NEAR(id.motor.gain_rad_per_v_s, 2.2, 0.02 * 2.2);
  // Without the battery voltage nothing can tell.
  EXPECT_FALSE(has_warning(identify_wheel(run, Side::left), "saturated"));
}

TEST(Identify, WarnsOfAStepTooShortForTheFinalSpeed) {
  // 0.3 s at sigma = 5 is 1.5 time constants: 78 % of the final speed.
  StepRun run;
  run.off_s = 1.3;
  run.duration_s = 2.0;
  const sysid::Identification id = identify_wheel(run, Side::left);
  EXPECT_FALSE(id.usable);
  EXPECT_TRUE(has_warning(id, "too short")) << (id.warnings.empty() ? "" : id.warnings.front());
}

TEST(Identify, WarnsOfTooFewSamples) {
  StepRun run;
  run.on_s = 0.02;
  run.off_s = 0.08;
  run.duration_s = 0.1;  // 11 rows
  const sysid::Identification id = identify_wheel(run, Side::left);
  EXPECT_FALSE(id.usable);
  EXPECT_TRUE(has_warning(id, "11 samples"));
}

TEST(Identify, WarnsOfAWheelThatNeverMoved) {
  // K = 0: a disconnected motor. Without noise the position stays at 0.
  StepRun run;
  run.noise = false;
  run.motors = {{MotorParams{0.0, 5.0}, MotorParams{2.2, 5.0}}};
  const sysid::Identification id = identify_wheel(run, Side::left);
  EXPECT_FALSE(id.usable);
  EXPECT_TRUE(has_warning(id, "never moved"));
  EXPECT_TRUE(std::isnan(id.motor.gain_rad_per_v_s));
}

TEST(Identify, WarnsOfAWheelThatTurnsBackwards) {
  StepRun run;
  run.motors = {{MotorParams{-2.2, 5.0}, MotorParams{2.2, 5.0}}};
  const sysid::Identification id = identify_wheel(run, Side::left);
  EXPECT_FALSE(id.usable);
  EXPECT_TRUE(has_warning(id, "not positive"));
}

TEST(Identify, SkipsLostStatesAndSaysSo) {
  // The recorder writes NaN where a wheel state was lost: 3 rows here, one
  // of them at the step (row 101, the first at 3 V). The positions around
  // each gap, and the voltage held on, still tell the motion.
  recording::Recording full = record_step(StepRun{});
  recording::Recording gappy;
  for (const std::string& name : full.names()) {
    std::vector<double> values = full.at(name);
    if (name != col::kTime) {
      for (std::size_t row : {50u, 101u, 250u}) values[row] = std::nan("");
    }
    gappy.add(name, values);
  }
  const sysid::WheelSeries series = sysid::wheel_series(gappy, Side::left);
  EXPECT_EQ(series.skipped_rows, 3u);
  EXPECT_EQ(series.t_s.size(), 398u);
  // The samples' rows in the recording: 0..49, then 51..100, then 102...
  EXPECT_EQ(series.rows[50], 51u);
  EXPECT_EQ(series.rows[99], 100u);
  EXPECT_EQ(series.rows[100], 102u);
  const sysid::Identification id = sysid::identify(series);
  EXPECT_TRUE(id.usable);
  EXPECT_TRUE(has_warning(id, "3 rows had no value (NaN: a lost state)"));
  EXPECT_NEAR(id.motor.gain_rad_per_v_s, 2.2, 0.02 * 2.2);
  EXPECT_NEAR(id.motor.sigma_per_s, 5.0, 0.02 * 5.0);
}

TEST(Identify, MissingColumnsAreNamed) {
  recording::Recording r;
  r.add(col::kTime, {0.0, 0.01});
  r.add("left_voltage_v", {0.0, 1.0});
  EXPECT_THROW(sysid::wheel_series(r, Side::right), std::runtime_error);
  try {
    sysid::wheel_series(r, Side::left);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("left_position_rad"), std::string::npos) << e.what();
  }
}

TEST(Identify, ANaNInAnyColumnUsedSkipsTheRowAlike) {
  // One NaN in the speed once became a speed of 0 (the fit fell from 94.95 %
  // to 87.77 %): whichever column it is in, the row is skipped and counted.
  const recording::Recording full = record_step(StepRun{});
  const sysid::Identification clean = identify_wheel(StepRun{}, Side::left);
  for (const char* column : {"left_velocity_rad_s", "left_position_rad", "left_voltage_v"}) {
    recording::Recording holed;
    for (const std::string& name : full.names()) {
      std::vector<double> values = full.at(name);
      if (name == column) values[200] = std::nan("");
      holed.add(name, values);
    }
    const sysid::WheelSeries series = sysid::wheel_series(holed, Side::left);
    EXPECT_EQ(series.skipped_rows, 1u) << column;
    const sysid::Identification id = sysid::identify(series);
    EXPECT_TRUE(has_warning(id, "1 rows had no value")) << column;
    EXPECT_NEAR(id.velocity_fit_percent, clean.velocity_fit_percent, 1.0) << column;
  }
}

TEST(Identify, AbsurdOrInfiniteValuesAreRefusedWithTheirRow) {
  // The voltage scaled by 1e300 once gave K = 2.2e-300 "+- nan", and a file.
  const recording::Recording full = record_step(StepRun{});
  const auto refused = [&](const char* column, double value, std::size_t row) {
    recording::Recording bad;
    for (const std::string& name : full.names()) {
      std::vector<double> values = full.at(name);
      if (name == column) values[row] = value;
      bad.add(name, values);
    }
    try {
      sysid::wheel_series(bad, Side::left);
      ADD_FAILURE() << column << " = " << value << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("row " + std::to_string(row + 1) + ": " + column),
                std::string::npos)
          << e.what();
    }
  };
  refused("left_voltage_v", 3e300, 150);
  refused("left_voltage_v", std::numeric_limits<double>::infinity(), 10);
  refused("left_position_rad", -std::numeric_limits<double>::infinity(), 20);
  refused("left_velocity_rad_s", 1e12, 30);
  refused(col::kTime, 1e300, 40);
}

TEST(Identify, AClosedLoopRecordingHasNoOpenLoopStep) {
  // A closed-loop run once got "too short: the step's voltage held 0.02 s".
  const recording::Recording full = record_step(StepRun{});
  // As the recorder writes a velocity loop's run: a setpoint in force, and a
  // voltage that moves every sample.
  recording::Recording closed;
  std::vector<double> voltage = full.at("left_voltage_v");
  for (std::size_t i = 0; i < voltage.size(); ++i) voltage[i] += 0.01 * static_cast<double>(i % 7);
  for (const std::string& name : full.names()) {
    closed.add(name, name == "left_voltage_v" ? voltage : full.at(name));
  }
  const sysid::Identification moving = sysid::identify(sysid::wheel_series(closed, Side::left));
  EXPECT_FALSE(moving.usable);
  EXPECT_TRUE(has_warning(moving, "no open-loop step in this recording: the voltage changes on"));
  closed.add(col::wheel(Side::left, col::kSetpoint), std::vector<double>(voltage.size(), 1.0));
  const sysid::Identification followed = sysid::identify(sysid::wheel_series(closed, Side::left));
  EXPECT_FALSE(followed.usable);
  EXPECT_TRUE(has_warning(followed, "follow a speed setpoint (a closed-loop run)"));
}

}  // namespace
}  // namespace ddsbot::testing
