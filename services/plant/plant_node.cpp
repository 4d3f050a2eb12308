#include "plant_node.hpp"

#include <cstdio>

#include "ddsbot_config/config_enums.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_node/clock.hpp"
#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_node/topics.hpp"

namespace ddsbot::plant {

using core::Side;

namespace {
constexpr std::int64_t kSlowWheelNoticeNs = 500'000'000;
constexpr auto kFinalDeliveryTimeout = std::chrono::milliseconds(1000);
// Lockstep: a tick unanswered this long (wall time: many times a tick's round
// trip, docs/performance.md, and far inside lockstep_timeout_s) lost a sample
// on the best-effort control path, or has a controller that just (re)started:
// its states go out again.
constexpr std::int64_t kResendAfterNs = 20'000'000;
// Tick 0 goes out as the graph starts, possibly before every endpoint matched.
constexpr std::int64_t kFirstResendAfterNs = 5'000'000;
const char* const kTraceHeader =
    "tick,t_s,left_requested_v,left_applied_v,left_counts,left_true_rad_s,left_true_rad,"
    "right_requested_v,right_applied_v,right_counts,right_true_rad_s,right_true_rad,"
    "x_m,y_m,phi_rad";

using ddsbot::to_ns;
}  // namespace

PlantParams plant_params(const config::Config& config, const ServiceContext& context) {
  PlantParams p{config.robot, config.plant, std::nullopt,
                config.lockstep() && has_recorder(config), {}};
  if (context.clock && context.duration_s > 0.0) {
    p.last_tick = core::ticks_in(context.duration_s, config.robot.sample_period_ns());
  }
  for (Side side : core::kSides) p.command_writers[side] = wheel_command_writers(config, side);
  return p;
}

PlantNode::PlantNode(const PlantParams& params, NodeIo& io)
    : params_(params),
      lockstep_(params.plant.clock == config::PlantClock::lockstep),
      plant_(params.robot, params.plant.simulation),
      stall_(core::to_ns(params.plant.lockstep_timeout_s), core::kTimeoutSliceNs),
      clock_(plant_.period_ns()),
      truth_writer_(
          io.writer<msg::Pose2DPubSubType>(topics::kGroundTruth, dds::Writers::exclusive)),
      digest_(io),
      batcher_(io.batcher()),
      trace_(io.trace(kTraceHeader)) {
  for (Side side : core::kSides) {
    state_writers_[side] =
        io.writer<msg::WheelStatePubSubType>(topics::wheel_state(side), dds::Writers::exclusive);
    command_readers_[side] = guarded_command_reader(io, side, params.command_writers[side]);
  }
  if (params_.wait_for_recorder && lockstep_) {
    progress_reader_ = io.reader<msg::RecorderProgressPubSubType>(topics::kRecorderProgress);
    log::info("lockstep: at most %llu ticks ahead of the recorder, so that it loses nothing",
              static_cast<unsigned long long>(kRecorderWindowTicks));
  }
}

void PlantNode::drain_progress() {
  msg::RecorderProgress progress;
  while (progress_reader_.take(progress)) {
    if (!recorded_through_ || progress.recorded_through() > *recorded_through_) {
      recorded_through_ = progress.recorded_through();
    }
  }
}

bool PlantNode::recorder_keeps_up() const {
  if (!params_.wait_for_recorder) return true;
  // The next tick is plant_.tick() + 1; before any progress, seq -1.
  const std::uint64_t next = plant_.tick() + 1;
  return recorded_through_ ? next <= *recorded_through_ + kRecorderWindowTicks
                           : next < kRecorderWindowTicks;
}

Verdict PlantNode::start(Clock::time_point now) {
  log::info("starting the %s clock", config::to_string(params_.plant.clock));
  barrier_.expect(0);
  publish_tick(now);
  stall_.progress(to_ns(now));
  clock_.start(to_ns(now));
  return Verdict::carry_on();
}

Verdict PlantNode::react(Clock::time_point now) {
  drain_commands(now);
  drain_progress();
  return lockstep_ ? react_lockstep(now) : react_realtime(now);
}

std::optional<Node::Clock::time_point> PlantNode::deadline() const {
  return time_point_at_ns(lockstep_ ? std::min(stall_.next_check_ns(), resend_at_ns_)
                                    : clock_.deadline_ns());
}

Verdict PlantNode::react_lockstep(Clock::time_point now) {
  // The last tick is answered too, so that every service's output ends at
  // the same tick in every run.
  while (barrier_.complete()) {
    if (at_end()) return Verdict::finished();
    if (!recorder_keeps_up()) {
      // What the recorder waits for may be in this service's batch.
      if (batcher_ != nullptr) batcher_->flush();
      break;
    }
    step(barrier_.voltages());
    barrier_.expect(plant_.tick());
    publish_tick(now);
    stall_.progress(to_ns(now));
    told_slow_ = false;
  }
  const bool answered = barrier_.complete();  // then it is the recorder it waits for
  if (!answered && to_ns(now) >= resend_at_ns_) resend_unanswered(now);
  stall_.observe(to_ns(now));
  if (!told_slow_ && stall_.waited_ns() >= kSlowWheelNoticeNs) {
    told_slow_ = true;
    if (answered) {
      log::warn("lockstep: tick %llu waits for the recorder (recorded up to %s)",
                static_cast<unsigned long long>(plant_.tick()), recorded_text().c_str());
    } else {
      log::warn("lockstep: tick %llu waits for wheel %s; the robot does not move meanwhile",
                static_cast<unsigned long long>(plant_.tick()), missing_wheels().c_str());
    }
  }
  if (!stall_.expired()) return Verdict::carry_on();
  char why[256];
  if (answered) {
    std::snprintf(why, sizeof why,
                  "lockstep: the recorder recorded nothing beyond %s for %.1f s (tick %llu, "
                  "t=%.2f s); it must keep within %llu ticks",
                  recorded_text().c_str(), params_.plant.lockstep_timeout_s,
                  static_cast<unsigned long long>(plant_.tick()), core::to_s(plant_.stamp_ns()),
                  static_cast<unsigned long long>(kRecorderWindowTicks));
  } else {
    std::snprintf(why, sizeof why,
                  "lockstep: no command from wheel %s for tick %llu (t=%.2f s) within %.1f s",
                  missing_wheels().c_str(), static_cast<unsigned long long>(plant_.tick()),
                  core::to_s(plant_.stamp_ns()), params_.plant.lockstep_timeout_s);
  }
  return Verdict::failed(why);
}

Verdict PlantNode::react_realtime(Clock::time_point now) {
  if (!clock_.due(to_ns(now))) return Verdict::carry_on();
  clock_.tick(to_ns(now));
  // The commands that answer the state just published are fresh; anything
  // older than the timeout is replaced by 0 V.
  const std::int64_t timeout_ns = core::to_ns(params_.plant.command_timeout_s);
  core::PerWheel<double> voltages;
  for (Side side : core::kSides) {
    voltages[side] = hold_.voltage_at(side, plant_.stamp_ns(), timeout_ns);
    if (!hold_.fresh(side, plant_.stamp_ns(), timeout_ns) && plant_.tick() > 0 &&
        stale_log_.allow()) {
      log::warn("no fresh command from wheel %s at t=%.2f s: applying 0 V", core::name(side),
                core::to_s(plant_.stamp_ns()));
    }
  }
  step(voltages);
  publish_tick(now);
  return at_end() ? Verdict::finished() : Verdict::carry_on();
}

void PlantNode::write_states() {
  for (Side side : core::kSides) {
    msg::WheelState state = convert::to_msg(plant_.reading(side), plant_.tick(), plant_.stamp_ns());
    state_writers_[side].write(state);
  }
}

void PlantNode::resend_unanswered(Clock::time_point now) {
  ++resends_;
  if (resend_log_.allow()) {
    log::info("lockstep: tick %llu unanswered by wheel %s for %.0f ms: its states go out again",
              static_cast<unsigned long long>(plant_.tick()), missing_wheels().c_str(),
              1e-6 * static_cast<double>(resend_after_ns()));
  }
  write_states();
  resend_at_ns_ = to_ns(now) + resend_after_ns();
}

std::int64_t PlantNode::resend_after_ns() const {
  return plant_.tick() == 0 ? kFirstResendAfterNs : kResendAfterNs;
}

void PlantNode::publish_tick(Clock::time_point now) {
  const std::uint64_t tick = plant_.tick();
  const std::int64_t stamp_ns = plant_.stamp_ns();
  const core::Pose2D& pose = plant_.true_pose();
  const auto lose_every = static_cast<std::uint64_t>(params_.plant.faults.lose_samples_every_ticks);
  const bool lose = lockstep_ && lose_every > 0 && tick > 0 && tick % lose_every == 0;
  for (Side side : core::kSides) lose_answer_[side] = lose;
  if (!lose) write_states();
  resend_at_ns_ = to_ns(now) + resend_after_ns();
  latency_.state_published(tick, now);
  if (lockstep_ && last_publish_) {
    tick_interval_.record(
        std::chrono::duration_cast<std::chrono::nanoseconds>(now - *last_publish_).count());
  }
  last_publish_ = now;
  msg::Pose2D truth = convert::to_msg(pose, 0.0, 0.0, tick, stamp_ns);
  truth_writer_.write(truth);

  const core::WheelReading& l = plant_.reading(Side::left);
  const core::WheelReading& r = plant_.reading(Side::right);
  core::PerWheel<TickDigestWriter::Wheel> wheels;
  wheels[Side::left] = {l.velocity_rad_s, l.counts};
  wheels[Side::right] = {r.velocity_rad_s, r.counts};
  digest_.add(tick, stamp_ns, wheels, pose);
  trace_.row({static_cast<double>(tick), core::to_s(stamp_ns), last_requested_v_[Side::left],
              l.applied_voltage_v, static_cast<double>(l.counts), l.true_velocity_rad_s,
              l.true_position_rad, last_requested_v_[Side::right], r.applied_voltage_v,
              static_cast<double>(r.counts), r.true_velocity_rad_s, r.true_position_rad, pose.x_m,
              pose.y_m, pose.phi_rad});
  if (tick > 0 && stamp_ns % 1'000'000'000 == 0) log::info("t=%.1f s", core::to_s(stamp_ns));
}

void PlantNode::drain_commands(Clock::time_point now) {
  msg::WheelCommand command;
  for (Side side : core::kSides) {
    while (command_readers_[side].take(command)) {
      if (lose_answer_[side] && command.state_seq() == plant_.tick()) {
        lose_answer_[side] = false;
        continue;
      }
      latency_.command_received(side, command.state_seq(), now);
      barrier_.offer(side, command.state_seq(), command.voltage_v());
      hold_.offer(side, command.header().stamp_ns(), command.voltage_v());
    }
  }
}

void PlantNode::step(const core::PerWheel<double>& requested_v) {
  last_requested_v_ = requested_v;
  plant_.step(requested_v);
}

void PlantNode::finish() {
  // The last ticks must reach every reader before this process, which alone
  // could retransmit them, goes away.
  bool delivered = digest_.finish(kFinalDeliveryTimeout);
  delivered = truth_writer_.wait_for_acknowledgments(kFinalDeliveryTimeout) && delivered;
  for (Side side : core::kSides) {
    delivered = state_writers_[side].wait_for_acknowledgments(kFinalDeliveryTimeout) && delivered;
  }
  if (!delivered) log::warn("some readers did not acknowledge the last ticks");
  log::info("finished at t=%.2f s", core::to_s(plant_.stamp_ns()));
}

std::vector<std::string> PlantNode::report() const {
  std::vector<std::string> lines;
  const std::string latency = latency_.summary();
  if (!latency.empty()) lines.push_back(latency);
  if (lockstep_ && resends_ > 0) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "lockstep: %llu re-sends of a tick left unanswered for %.0f ms (%.0f ms at "
                  "tick 0): lost samples, or a controller starting",
                  static_cast<unsigned long long>(resends_),
                  1e-6 * static_cast<double>(kResendAfterNs),
                  1e-6 * static_cast<double>(kFirstResendAfterNs));
    lines.push_back(text);
  }
  if (lockstep_ && tick_interval_.count() > 0) {
    char text[160];
    std::snprintf(text, sizeof text, "lockstep tick: n=%llu median %.0f us, p99 %.0f us",
                  static_cast<unsigned long long>(tick_interval_.count()),
                  1e-3 * static_cast<double>(tick_interval_.quantile_ns(0.5)),
                  1e-3 * static_cast<double>(tick_interval_.quantile_ns(0.99)));
    lines.push_back(text);
  }
  if (!lockstep_ && clock_.ticks() > 0) {
    const core::LatencyHistogram& wake = clock_.wake_latency();
    char text[256];
    std::snprintf(text, sizeof text,
                  "realtime clock: %llu ticks, wake-up latency median %.0f us, p99 %.0f us, "
                  "max %.0f us; %llu overruns, %llu ticks skipped",
                  static_cast<unsigned long long>(clock_.ticks()),
                  1e-3 * static_cast<double>(wake.quantile_ns(0.5)),
                  1e-3 * static_cast<double>(wake.quantile_ns(0.99)),
                  1e-3 * static_cast<double>(wake.max_ns()),
                  static_cast<unsigned long long>(clock_.overruns()),
                  static_cast<unsigned long long>(clock_.skipped()));
    lines.push_back(text);
  }
  return lines;
}

std::string PlantNode::recorded_text() const {
  return recorded_through_ ? "tick " + std::to_string(*recorded_through_) : "no tick";
}

std::string PlantNode::missing_wheels() const {
  std::string names;
  for (Side side : barrier_.missing()) {
    if (!names.empty()) names += " and ";
    names += core::name(side);
  }
  return names;
}

}  // namespace ddsbot::plant
