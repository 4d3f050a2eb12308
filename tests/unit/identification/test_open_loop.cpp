// The open-loop model against the first-order step's closed form, and the
// fit figure against hand arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "ddsbot_identification/identify.hpp"
#include "ddsbot_identification/open_loop.hpp"

namespace ddsbot::testing {
namespace {

TEST(OpenLoop, DelayedStepFollowsTheClosedForm) {
  // V = 3 V from the tick ending at t = 0.10 s on, i.e. from 0.09 s, plus a
  // 4 ms delay: from t0 = 0.094 s. For t > t0, with T = t - t0:
  //   w(t)     = K*V*(1 - exp(-sigma*T))
  //   theta(t) = K*V*(T - (1 - exp(-sigma*T))/sigma)
  const core::MotorParams motor{2.2, 5.0};
  std::vector<double> t, v;
  for (int i = 0; i <= 60; ++i) {
    t.push_back(0.01 * i);
    v.push_back(i >= 10 ? 3.0 : 0.0);
  }
  const sysid::OpenLoopResponse r = sysid::simulate_response(motor, 0.004, t, v);
  const double t0 = 0.094;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double T = std::max(0.0, t[i] - t0);
    const double w = 6.6 * (1.0 - std::exp(-5.0 * T));
    const double theta = 6.6 * (T - (1.0 - std::exp(-5.0 * T)) / 5.0);
    EXPECT_NEAR(r.velocity_rad_s[i], w, 1e-12) << i;
    EXPECT_NEAR(r.position_rad[i], theta, 1e-12) << i;
  }
}

TEST(OpenLoop, DelayOfSeveralSamplesShiftsTheWholeInput) {
  // A delay of 2.5 samples moves the response 25 ms later, nothing else.
  const core::MotorParams motor{1.8, 4.0};
  std::vector<double> t, v, v_late;
  for (int i = 0; i <= 80; ++i) {
    t.push_back(0.01 * i);
    v.push_back(i >= 10 && i < 40 ? 2.0 : 0.0);
  }
  const auto late = sysid::simulate_response(motor, 0.025, t, v);
  const auto half = sysid::simulate_response(motor, 0.005, t, v);
  // Delay 0.025 on samples is delay 0.005 on samples two later.
  for (std::size_t i = 2; i < t.size(); ++i) {
    EXPECT_NEAR(late.velocity_rad_s[i], half.velocity_rad_s[i - 2], 1e-12) << i;
  }
}

TEST(OpenLoop, StartsInTheSteadyStateOfTheFirstVoltage) {
  const std::vector<double> t{0.0, 0.01, 0.02};
  const std::vector<double> v{1.0, 1.0, 1.0};
  const auto r = sysid::simulate_response({2.2, 5.0}, 0.0, t, v);
  EXPECT_DOUBLE_EQ(r.velocity_rad_s[2], 2.2);
  EXPECT_NEAR(r.position_rad[2], 2.2 * 0.02, 1e-15);
}

TEST(FitPercent, IsMatlabsNrmseFit) {
  // y = 0 1 2 3, yhat = 0 1 2 4: ||y - yhat|| = 1, mean(y) = 1.5,
  // ||y - mean|| = sqrt(2.25 + 0.25 + 0.25 + 2.25) = sqrt(5):
  // fit = 100*(1 - 1/sqrt(5)) = 55.278640450 %.
  EXPECT_NEAR(sysid::nrmse_fit_percent({0, 1, 2, 3}, {0, 1, 2, 4}), 55.278640450, 1e-8);
  EXPECT_DOUBLE_EQ(sysid::nrmse_fit_percent({0, 1, 2, 3}, {0, 1, 2, 3}), 100.0);
}

}  // namespace
}  // namespace ddsbot::testing
