#include "recorder_node.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "ddsbot_common/convert.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/topics.hpp"

namespace ddsbot::recorder {

using core::Side;

namespace {

// Written whole to a temporary name, then renamed, as the recording is.
void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::string summary_yaml(const RecorderCounts& c) {
  return "# ddsbot recorder: what recording.tsv and recording.mat hold\n"
         "rows: " +
         std::to_string(c.rows) + "\n" + "states_lost: " + std::to_string(c.states_lost) +
         "   # wheel-state sequence gaps\n" + "source_restarts: " + std::to_string(c.restarts) +
         "   # sequence went back (board reset)\n" +
         "rows_without_command: " + std::to_string(c.rows_without_command) + "\n";
}

}  // namespace

RecorderNode::RecorderNode(RecorderParams params, NodeIo& io)
    : params_(std::move(params)), io_(io), recorder_(params_.references) {
  std::filesystem::create_directories(params_.out_dir);  // throws with the reason
  for (Side side : core::kSides) {
    // The control path's topics, which every graph has, from the first tick.
    states_[side] = io.reader<msg::WheelStatePubSubType>(topics::wheel_state(side),
                                                         dds::Channel::stream, Match::before_ready);
    commands_[side] = io.reader<msg::WheelCommandPubSubType>(
        topics::wheel_command(side), dds::Channel::stream, Match::before_ready);
    setpoints_[side] = io.reader<msg::WheelSetpointPubSubType>(topics::wheel_setpoint(side));
  }
  body_ = io.reader<msg::BodyCommandPubSubType>(topics::kBodyCommand);
  odometry_ = io.reader<msg::OdometryEstimatePubSubType>(topics::kOdometry);
  truth_ = io.reader<msg::Pose2DPubSubType>(topics::kGroundTruth);
  log::info("recording into %s", params_.out_dir.c_str());
}

Verdict RecorderNode::react(Clock::time_point) {
  drain();
  return Verdict::carry_on();
}

void RecorderNode::drain() {
  const std::size_t rows_before = recorder_.rows();
  for (Side side : core::kSides) {
    msg::WheelState state;
    while (states_[side].take(state)) {
      recorder_.on_state(side, StateSample{state.header().seq(), state.header().stamp_ns(),
                                           state.counts(), state.position_rad(),
                                           state.velocity_rad_s(), state.applied_voltage_v()});
    }
    msg::WheelCommand command;
    while (commands_[side].take(command)) {
      recorder_.on_command(side, command.header().stamp_ns(), command.voltage_v());
    }
    msg::WheelSetpoint setpoint;
    while (setpoints_[side].take(setpoint)) {
      if (setpoint.open_loop()) {
        recorder_.on_wheel_voltage(side, setpoint.header().stamp_ns(), setpoint.voltage_v());
      } else {
        recorder_.on_wheel_setpoint(side, setpoint.header().stamp_ns(), setpoint.velocity_rad_s());
      }
    }
  }
  msg::BodyCommand body;
  while (body_.take(body)) {
    recorder_.on_body_command(body.header().stamp_ns(), convert::to_core(body));
  }
  msg::OdometryEstimate estimate;
  while (odometry_.take(estimate)) {
    recorder_.on_odometry(estimate.header().stamp_ns(), convert::to_core(estimate));
  }
  msg::Pose2D truth;
  while (truth_.take(truth)) recorder_.on_truth(truth.header().stamp_ns(), convert::to_core(truth));
  if (recorder_.rows() > rows_before) io_.mark_active();
}

void RecorderNode::finish() {
  drain();
  write_files();
}

void RecorderNode::shutdown() {
  if (written_) return;
  try {
    drain();
    write_files();
  } catch (const std::exception& e) {
    // Shutdown must not throw; the files already there stay whole (renames).
    log::error("recording not written: %s", e.what());
  }
}

void RecorderNode::write_files() {
  const std::filesystem::path dir(params_.out_dir);
  const recording::Recording table = recorder_.table();
  const std::string tsv = (dir / "recording.tsv").string();
  const std::string mat = (dir / "recording.mat").string();
  recording::write_tsv(table, tsv);
  recording::write_mat(table, mat);
  write_text_file((dir / "config.yaml").string(), params_.effective_config);
  write_text_file((dir / "recording_summary.yaml").string(), summary_yaml(recorder_.counts()));
  written_ = true;
  written_files_ = {tsv, mat};
  const RecorderCounts c = recorder_.counts();
  log::info("wrote %s and %s: %zu samples, %zu lost", tsv.c_str(), mat.c_str(), c.rows,
            c.states_lost);
}

// Every heartbeat asks for it: the two numbers it needs are kept as they come.
std::string RecorderNode::status_detail() const {
  return "recorded " + std::to_string(recorder_.rows()) + " samples, " +
         std::to_string(recorder_.states_lost()) + " lost";
}

std::vector<std::string> RecorderNode::report() const {
  const RecorderCounts c = recorder_.counts();
  std::vector<std::string> lines{status_detail()};
  if (c.restarts > 0) lines.push_back(std::to_string(c.restarts) + " source restart(s)");
  if (c.rows_without_command > 0) {
    lines.push_back(std::to_string(c.rows_without_command) + " sample(s) without a command");
  }
  return lines;
}

}  // namespace ddsbot::recorder
