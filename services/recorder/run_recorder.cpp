#include "run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "ddsbot_core/stamp.hpp"
#include "ddsbot_recording_files/columns.hpp"

namespace ddsbot::recorder {

using core::Side;
namespace column = recording::column;

RunRecorder::RunRecorder(const RecorderSettings& settings)
    : settings_(settings), sequences_(settings.from_the_first_tick) {}

SequenceTracker::Arrival RunRecorder::on_state(Side side, const StateSample& state,
                                               std::uint64_t writer) {
  const SequenceTracker::Arrival arrival = sequences_.on_state(side, state.seq, writer);
  if (arrival == SequenceTracker::Arrival::duplicate) return arrival;
  if (!origin_ns_) {
    origin_ns_ = state.stamp_ns - static_cast<std::int64_t>(state.seq) * settings_.period_ns;
  }
  Row& row = rows_[state.stamp_ns];
  if (!row.wheels[Side::left].has_state && !row.wheels[Side::right].has_state) ++state_rows_;
  Wheel& wheel = row.wheels[side];
  wheel.has_state = true;
  wheel.state = state;
  return arrival;
}

void RunRecorder::on_command(Side side, std::int64_t state_stamp_ns, double voltage_v) {
  rows_[state_stamp_ns].wheels[side].command_v = voltage_v;
}

void RunRecorder::on_wheel_setpoint(Side side, std::int64_t stamp_ns, double velocity_rad_s) {
  if (settings_.references.source == core::ReferenceSource::body) return;
  references_[side][stamp_ns] = Reference{velocity_rad_s, false};
}

void RunRecorder::on_wheel_voltage(Side side, std::int64_t stamp_ns, double voltage_v) {
  if (settings_.references.source == core::ReferenceSource::body) return;
  references_[side][stamp_ns] = Reference{voltage_v, true};
}

void RunRecorder::on_body_command(std::int64_t stamp_ns, const core::BodyTwist& twist) {
  if (settings_.references.source == core::ReferenceSource::wheel) return;
  for (Side side : core::kSides) {
    references_[side][stamp_ns] =
        Reference{settings_.references.kinematics.wheel_speed_rad_s(side, twist), false};
  }
}

void RunRecorder::on_odometry(std::int64_t stamp_ns, const core::Pose2D& pose) {
  rows_[stamp_ns].odometry = pose;
}

void RunRecorder::on_truth(std::int64_t stamp_ns, const core::Pose2D& pose) {
  rows_[stamp_ns].truth = pose;
}

double RunRecorder::setpoint_at(Side side, std::int64_t stamp_ns) const {
  const auto& history = references_[side];
  auto it = history.upper_bound(stamp_ns);
  if (it == history.begin()) return kNaN;
  --it;
  if (it->second.open_loop) return kNaN;
  if (stamp_ns - it->first > core::to_ns(settings_.references.timeout_s)) return kNaN;
  return it->second.value;
}

RunRecorder::Window RunRecorder::window() const {
  const auto has_state = [](const Row& row) {
    return row.wheels[Side::left].has_state || row.wheels[Side::right].has_state;
  };
  auto begin = rows_.begin();
  while (begin != rows_.end() && !has_state(begin->second)) ++begin;
  auto end = rows_.end();
  while (end != begin && !has_state(std::prev(end)->second)) --end;
  return {begin, end};
}

recording::Recording RunRecorder::table() const {
  const auto [begin, end] = window();
  const auto n = static_cast<std::size_t>(std::distance(begin, end));
  std::vector<double> t(n), seq(n);
  struct WheelColumns {
    std::vector<double> voltage, velocity, position, counts, command, setpoint;
  };
  core::PerWheel<WheelColumns> wheels;
  for (Side side : core::kSides) {
    WheelColumns& w = wheels[side];
    for (auto* c : {&w.voltage, &w.velocity, &w.position, &w.counts, &w.command, &w.setpoint}) {
      c->assign(n, kNaN);
    }
  }
  std::vector<double> ox(n), oy(n), ophi(n), tx(n), ty(n), tphi(n);

  const std::int64_t origin_ns = origin_ns_.value_or(0);
  std::size_t i = 0;
  for (auto it = begin; it != end; ++it) {
    const std::int64_t stamp_ns = it->first;
    const Row& row = it->second;
    t[i] = core::to_s(stamp_ns - origin_ns);
    seq[i] = kNaN;
    for (Side side : core::kSides) {
      const Wheel& wheel = row.wheels[side];
      WheelColumns& w = wheels[side];
      if (wheel.has_state) {
        if (side == Side::left || std::isnan(seq[i])) seq[i] = static_cast<double>(wheel.state.seq);
        w.voltage[i] = wheel.state.applied_voltage_v;
        w.velocity[i] = wheel.state.velocity_rad_s;
        w.position[i] = wheel.state.position_rad;
        w.counts[i] = static_cast<double>(wheel.state.counts);
      }
      w.command[i] = wheel.command_v;
      w.setpoint[i] = setpoint_at(side, stamp_ns);
    }
    ox[i] = row.odometry.x_m;
    oy[i] = row.odometry.y_m;
    ophi[i] = row.odometry.phi_rad;
    tx[i] = row.truth.x_m;
    ty[i] = row.truth.y_m;
    tphi[i] = row.truth.phi_rad;
    ++i;
  }

  recording::Recording out;
  out.add(column::kTime, std::move(t));
  out.add(column::kSeq, std::move(seq));
  for (Side side : core::kSides) {
    WheelColumns& w = wheels[side];
    out.add(column::wheel(side, column::kVoltage), std::move(w.voltage));
    out.add(column::wheel(side, column::kVelocity), std::move(w.velocity));
    out.add(column::wheel(side, column::kPosition), std::move(w.position));
    out.add(column::wheel(side, column::kCounts), std::move(w.counts));
    out.add(column::wheel(side, column::kCommand), std::move(w.command));
    out.add(column::wheel(side, column::kSetpoint), std::move(w.setpoint));
  }
  out.add(column::kOdomX, std::move(ox));
  out.add(column::kOdomY, std::move(oy));
  out.add(column::kOdomPhi, std::move(ophi));
  out.add(column::kTruthX, std::move(tx));
  out.add(column::kTruthY, std::move(ty));
  out.add(column::kTruthPhi, std::move(tphi));
  return out;
}

RecorderCounts RunRecorder::counts() const {
  RecorderCounts c;
  const auto [begin, end] = window();
  c.rows = static_cast<std::size_t>(std::distance(begin, end));
  c.states_lost = states_lost();
  c.board_resets = board_resets_;
  c.duplicates = sequences_.duplicates();
  c.writer_restarts = sequences_.writer_restarts();
  c.first_seq = sequences_.first_seq();
  for (auto it = begin; it != end; ++it) {
    const Row& row = it->second;
    for (Side side : core::kSides) {
      if (row.wheels[side].has_state && std::isnan(row.wheels[side].command_v)) {
        ++c.rows_without_command;
        break;
      }
    }
  }
  return c;
}

}  // namespace ddsbot::recorder
