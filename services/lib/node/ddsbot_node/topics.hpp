// Topic names: the graph's wiring, written once.
#pragma once

#include <string>

#include "ddsbot_core/side.hpp"

namespace ddsbot::topics {

inline std::string wheel_state(core::Side side) {
  return std::string("ddsbot/wheel/") + core::name(side) + "/state";
}
inline std::string wheel_command(core::Side side) {
  return std::string("ddsbot/wheel/") + core::name(side) + "/command";
}
inline std::string wheel_setpoint(core::Side side) {
  return std::string("ddsbot/wheel/") + core::name(side) + "/setpoint";
}
inline const char* const kBodyCommand = "ddsbot/body/command";
inline const char* const kOdometry = "ddsbot/odometry";
// The launcher's copy of the last odometry, for a restarted estimator.
inline const char* const kOdometryResume = "ddsbot/odometry/resume";
inline const char* const kGroundTruth = "ddsbot/plant/ground_truth";
inline const char* const kStatus = "ddsbot/status";
// The ping-pong of `ddsbot bench` (its readers best effort, as the control
// path's are, or reliable for comparison).
inline std::string bench_topic(const char* direction, bool reliable) {
  return std::string(reliable ? "ddsbot/bench/reliable/" : "ddsbot/bench/") + direction;
}
inline const char* const kLinkHealth = "ddsbot/gateway/health";
// The clock's ticks in batches, for the launcher's summary (see Monitor.idl).
inline const char* const kTickDigest = "ddsbot/monitor/ticks";
// The estimator's newest estimate, once for all the ticks it integrated in
// one go (a tick digest's batch in lockstep, a tick in real time): what the
// launcher's summary and a restarted estimator need, without a reader of
// every estimate. That reader, reliable, in a process of its own, cost a
// lockstep graph a third of its speed (docs/performance.md). Not recorded:
// a copy of ddsbot/odometry, which is.
inline const char* const kMonitorOdometry = "ddsbot/monitor/odometry";
// How far the graph's recorder has recorded (see Recorder.idl).
inline const char* const kRecorderProgress = "ddsbot/recorder/progress";
// A lockstep graph's per-tick samples again, a batch at a time: every one
// for its recorder, and, for its Foxglove bridge, at most bridge.max_rate_hz
// a second of each writer (what a live view can show). Two topics, so that
// a graph with a bridge but no recorder copies a few samples a second, not
// every one.
inline const char* const kRecorderBatch = "ddsbot/recorder/batch";
inline const char* const kLiveBatch = "ddsbot/live/batch";
inline const char* const kParameterChange = "ddsbot/parameters/change";
// The `source` of the changes `ddsbot launch --set` writes on it.
inline const char* const kLaunchSetSource = "ddsbot launch --set";
// Lockstep: the scenario's references for the ticks ahead (see Scenario.idl).
inline const char* const kScenarioAhead = "ddsbot/scenario/ahead";

}  // namespace ddsbot::topics
