#include "gateway_node.hpp"

#include <cstdio>

#include "ddsbot_core/encoder.hpp"
#include "ddsbot_core/pwm.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_node/clock.hpp"
#include "ddsbot_node/log.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::gateway {

using core::Side;

namespace {
constexpr auto kHealthPeriod = std::chrono::seconds(1);
const char* const kTraceHeader =
    "seq,t_s,fw_seq,fw_time_us,left_counts,right_counts,left_pwm,right_pwm,command_delay_us,flags";

std::uint8_t setup_flags(const config::RobotHardware& g) {
  std::uint8_t flags = 0;
  if (g.invert_left_encoder) flags |= protocol::kInvertLeftEncoder;
  if (g.invert_right_encoder) flags |= protocol::kInvertRightEncoder;
  if (g.invert_left_motor) flags |= protocol::kInvertLeftMotor;
  if (g.invert_right_motor) flags |= protocol::kInvertRightMotor;
  return flags;
}

LinkParams link_params(const GatewayParams& p) {
  LinkParams link;
  link.port = p.hardware.port;
  link.baud = p.hardware.baud;
  link.session.sample_period_us =
      static_cast<std::uint32_t>(core::to_ns(p.robot.sample_period_s) / 1000);
  link.session.watchdog_ms =
      static_cast<std::uint16_t>(core::to_ns(p.gateway.firmware_watchdog_s) / 1'000'000);
  link.session.flags = setup_flags(p.hardware);
  // The firmware boots at protocol::kBootBaud and switches once set up, as asked.
  link.session.baud = static_cast<std::uint32_t>(p.hardware.baud);
  link.session.hello_timeout_ns = core::to_ns(p.gateway.hello_timeout_s);
  link.session.ack_timeout_ns = core::to_ns(0.25);
  link.session.silence_timeout_ns = core::to_ns(p.gateway.link_timeout_s);
  link.reconnect_min_s = p.gateway.reconnect_min_s;
  link.reconnect_max_s = p.gateway.reconnect_max_s;
  link.baud = static_cast<int>(protocol::kBootBaud);
  return link;
}
}  // namespace

GatewayNode::GatewayNode(const GatewayParams& params, NodeIo& io)
    : GatewayNode(params, io, nullptr) {}

GatewayNode::GatewayNode(const GatewayParams& params, NodeIo& io, std::unique_ptr<LinkPort> link)
    : params_(params),
      mapper_(params.robot.sample_period_ns()),
      health_writer_(io.writer<msg::LinkHealthPubSubType>(topics::kLinkHealth)),
      digest_(io),
      trace_(io.trace(kTraceHeader)),
      assembler_(core::to_ns(params.gateway.command_timeout_s)) {
  for (Side side : core::kSides) {
    state_writers_[side] =
        io.writer<msg::WheelStatePubSubType>(topics::wheel_state(side), dds::Writers::exclusive);
    command_readers_[side] = guarded_command_reader(io, side, params.command_writers[side]);
  }
  io.wake_on(wake_);
  link_ = link ? std::move(link) : std::make_unique<SerialLink>(link_params(params), wake_);
}

bool GatewayNode::ready() {
  wake_.set_trigger_value(false);
  return link_->status().ever_linked;
}

std::string GatewayNode::status_detail() const {
  const LinkStatus status = link_->status();
  if (status.state == LinkState::linked) return "linked on " + params_.hardware.port;
  return std::string(describe(status.state)) + (status.why.empty() ? "" : ": " + status.why);
}

std::optional<Node::Clock::time_point> GatewayNode::deadline() const {
  if (const auto due_ns = assembler_.deadline_ns()) {
    return std::min(Clock::time_point(std::chrono::nanoseconds(*due_ns)), next_health_);
  }
  return next_health_;
}

Verdict GatewayNode::react(Clock::time_point now) {
  wake_.set_trigger_value(false);
  bool board_reset = false;
  const std::vector<protocol::Telemetry> samples = link_->take_samples(board_reset);
  if (board_reset) {
    mapper_.board_reset();
    missed_seen_ = 0;    // the firmware counts from 0 again
    same_boot_ = false;  // and so do its encoder counts
  }
  for (const protocol::Telemetry& t : samples) {
    publish(t, now);
    if (params_.last_tick && last_seq_ && *last_seq_ >= *params_.last_tick) {
      return Verdict::finished();
    }
  }
  take_commands();
  send_due(now);
  if (now >= next_health_) {
    next_health_ = now + kHealthPeriod;
    publish_health();
  }
  return check_outage();
}

Verdict GatewayNode::check_outage() {
  const LinkStatus status = link_->status();
  if (status.outage_s <= 0.0) {
    next_outage_warning_s_ = 1.0;
    return Verdict::carry_on();
  }
  char text[512];
  if (status.outage_s > params_.gateway.max_outage_s) {
    std::snprintf(text, sizeof text,
                  "the link to %s has been down for %.1f s, longer than gateway.max_outage_s "
                  "(%.1f s): %s",
                  params_.hardware.port.c_str(), status.outage_s, params_.gateway.max_outage_s,
                  status_detail().c_str());
    return Verdict::failed(text);
  }
  // Said at 1, 2, 4, 8 ... s of the outage, so a long one is never silent.
  if (status.outage_s >= next_outage_warning_s_) {
    log::warn("link: down for %.0f s (%s); the run fails after %.1f s (gateway.max_outage_s)",
              next_outage_warning_s_, status_detail().c_str(), params_.gateway.max_outage_s);
    next_outage_warning_s_ *= 2.0;
  }
  return Verdict::carry_on();
}

void GatewayNode::publish(const protocol::Telemetry& t, Clock::time_point now) {
  const RunSample run = mapper_.map(t.seq, t.time_us);
  // Across a gap (a lost frame, a skipped deadline) the stamps still say how
  // long the counts took; across a board reset the counts started again.
  const bool consecutive = same_boot_ && last_seq_ && run.seq > *last_seq_;
  const double dt_s = core::to_s(run.stamp_ns - last_stamp_ns_);
  core::PerWheel<TickDigestWriter::Wheel> digest;
  for (Side side : core::kSides) {
    const int i = side == Side::left ? 0 : 1;
    const std::int64_t counts = t.counts[i];
    msg::WheelState state;
    state.header().seq(run.seq);
    state.header().stamp_ns(run.stamp_ns);
    state.counts(counts);
    state.position_rad(core::counts_to_rad(counts, params_.robot.counts_per_rev));
    state.velocity_rad_s(
        consecutive && dt_s > 0.0
            ? core::counts_to_rad(counts - last_counts_[side], params_.robot.counts_per_rev) / dt_s
            : 0.0);
    state.applied_voltage_v(core::duty_voltage(t.pwm[i], params_.robot.pwm));
    state.last_edge_stamp_ns(mapper_.stamp_of(t.last_edge_us[i]));
    state.last_edge_counts(counts);
    state.edges(t.edges[i]);
    state_writers_[side].write(state);
    digest[side] = {state.velocity_rad_s(), counts};
    last_counts_[side] = counts;
  }
  digest_.add(run.seq, run.stamp_ns, digest);
  last_seq_ = run.seq;
  same_boot_ = true;
  last_stamp_ns_ = run.stamp_ns;
  if (t.command_delay_us != 0xFFFFFFFFu)
    round_trip_.record(std::int64_t{t.command_delay_us} * 1000);
  const auto missed = static_cast<std::uint16_t>(t.deadlines_missed - missed_seen_);
  missed_seen_ = t.deadlines_missed;
  if (missed != 0) {
    deadlines_missed_ += missed;
    // Said once a second at most: it repeats every period when it happens.
    if (now >= next_missed_warning_) {
      next_missed_warning_ = now + std::chrono::seconds(1);
      log::warn(
          "the firmware missed %llu sample deadlines in total: its loop takes longer than "
          "the %.1f ms sample period (a longer period, or a higher baud rate)",
          static_cast<unsigned long long>(deadlines_missed_), 1e3 * params_.robot.sample_period_s);
    }
  }
  const bool driver_fault = (t.flags & protocol::kFlagDriverFault) != 0;
  if (driver_fault) ++driver_fault_samples_;
  if (driver_fault != driver_fault_) {
    driver_fault_ = driver_fault;
    if (driver_fault) {
      log::warn(
          "the motor driver reports a fault (nSF low: over-temperature, a short circuit or "
          "a low supply): it has switched the motors off");
    } else {
      log::info("the motor driver's fault has cleared");
    }
  }
  last_telemetry_ = t;
  assembler_.on_sample(run.seq, run.stamp_ns, t.seq, to_ns(now));
  trace_.row({static_cast<double>(run.seq), core::to_s(run.stamp_ns), static_cast<double>(t.seq),
              static_cast<double>(t.time_us), static_cast<double>(t.counts[0]),
              static_cast<double>(t.counts[1]), static_cast<double>(t.pwm[0]),
              static_cast<double>(t.pwm[1]), static_cast<double>(t.command_delay_us),
              static_cast<double>(t.flags)});
}

void GatewayNode::take_commands() {
  msg::WheelCommand command;
  for (Side side : core::kSides) {
    while (command_readers_[side].take(command)) {
      assembler_.on_command(side, command.state_seq(), command.header().stamp_ns(),
                            command.voltage_v());
    }
  }
}

void GatewayNode::send_due(Clock::time_point now) {
  const std::optional<AssembledCommand> assembled = assembler_.take(to_ns(now));
  if (!assembled) return;
  protocol::Command command{};
  command.seq = ++command_seq_;
  command.answers = assembled->answers_fw_seq;
  for (Side side : core::kSides) {
    command.pwm[side == Side::left ? 0 : 1] =
        static_cast<std::int16_t>(core::pwm_duty(assembled->voltage_v[side], params_.robot.pwm));
  }
  if (!link_->send(command)) return;
  turnaround_.record(to_ns(now) - assembled->waited_since_ns);
  ++commands_sent_;
  if (!assembled->on_time()) ++commands_incomplete_;
}

void GatewayNode::publish_health() {
  const LinkStatus status = link_->status();
  msg::LinkHealth health;
  health.header().seq(commands_sent_);
  health.header().stamp_ns(last_stamp_ns_);
  health.port(params_.hardware.port);
  health.linked(status.state == LinkState::linked);
  health.state(status_detail());
  health.frames_received(status.counters.frames);
  health.frames_lost(frames_lost());
  health.deadlines_missed(deadlines_missed_);
  health.driver_fault_samples(driver_fault_samples_);
  health.crc_errors(status.counters.crc_errors);
  health.framing_errors(status.counters.framing_errors);
  health.version_errors(status.counters.version_errors);
  health.reconnects(status.reconnects);
  health.outage_s(status.outage_s);
  health.longest_outage_s(status.longest_outage_s);
  health.board_resets(status.counters.board_resets);
  health.decoder_errors(last_telemetry_.decoder_errors);
  health.watchdog_trips(last_telemetry_.watchdog_trips);
  health.firmware_frame_errors(last_telemetry_.frame_errors);
  health.commands_sent(commands_sent_);
  health.commands_incomplete(commands_incomplete_);
  health.round_trip_p50_us(1e-3 * static_cast<double>(round_trip_.quantile_ns(0.5)));
  health.round_trip_p99_us(1e-3 * static_cast<double>(round_trip_.quantile_ns(0.99)));
  health.graph_p50_us(1e-3 * static_cast<double>(turnaround_.quantile_ns(0.5)));
  health.graph_p99_us(1e-3 * static_cast<double>(turnaround_.quantile_ns(0.99)));
  health_writer_.write(health);
}

void GatewayNode::finish() {
  digest_.finish(std::chrono::milliseconds(500));
  publish_health();
  health_writer_.wait_for_acknowledgments(std::chrono::milliseconds(500));
  for (Side side : core::kSides) {
    state_writers_[side].wait_for_acknowledgments(std::chrono::milliseconds(500));
  }
}

void GatewayNode::shutdown() {
  // The motors stop now, not when the firmware's watchdog notices.
  protocol::Command stop{};
  stop.seq = ++command_seq_;
  stop.answers = last_telemetry_.seq;
  link_->send(stop);
  // The last word on the link for the summary, however the run ends (an
  // outage under way when the run was stopped is said as such).
  publish_health();
  health_writer_.wait_for_acknowledgments(std::chrono::milliseconds(200));
}

std::uint64_t GatewayNode::frames_lost() const {
  // A seq gap is either a frame lost on the way or a deadline the firmware skipped.
  const std::uint64_t gaps = mapper_.lost();
  return gaps > deadlines_missed_ ? gaps - deadlines_missed_ : 0;
}

std::vector<std::string> GatewayNode::report() const {
  const LinkStatus status = link_->status();
  char text[512];
  std::snprintf(
      text, sizeof text,
      "link %s: %llu frames, %llu lost, %llu CRC and %llu framing errors, %llu "
      "reconnects (longest outage %.2f s%s), %llu board resets; firmware: %u decoder "
      "errors, %u watchdog trips, %llu deadlines missed; round trip median %.0f us, p99 %.0f us "
      "(of which the graph: median %.0f us, p99 %.0f us)",
      params_.hardware.port.c_str(), static_cast<unsigned long long>(status.counters.frames),
      static_cast<unsigned long long>(frames_lost()),
      static_cast<unsigned long long>(status.counters.crc_errors),
      static_cast<unsigned long long>(status.counters.framing_errors),
      static_cast<unsigned long long>(status.reconnects), status.longest_outage_s,
      status.outage_s > 0.0 ? ", not over at the end" : "",
      static_cast<unsigned long long>(status.counters.board_resets), last_telemetry_.decoder_errors,
      last_telemetry_.watchdog_trips, static_cast<unsigned long long>(deadlines_missed_),
      1e-3 * static_cast<double>(round_trip_.quantile_ns(0.5)),
      1e-3 * static_cast<double>(round_trip_.quantile_ns(0.99)),
      1e-3 * static_cast<double>(turnaround_.quantile_ns(0.5)),
      1e-3 * static_cast<double>(turnaround_.quantile_ns(0.99)));
  return {text};
}

}  // namespace ddsbot::gateway
