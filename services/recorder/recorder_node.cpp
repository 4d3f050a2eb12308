#include "recorder_node.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_recording_files/recording_folder.hpp"

namespace ddsbot::recorder {

using core::Side;
namespace files = recording;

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

std::string summary_yaml(const RecorderCounts& c, const std::string& run_id) {
  std::string out = "# ddsbot recorder: what recording.tsv and recording.mat hold\n";
  const auto add = [&](const char* key, std::size_t value, const char* comment) {
    out += std::string(key) + ": " + std::to_string(value) + "   # " + comment + "\n";
  };
  out += "run_id: \"" + run_id + "\"\n";
  add("rows", c.rows, "samples, from the first wheel state to the last");
  add("states_lost", c.states_lost, "wheel states that never came (both wheels)");
  add("duplicates", c.duplicates, "states seen again (lockstep re-sends), dropped");
  add("writer_restarts", c.writer_restarts, "a new writer of the states numbering lower");
  add("board_resets", c.board_resets, "the board restarted (the gateway's count)");
  add("rows_without_command", c.rows_without_command, "a wheel's command never came");
  add("first_seq", c.first_seq.value_or(0), "the first state recorded");
  return out;
}

}  // namespace

RecorderNode::RecorderNode(RecorderParams params, NodeIo& io)
    : params_(std::move(params)),
      io_(io),
      recorder_(params_.settings) {
  // Asked only for its topics (--print-io), it leaves the folder alone.
  if (!io.context().describe_only) claim_folder();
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
  health_ = io.reader<msg::LinkHealthPubSubType>(topics::kLinkHealth);
  progress_ = io.writer<msg::RecorderProgressPubSubType>(topics::kRecorderProgress);
  log::info("recording into %s%s", params_.out_dir.c_str(),
            params_.lossless ? " (lossless: a lost sample fails the run)" : "");
}

void RecorderNode::claim_folder() {
  claim_ = std::make_unique<PathClaim>(files::kFolderClaim, params_.out_dir);
  if (!claim_->claimed()) {
    throw ConfigRefused("--out: another recorder is recording into " + params_.out_dir +
                        " (`ddsbot launch --out` records its own run: give `ddsbot record` "
                        "another folder)");
  }
  const std::string refused =
      files::check_out_folder(params_.out_dir, params_.run_id, params_.force);
  if (!refused.empty()) throw ConfigRefused("--out: " + refused);
  std::filesystem::create_directories(params_.out_dir);  // throws with the reason
}

Verdict RecorderNode::react(Clock::time_point) {
  drain();
  publish_progress(false);
  if (params_.lossless && recorder_.states_lost() > 0) {
    return Verdict::failed("lossless recording: " + std::to_string(recorder_.states_lost()) +
                           " wheel states lost (--lossless)");
  }
  return Verdict::carry_on();
}

void RecorderNode::on_arrival(Side side, SequenceTracker::Arrival arrival,
                              const SequenceTracker& sequence) {
  const std::size_t lost = recorder_.states_lost();
  if (lost == lost_said_) return;
  lost_said_ = lost;
  // Said as it happens, not only at the end (at most once a second).
  if (!loss_log_.allow()) return;
  if (arrival == SequenceTracker::Arrival::gap) {
    log::warn("lost the %s wheel's states seq %llu..%llu (%zu wheel states lost so far)",
              core::name(side), static_cast<unsigned long long>(sequence.gap_from()),
              static_cast<unsigned long long>(sequence.gap_to()), lost);
  } else {
    log::warn(
        "the %s wheel's first recorded state is seq %llu: the earlier ones are lost (this "
        "recorder started late, or again; %zu wheel states lost so far)",
        core::name(side), static_cast<unsigned long long>(sequence.first().value_or(0)), lost);
  }
}

void RecorderNode::drain() {
  const std::size_t rows_before = recorder_.rows();
  for (Side side : core::kSides) {
    msg::WheelState state;
    std::uint64_t writer = 0;
    while (states_[side].take(state, nullptr, &writer)) {
      const StateSample sample{state.header().seq(),    state.header().stamp_ns(),
                               state.counts(),          state.position_rad(),
                               state.velocity_rad_s(),  state.applied_voltage_v()};
      const SequenceTracker::Arrival arrival = recorder_.on_state(side, sample, writer);
      on_arrival(side, arrival, recorder_.sequence(side));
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
  msg::LinkHealth health;
  while (health_.take(health)) recorder_.on_board_resets(health.board_resets());
  if (recorder_.rows() > rows_before) io_.mark_active();
}

void RecorderNode::publish_progress(bool always) {
  const std::optional<std::uint64_t> through = recorder_.recorded_through();
  if (!through) return;
  if (!always && progress_sent_ && *through < *progress_sent_ + kProgressEveryTicks) return;
  if (progress_sent_ && *through == *progress_sent_) return;
  msg::RecorderProgress progress;
  progress.header().seq(progress_count_++);
  progress.recorded_through(*through);
  progress_.write(progress);
  progress_sent_ = through;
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
  written_ = true;
  const RecorderCounts c = recorder_.counts();
  if (c.rows == 0) {
    // A run that failed before its first sample must not replace a recording.
    log::warn("no wheel state came: nothing written to %s", params_.out_dir.c_str());
    return;
  }
  const std::filesystem::path dir(params_.out_dir);
  for (const std::string& stale : files::remove_derived_files(params_.out_dir)) {
    log::info("removed %s: it described the recording this one replaces", stale.c_str());
  }
  const recording::Recording table = recorder_.table();
  const std::string tsv = (dir / files::kTsvFile).string();
  const std::string mat = (dir / files::kMatFile).string();
  recording::write_tsv(table, tsv);
  recording::write_mat(table, mat);
  write_text_file((dir / files::kConfigFile).string(), params_.effective_config);
  write_text_file((dir / files::kSummaryFile).string(), summary_yaml(c, params_.run_id));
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
  if (c.duplicates > 0) {
    lines.push_back(std::to_string(c.duplicates) + " duplicate state(s) dropped (re-sends)");
  }
  if (c.writer_restarts > 0) {
    lines.push_back(std::to_string(c.writer_restarts) + " restart(s) of the states' writer");
  }
  if (c.board_resets > 0) lines.push_back(std::to_string(c.board_resets) + " board reset(s)");
  if (c.rows_without_command > 0) {
    lines.push_back(std::to_string(c.rows_without_command) + " sample(s) without a command");
  }
  return lines;
}

}  // namespace ddsbot::recorder
