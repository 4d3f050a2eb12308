#include "plant_node.hpp"

#include <cmath>
#include <thread>

#include "config/config_loader.hpp"
#include "ddsbot_common/convert.hpp"
#include "ddsbot_common/log.hpp"
#include "ddsbot_common/params.hpp"
#include "ddsbot_common/service_main.hpp"
#include "ddsbot_common/service_roster.hpp"
#include "ddsbot_common/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::plant {

using core::Side;

namespace {
constexpr auto kSlowWheelNotice = std::chrono::milliseconds(500);
constexpr auto kFinalDeliveryTimeout = std::chrono::milliseconds(1000);

std::chrono::nanoseconds seconds(double s) { return std::chrono::nanoseconds(core::to_ns(s)); }
const char* const kTraceHeader =
    "tick,t_s,left_requested_v,left_applied_v,left_counts,left_true_rad_s,left_true_rad,"
    "right_requested_v,right_applied_v,right_counts,right_true_rad_s,right_true_rad,"
    "x_m,y_m,phi_rad";
}  // namespace

PlantNode::PlantNode(const config::Config& config, const std::string& name,
                     dds::Participant& participant, dds::ShutdownSignal& shutdown,
                     const PlantRunOptions& options)
    : config_(config),
      name_(name),
      shutdown_(shutdown),
      options_(options),
      plant_(params::plant(config)),
      truth_writer_(participant.make_writer<msg::Pose2DPubSubType>(topics::kGroundTruth,
                                                                   dds::Channel::stream)),
      status_reader_(participant.make_reader<msg::ServiceStatusPubSubType>(topics::kStatus,
                                                                           dds::Channel::status)),
      status_(participant, name),
      waiter_(shutdown) {
  status_.report(msg::SERVICE_STARTING);
  for (Side side : core::kSides) {
    state_writers_[side] = participant.make_writer<msg::WheelStatePubSubType>(
        topics::wheel_state(side), dds::Channel::stream);
    command_readers_[side] = participant.make_reader<msg::WheelCommandPubSubType>(
        topics::wheel_command(side), dds::Channel::stream);
    waiter_.attach(command_readers_[side].condition());
  }
  waiter_.attach(status_reader_.condition());
  if (!options_.trace_path.empty()) trace_ = CsvTrace(options_.trace_path, kTraceHeader);
}

int PlantNode::run() {
  status_.report(msg::SERVICE_READY);
  if (!wait_for_services()) {
    return shutdown_.requested() ? 0 : kExitRuntimeError;
  }
  status_.report(msg::SERVICE_RUNNING);
  const int code =
      config_.plant.clock == config::PlantClock::lockstep ? run_lockstep() : run_realtime();
  const std::string latency = latency_.summary();
  if (!latency.empty()) log::info("%s", latency.c_str());
  return code;
}

bool PlantNode::wait_for_services() {
  std::vector<std::string> others = options_.wait_for;
  for (const std::string& service : active_services(config_)) {
    if (service != name_) others.push_back(service);
  }
  ServiceRoster roster(others);
  const auto deadline = Clock::now() + seconds(config_.plant.startup_timeout_s);
  log::Throttle progress(std::chrono::seconds(2));
  progress.allow();  // the first notice only after two seconds of waiting
  msg::ServiceStatus status;
  while (!roster.all_ready()) {
    const auto now = Clock::now();
    if (now >= deadline) {
      char why[256];
      std::snprintf(why, sizeof why, "startup: no READY within %.1f s from: %s",
                    config_.plant.startup_timeout_s, join(roster.missing()).c_str());
      fail(why);
      return false;
    }
    if (progress.allow()) log::info("waiting for READY from: %s", join(roster.missing()).c_str());
    const auto left = std::min<Clock::duration>(deadline - now, std::chrono::milliseconds(500));
    if (waiter_.wait(left) == dds::WaitResult::stop) return false;
    while (status_reader_.take(status)) roster.on_status(status);
    drain_commands();
  }
  // From here on statuses do not concern the plant: they must not wake the clock loop.
  waiter_.detach(status_reader_.condition());
  log::info("all %zu others ready; starting the %s clock", others.size(),
            config::to_string(config_.plant.clock));
  return true;
}

void PlantNode::publish_tick() {
  const std::uint64_t tick = plant_.tick();
  const std::int64_t stamp_ns = plant_.stamp_ns();
  const core::Pose2D& pose = plant_.true_pose();
  for (Side side : core::kSides) {
    msg::WheelState state = convert::to_msg(plant_.reading(side), tick, stamp_ns);
    state_writers_[side].write(state);
  }
  latency_.state_published(tick, Clock::now());
  msg::Pose2D truth = convert::to_msg(pose, 0.0, 0.0, tick, stamp_ns);
  truth_writer_.write(truth);

  const core::WheelReading& l = plant_.reading(Side::left);
  const core::WheelReading& r = plant_.reading(Side::right);
  trace_.row({static_cast<double>(tick), core::to_s(stamp_ns), last_requested_v_[Side::left],
              l.applied_voltage_v, static_cast<double>(l.counts), l.true_velocity_rad_s,
              l.true_position_rad, last_requested_v_[Side::right], r.applied_voltage_v,
              static_cast<double>(r.counts), r.true_velocity_rad_s, r.true_position_rad, pose.x_m,
              pose.y_m, pose.phi_rad});
  if (tick > 0 && stamp_ns % 1'000'000'000 == 0) {
    log::info("t=%.1f s", core::to_s(stamp_ns));
  }
}

void PlantNode::drain_commands() {
  msg::WheelCommand command;
  const auto now = Clock::now();
  for (Side side : core::kSides) {
    while (command_readers_[side].take(command)) {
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

bool PlantNode::finished() const {
  return options_.until_s && core::to_s(plant_.stamp_ns()) >= *options_.until_s - 1e-9;
}

int PlantNode::finish() {
  // The last ticks must reach every reader before this process, which alone
  // could retransmit them, goes away.
  bool delivered = truth_writer_.wait_for_acknowledgments(kFinalDeliveryTimeout);
  for (Side side : core::kSides) {
    delivered = state_writers_[side].wait_for_acknowledgments(kFinalDeliveryTimeout) && delivered;
  }
  if (!delivered) log::warn("some readers did not acknowledge the last ticks");
  status_.report(msg::SERVICE_FINISHED);
  log::info("finished at t=%.2f s", core::to_s(plant_.stamp_ns()));
  return 0;
}

int PlantNode::fail(const std::string& why) {
  log::error("%s", why.c_str());
  status_.report(msg::SERVICE_FAILED, why);
  return kExitRuntimeError;
}

std::string PlantNode::missing_wheels() const {
  std::string names;
  for (Side side : barrier_.missing()) {
    if (!names.empty()) names += " and ";
    names += core::name(side);
  }
  return names;
}

int PlantNode::run_lockstep() {
  const auto timeout = seconds(config_.plant.lockstep_timeout_s);
  for (;;) {
    barrier_.expect(plant_.tick());
    publish_tick();
    // The last tick is answered too, so that every service's output ends at
    // the same tick in every run.
    const auto waiting_since = Clock::now();
    const auto deadline = waiting_since + timeout;
    bool told = false;
    drain_commands();
    while (!barrier_.complete()) {
      if (!told && Clock::now() - waiting_since >= kSlowWheelNotice) {
        told = true;
        log::warn("lockstep: tick %llu waits for wheel %s; the robot does not move meanwhile",
                  static_cast<unsigned long long>(plant_.tick()), missing_wheels().c_str());
      }
      const auto now = Clock::now();
      const auto wake_at = told ? deadline : std::min(deadline, waiting_since + kSlowWheelNotice);
      const auto left = std::max<Clock::duration>(wake_at - now, Clock::duration::zero());
      if (now >= deadline) {
        char why[256];
        std::snprintf(why, sizeof why,
                      "lockstep: no command from wheel %s for tick %llu (t=%.2f s) within %.1f s",
                      missing_wheels().c_str(), static_cast<unsigned long long>(plant_.tick()),
                      core::to_s(plant_.stamp_ns()), config_.plant.lockstep_timeout_s);
        return fail(why);
      }
      if (waiter_.wait(left) == dds::WaitResult::stop) return 0;
      drain_commands();
    }
    if (finished()) break;
    step(barrier_.voltages());
    status_.heartbeat();
  }
  return finish();
}

int PlantNode::run_realtime() {
  const std::int64_t timeout_ns = seconds(config_.plant.command_timeout_s).count();
  const auto period = std::chrono::nanoseconds(plant_.period_ns());
  auto next_tick = Clock::now();
  log::Throttle stale_log;
  for (;;) {
    publish_tick();
    if (finished()) break;
    next_tick += period;
    while (Clock::now() < next_tick) {
      if (waiter_.wait(next_tick - Clock::now()) == dds::WaitResult::stop) return 0;
      drain_commands();
    }
    drain_commands();
    // The commands that answer the state just published are fresh; anything
    // older than the timeout is replaced by 0 V.
    core::PerWheel<double> voltages;
    for (Side side : core::kSides) {
      voltages[side] = hold_.voltage_at(side, plant_.stamp_ns(), timeout_ns);
      if (!hold_.fresh(side, plant_.stamp_ns(), timeout_ns) && plant_.tick() > 0 &&
          stale_log.allow()) {
        log::warn("no fresh command from wheel %s at t=%.2f s: applying 0 V", core::name(side),
                  core::to_s(plant_.stamp_ns()));
      }
    }
    step(voltages);
    status_.heartbeat();
  }
  return finish();
}

}  // namespace ddsbot::plant
