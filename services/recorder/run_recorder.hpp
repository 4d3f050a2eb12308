// What a recorder has seen of a run, framework-free: samples of every topic
// in, one table row per sample time out. Rows are keyed by the wheel state's
// stamp, which the commands, odometry and ground truth of that sample carry
// too; a board reset restarts the sequence numbers but not the stamps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/reference_tracker.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_recording/recording.hpp"

namespace ddsbot::recorder {

struct StateSample {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t counts = 0;
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double applied_voltage_v = 0.0;
};

// Sequence gaps in one wheel's states, counted as they arrive.
struct GapCounter {
  std::size_t received = 0;
  std::size_t lost = 0;      // seq numbers skipped
  std::size_t restarts = 0;  // seq went back: the source restarted (a board reset)
  void on_seq(std::uint64_t seq);

 private:
  bool any_ = false;
  std::uint64_t last_ = 0;
};

struct RecorderCounts {
  std::size_t rows = 0;
  std::size_t states_lost = 0;  // both wheels' sequence gaps
  std::size_t restarts = 0;
  std::size_t rows_without_command = 0;  // a wheel's command never came
};

struct ReferenceSettings {
  core::DiffDriveKinematics kinematics;
  core::ReferenceSource source = core::ReferenceSource::any;
  double timeout_s = 0.0;  // the controllers' setpoint timeout
};

class RunRecorder {
 public:
  explicit RunRecorder(const ReferenceSettings& references);

  void on_state(core::Side side, const StateSample& state);
  void on_command(core::Side side, std::int64_t state_stamp_ns, double voltage_v);
  void on_wheel_setpoint(core::Side side, std::int64_t stamp_ns, double velocity_rad_s);
  void on_wheel_voltage(core::Side side, std::int64_t stamp_ns, double voltage_v);
  void on_body_command(std::int64_t stamp_ns, const core::BodyTwist& twist);
  void on_odometry(std::int64_t stamp_ns, const core::Pose2D& pose);
  void on_truth(std::int64_t stamp_ns, const core::Pose2D& pose);

  // Every row in stamp order, t_s from the first; NaN where nothing came.
  recording::Recording table() const;
  // All counts; a pass over every row (for the end of the run).
  RecorderCounts counts() const;
  // Wheel states lost so far, without that pass (for the status heartbeat).
  std::size_t states_lost() const {
    return gaps_[core::Side::left].lost + gaps_[core::Side::right].lost;
  }
  std::size_t rows() const { return rows_.size(); }

 private:
  static constexpr double kNaN = __builtin_nan("");
  struct Wheel {
    bool has_state = false;
    StateSample state;
    double command_v = kNaN;
  };
  struct Row {
    core::PerWheel<Wheel> wheels;
    core::Pose2D odometry{kNaN, kNaN, kNaN};
    core::Pose2D truth{kNaN, kNaN, kNaN};
  };
  struct Reference {
    double value;  // rad/s, or V when open_loop
    bool open_loop;
  };
  // The velocity reference in force at stamp_ns, as the controller judges it
  // (newest at or before, stale after the timeout); NaN for none or open loop.
  double setpoint_at(core::Side side, std::int64_t stamp_ns) const;

  ReferenceSettings settings_;
  std::map<std::int64_t, Row> rows_;
  core::PerWheel<std::map<std::int64_t, Reference>> references_;
  core::PerWheel<GapCounter> gaps_;
};

}  // namespace ddsbot::recorder
