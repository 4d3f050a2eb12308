// What `ddsbot sweep` runs: the swept keys and their values (KEY=A:STEP:B or
// KEY=V1,V2,...), every combination of them, and each combination's noise
// seeds. Pure: the keys are checked against the declared parameters' docs,
// which the caller passes in, so a test needs no files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ddsbot_config/param.hpp"

namespace ddsbot::launcher {

// A sweep that must not run; what() is the whole message.
struct SweepError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct SweepAxis {
  std::string key;  // as in the effective config: controller.kp_v_s_per_rad, robot.motors.left.sigma_per_s
  std::vector<double> values;
  bool integral = false;  // an integer key: its values print without a point
};

// More runs than this need --force: a typo in a step (0.001 for 0.1) should
// not start a night's work.
inline constexpr std::size_t kMaxSweepRuns = 10'000;

// The key a noise seed sets, and the one that turns the noise on.
inline constexpr const char* kSeedKey = "plant.noise.seed";
inline constexpr const char* kNoiseKey = "plant.noise.enabled";

// The declared parameter a config path names: list indexes become [], a
// wheel of motors or true_motors becomes <wheel>, and the robot file's keys
// are under robot. ("robot.motors.left.sigma_per_s" -> "robot.motors.<wheel>.sigma_per_s").
std::string declared_path(const std::string& key);

// `docs`: every declared key, robot file keys prefixed "robot.". Throws
// SweepError for an unknown key (with the closest known one), a key that is
// not a number, a value that is not one or is outside the key's declared
// range, a range with no values or with a step of 0 or less, an integer key
// given a fraction.
SweepAxis parse_axis(const std::string& text, const std::vector<config::ParamDoc>& docs);

struct SweepPlan {
  std::vector<SweepAxis> axes;
  int seeds = 1;  // 1: the config's own seed; N > 1: seeds 1..N, noise on
};

// One run of the sweep: the value of each axis, in the plan's order.
struct SweepPoint {
  std::size_t index = 0;  // 0-based, in the table's order
  std::vector<double> values;
  std::int64_t seed = 0;  // with seeds > 1; 0: the config's
};

// How many runs the plan makes (saturating at SIZE_MAX).
std::size_t run_count(const SweepPlan& plan);

// Throws SweepError if the plan has no axis, an axis twice, sets the seed
// while --seeds does, or makes more than kMaxSweepRuns runs without `force`.
void check_plan(const SweepPlan& plan, bool force);

// Every combination, the last axis varying fastest, each seed of one
// combination together.
std::vector<SweepPoint> expand(const SweepPlan& plan);

// A value as the table, the config and the file names print it: %.10g, and
// an integer key without a point.
std::string value_text(double value, bool integral);

}  // namespace ddsbot::launcher
