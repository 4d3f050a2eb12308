// What a recorder has seen of a run, framework-free: samples of every topic
// in, one table row per sample time out. Rows are keyed by the wheel state's
// stamp, which the commands, odometry and ground truth of that sample carry
// too. The table holds the run's window only: from the first wheel state to
// the last (a simulated Uno's ground truth goes on after the gateway ends).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ddsbot_core/kinematics.hpp"
#include "ddsbot_core/pose.hpp"
#include "ddsbot_core/reference_tracker.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "sequence_tracker.hpp"

namespace ddsbot::recorder {

struct StateSample {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t counts = 0;
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double applied_voltage_v = 0.0;
};

struct RecorderCounts {
  std::size_t rows = 0;
  std::size_t states_lost = 0;  // both wheels' gaps, and a missing head (see missed_head)
  std::size_t duplicates = 0;   // samples seen again (lockstep re-sends), dropped
  std::size_t writer_restarts = 0;  // a new writer of the states numbering from lower down
  std::size_t board_resets = 0;     // the gateway's count: the board restarted
  std::size_t rows_without_command = 0;  // a wheel's command never came
  std::optional<std::uint64_t> first_seq;  // the first state recorded
};

struct ReferenceSettings {
  core::DiffDriveKinematics kinematics;
  core::ReferenceSource source = core::ReferenceSource::any;
  double timeout_s = 0.0;  // the controllers' setpoint timeout
};

struct RecorderSettings {
  ReferenceSettings references;
  std::int64_t period_ns = 0;  // the sample period: seq k is k periods into the run
  bool from_the_first_tick = true;  // see StateSequences
};

class RunRecorder {
 public:
  explicit RunRecorder(const RecorderSettings& settings);

  // `writer` tells the state's DDS writers apart (SequenceTracker). A
  // duplicate is dropped; the arrival says what it was, so that a gap can be
  // warned of as it happens.
  SequenceTracker::Arrival on_state(core::Side side, const StateSample& state,
                                    std::uint64_t writer = 0);
  void on_command(core::Side side, std::int64_t state_stamp_ns, double voltage_v);
  void on_wheel_setpoint(core::Side side, std::int64_t stamp_ns, double velocity_rad_s);
  void on_wheel_voltage(core::Side side, std::int64_t stamp_ns, double voltage_v);
  void on_body_command(std::int64_t stamp_ns, const core::BodyTwist& twist);
  void on_odometry(std::int64_t stamp_ns, const core::Pose2D& pose);
  void on_truth(std::int64_t stamp_ns, const core::Pose2D& pose);
  void on_board_resets(std::size_t board_resets) { board_resets_ = board_resets; }

  // The rows from the first wheel state to the last, in stamp order, t_s the
  // run's time (seq 0 at 0); NaN where nothing came.
  recording::Recording table() const;
  // All counts; a pass over every row (for the end of the run).
  RecorderCounts counts() const;
  // Wheel states lost so far, without that pass.
  std::size_t states_lost() const { return sequences_.states_lost(); }
  std::optional<std::uint64_t> recorded_through() const { return sequences_.recorded_through(); }
  const SequenceTracker& sequence(core::Side side) const { return sequences_.wheel(side); }
  // Rows in the window so far (a state of either wheel at their stamp).
  std::size_t rows() const { return state_rows_; }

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

  // The rows of the run's window: [first row with a state, last such row].
  using Rows = std::map<std::int64_t, Row>;
  struct Window {
    Rows::const_iterator begin, end;
  };
  Window window() const;

  RecorderSettings settings_;
  Rows rows_;
  std::size_t state_rows_ = 0;
  std::optional<std::int64_t> origin_ns_;  // the stamp of seq 0
  core::PerWheel<std::map<std::int64_t, Reference>> references_;
  StateSequences sequences_;
  std::size_t board_resets_ = 0;
};

}  // namespace ddsbot::recorder
