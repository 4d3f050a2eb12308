// SPDX-License-Identifier: GPL-3.0-or-later
#include "uno_simulation.hpp"

#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "ddsbot_node/log.hpp"
#include "ddsbot_core/stamp.hpp"

extern "C" {
#include "sim_cycle_timers.h"
}

namespace ddsbot::simavr {

using core::Side;

namespace {

constexpr std::uint64_t kCyclesPerMs = AvrBoard::kHz / 1000;

// This thread's CPU time, s.
double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// The quadrature levels of a count: (A, B) = 00, 10, 11, 01 going up.
void levels_of(std::int64_t counts, bool& a, bool& b) {
  const auto phase = static_cast<int>(((counts % 4) + 4) % 4);
  a = phase == 1 || phase == 2;
  b = phase == 2 || phase == 3;
}

core::RobotParams stepped(core::RobotParams robot, double step_s) {
  robot.sample_period_s = step_s;  // the plant model, stepped finely
  return robot;
}

core::SimulationParams motors_only(core::SimulationParams simulation) {
  simulation.ground_truth_substeps = 1;  // the steps are short already
  simulation.noise.enabled = false;      // the real encoders' noise is the quantization
  simulation.command_delay_s = 0.0;      // the real link delays commands by itself
  return simulation;
}

}  // namespace

UnoSimulation::UnoSimulation(const SimulationOptions& options, CsvTrace trace,
                             eprosima::fastdds::dds::GuardCondition& wake)
    : options_(options),
      step_cycles_(
          static_cast<std::uint64_t>(std::llround(options.simavr.motor_step_s * AvrBoard::kHz))),
      board_(options.elf),
      bridge_(board_.avr(), options.port),
      plant_(stepped(options.robot, static_cast<double>(step_cycles_) / AvrBoard::kHz),
             motors_only(options.simulation)),
      trace_(std::move(trace)),
      wake_(wake),
      poses_(kPoseHistory),
      mapper_(options.robot.sample_period_ns()) {
  for (int wheel = 0; wheel < 2; ++wheel) {
    for (EdgeEvent& event : edges_[wheel]) event = EdgeEvent{this, wheel, 0};
  }
  bridge_.on_avr_byte = [this](std::uint8_t byte) { on_avr_byte(byte); };
  bridge_.on_host_byte = [this](std::uint8_t byte) { on_host_byte(byte); };
  std::string error;
  if (!bridge_.connect(error)) throw std::runtime_error(error);
  for (const config::Fault& fault : options_.simavr.faults) {
    const auto due = static_cast<std::uint64_t>(fault.at_s * AvrBoard::kHz);
    fault_events_.push_back(std::make_unique<FaultEvent>(FaultEvent{this, fault, false, due}));
  }
  arm_timers();
  truth_ready_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (truth_ready_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
  relay_ = std::thread([this] { relay(); });
  thread_ = std::thread([this] { run(); });
}

UnoSimulation::~UnoSimulation() {
  stop();
  if (truth_ready_ >= 0) ::close(truth_ready_);
}

void UnoSimulation::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  if (relay_.joinable()) relay_.join();
}

void UnoSimulation::arm_timers() {
  // All relative to now; avr_reset() deletes every cycle timer, so a reset
  // arms them again: every fault event still to come, a fault's end
  // included, at its own cycle. The cycle count runs on across resets, so a
  // reset during an unplug or a drop leaves its end where it was.
  avr_t* avr = board_.avr();
  avr_cycle_timer_register(avr, step_cycles_, on_motor_step, this);
  avr_cycle_timer_register(avr, kCyclesPerMs, on_trace, this);
  for (auto& event : fault_events_) arm(*event);
}

void UnoSimulation::arm(FaultEvent& event) {
  if (event.done) return;
  const std::uint64_t now = board_.cycle();
  avr_cycle_timer_register(board_.avr(), event.due_cycle > now ? event.due_cycle - now : 1,
                           on_fault, &event);
}

avr_cycle_count_t UnoSimulation::on_motor_step(avr_t*, avr_cycle_count_t when, void* param) {
  auto* self = static_cast<UnoSimulation*>(param);
  self->step_motors(when);
  return when + self->step_cycles_;
}

void UnoSimulation::step_motors(avr_cycle_count_t when) {
  // The wheels move over [when, when + step) at the duty the pins apply now.
  const double battery_v = options_.robot.pwm.battery_v;
  core::PerWheel<double> volts;
  for (Side side : core::kSides) {
    const int wheel = side == Side::left ? 0 : 1;
    const bool mirrored = wheel == 1 && options_.simavr.mirrored_right;
    const double pin_v = battery_v * board_.duty(wheel) / 255.0;
    volts[side] = mirrored ? -pin_v : pin_v;
  }
  const std::int64_t start_ns = plant_.stamp_ns();
  plant_.step(volts);
  for (Side side : core::kSides) {
    const int wheel = side == Side::left ? 0 : 1;
    const core::WheelReading& r = plant_.reading(side);
    const std::int64_t was = robot_counts_[side];
    if (r.counts == was) continue;
    robot_counts_[side] = r.counts;
    const bool mirrored = wheel == 1 && options_.simavr.mirrored_right;
    const std::int64_t steps = r.counts > was ? r.counts - was : was - r.counts;
    const std::int64_t direction = r.counts > was ? 1 : -1;
    const double last_s = core::to_s(r.last_edge_stamp_ns - start_ns);
    if (steps > 1) ++edges_late_;
    for (std::int64_t i = 1; i <= steps; ++i) {
      // The plant times the last edge exactly; more than one edge in a step
      // (a wheel faster than one count, 2*pi/3200 rad, per step) is rare and
      // is spread evenly before it.
      const double at_s = last_s * static_cast<double>(i) / static_cast<double>(steps);
      const auto at = when + static_cast<avr_cycle_count_t>(std::llround(at_s * AvrBoard::kHz));
      const std::int64_t robot_counts = was + direction * i;
      schedule_edge(wheel, mirrored ? -robot_counts : robot_counts, at);
    }
  }
  poses_[pose_next_] = PoseAt{when + step_cycles_, plant_.true_pose()};
  pose_next_ = (pose_next_ + 1) % kPoseHistory;
}

void UnoSimulation::schedule_edge(int wheel, std::int64_t pin_counts, avr_cycle_count_t at) {
  // One slot per pending edge: a timer is known by its (callback, param) pair.
  EdgeEvent& event = edges_[wheel][next_edge_[wheel]];
  next_edge_[wheel] = (next_edge_[wheel] + 1) % kEdgeSlots;
  event.pin_counts = pin_counts;
  const std::uint64_t now = board_.cycle();
  avr_cycle_timer_register(board_.avr(), at > now ? at - now : 1, on_edge, &event);
}

avr_cycle_count_t UnoSimulation::on_edge(avr_t*, avr_cycle_count_t, void* param) {
  auto* event = static_cast<EdgeEvent*>(param);
  bool a = false;
  bool b = false;
  levels_of(event->pin_counts, a, b);
  event->sim->board_.drive_encoder(event->wheel, a, b);
  return 0;
}

avr_cycle_count_t UnoSimulation::on_trace(avr_t*, avr_cycle_count_t when, void* param) {
  auto* self = static_cast<UnoSimulation*>(param);
  const bool mirrored = self->options_.simavr.mirrored_right;
  const int right_pwm = self->board_.duty(1);
  self->trace_.row({static_cast<double>(self->board_.since_boot()) / AvrBoard::kHz,
                    static_cast<double>(self->board_.duty(0)),
                    static_cast<double>(mirrored ? -right_pwm : right_pwm),
                    static_cast<double>(self->robot_counts_[Side::left]),
                    static_cast<double>(self->robot_counts_[Side::right]),
                    self->plant_.reading(Side::left).true_velocity_rad_s,
                    self->plant_.reading(Side::right).true_velocity_rad_s,
                    (self->last_flags_ & protocol::kFlagWatchdog) != 0 ? 1.0 : 0.0,
                    static_cast<double>(self->last_command_seq_),
                    static_cast<double>(when) / AvrBoard::kHz});
  return when + kCyclesPerMs;
}

avr_cycle_count_t UnoSimulation::on_fault(avr_t*, avr_cycle_count_t, void* param) {
  auto* event = static_cast<FaultEvent*>(param);
  event->done = true;
  event->sim->apply_fault(event->fault, event->ending);
  return 0;
}

void UnoSimulation::apply_fault(const config::Fault& fault, bool ending) {
  const double t_s = static_cast<double>(board_.cycle()) / AvrBoard::kHz;
  const auto end_later = [&] {
    const std::uint64_t due =
        board_.cycle() + static_cast<std::uint64_t>(fault.duration_s * AvrBoard::kHz);
    fault_events_.push_back(std::make_unique<FaultEvent>(FaultEvent{this, fault, true, due}));
    arm(*fault_events_.back());
  };
  switch (fault.kind) {
    case config::FaultKind::unplug:
      if (!ending) {
        log::info("fault at %.3f s: unplugged for %.2f s", t_s, fault.duration_s);
        ++unplugs_;
        bridge_.disconnect();
        end_later();
      } else {
        std::string error;
        if (!bridge_.connect(error)) log::error("cannot plug in again: %s", error.c_str());
        log::info("fault at %.3f s: plugged in again", t_s);
      }
      break;
    case config::FaultKind::reset:
      log::info("fault at %.3f s: board reset", t_s);
      reset_pending_ = true;
      break;
    case config::FaultKind::garbage: {
      log::info("fault at %.3f s: %d random bytes towards the host", t_s, fault.bytes);
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(fault.bytes));
      std::uniform_int_distribution<int> byte(0, 255);
      for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(byte(random_));
      garbage_bytes_ += bytes.size();
      bridge_.inject(bytes);
      break;
    }
    case config::FaultKind::driver:
      log::info("fault at %.3f s: %s", t_s,
                ending ? "the motor driver recovers" : "the motor driver faults (nSF low)");
      board_.set_driver_fault(!ending);
      if (!ending) end_later();
      break;
    case config::FaultKind::drop:
      log::info("fault at %.3f s: %s one byte in three", t_s,
                ending ? "no longer dropping" : "dropping");
      bridge_.drop_every(ending ? 0 : 3);
      if (!ending) end_later();
      break;
  }
}

void UnoSimulation::reset_board() {
  ++resets_;
  board_.reset();
  arm_timers();
}

void UnoSimulation::on_avr_byte(std::uint8_t byte) {
  if (avr_decoder_.feed(byte) != protocol::Decoded::frame) return;
  if (avr_decoder_.type() == protocol::kHello) {
    mapper_.board_reset();
    return;
  }
  if (avr_decoder_.type() != protocol::kTelemetry) return;
  protocol::Telemetry t{};
  avr_decoder_.payload(t);
  last_flags_ = t.flags;
  // The true pose at the sample's time: micros() counts from the last reset.
  const std::uint64_t cycle =
      board_.boot_cycle() + std::uint64_t{t.time_us} * (AvrBoard::kHz / 1'000'000);
  const gateway::RunSample run = mapper_.map(t.seq, t.time_us);
  // No lock and no DDS call on this real-time thread: the sample goes into a
  // lock-free ring, and an eventfd wakes the relay thread, which wakes the node.
  truth_.push(TruthSample{run.seq, run.stamp_ns, pose_at(cycle)});
  const std::uint64_t one = 1;
  if (::write(truth_ready_, &one, sizeof one) < 0) {
    // Only EAGAIN (the counter is saturated): the relay has a wake-up pending anyway.
  }
}

void UnoSimulation::on_host_byte(std::uint8_t byte) {
  if (host_decoder_.feed(byte) != protocol::Decoded::frame) return;
  if (host_decoder_.type() != protocol::kCommand) return;
  protocol::Command command{};
  host_decoder_.payload(command);
  last_command_seq_ = command.seq;
}

core::Pose2D UnoSimulation::pose_at(std::uint64_t cycle) const {
  // The newest pose at or before `cycle`, from the step history.
  for (std::size_t i = 1; i <= kPoseHistory; ++i) {
    const PoseAt& at = poses_[(pose_next_ + kPoseHistory - i) % kPoseHistory];
    if (at.cycle != 0 && at.cycle <= cycle) return at.pose;
  }
  return plant_.true_pose();
}

std::vector<TruthSample> UnoSimulation::take_truth() {
  std::vector<TruthSample> out;
  while (const std::optional<TruthSample> sample = truth_.pop()) out.push_back(*sample);
  return out;
}

void UnoSimulation::relay() {
  // Normal priority: it may wait for the DDS side as long as it takes.
  pollfd pfd{truth_ready_, POLLIN, 0};
  while (!stop_.load()) {
    if (::poll(&pfd, 1, 100) <= 0) continue;
    std::uint64_t count = 0;
    if (::read(truth_ready_, &count, sizeof count) > 0) wake_.set_trigger_value(true);
  }
}

void UnoSimulation::run() {
  using Clock = std::chrono::steady_clock;
  raise_priority();
  auto wall_start = Clock::now();
  const std::uint64_t cycle_start = board_.cycle();
  running_.store(true);
  wake_.set_trigger_value(true);
  auto window_start = wall_start;
  double window_cpu_start_s = thread_cpu_s();
  int window_ms = 0;
  while (!stop_.load()) {
    const std::uint64_t target = board_.cycle() + kCyclesPerMs;
    if (!board_.run_until(target)) arm_timers();  // it crashed and was reset
    if (reset_pending_) {
      reset_pending_ = false;
      reset_board();
    }
    bridge_.poll();
    // Paced to the wall clock: the firmware's real-time behaviour is the point.
    auto due = wall_start + std::chrono::nanoseconds((board_.cycle() - cycle_start) * 1000 /
                                                     (AvrBoard::kHz / 1'000'000));
    const auto now = Clock::now();
    const auto lag = now - due;
    lag_.record(std::max<std::int64_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(lag).count()));
    if (lag > kMaxLag) {
      // Behind (this process was not scheduled): the board pauses, it never
      // sprints. Catching up would run firmware time ahead of the host's
      // replies, as no real board's is, and turn a busy machine's delay into
      // commands that come too late for the firmware.
      wall_start += lag;
      due = now;
      ++pauses_;
      paused_ += lag;
    }
    if (++window_ms == 100) {
      // How much of a core it takes, over 100 simulated milliseconds: its
      // own CPU time, so that time it was set aside for others (a busy
      // machine) does not count as its need.
      const double cpu_s = thread_cpu_s();
      const double busy = (cpu_s - window_cpu_start_s) /
                          std::max(1e-9, std::chrono::duration<double>(now - window_start).count());
      window_cpu_start_s = cpu_s;
      busiest_ = std::max(busiest_, busy);
      lower_priority_if_too_busy(busy);
      window_start = now;
      window_ms = 0;
    }
    bridge_.wait_until(due);
    bridge_.poll();  // what the host wrote while we waited
  }
  running_.store(false);
}

void UnoSimulation::raise_priority() {
  // The simulated Uno stands for hardware, which no other process can delay.
  // On two cores the graph's processes all wake at each sample, just as the
  // telemetry leaves; at normal priority the simulation then falls behind and
  // sprints to catch up, and simulated time races past the host's reply, so
  // the sample -> command delay it reports is the host's plus the lag. It sleeps
  // most of each millisecond, so a real-time priority starves nobody.
  sched_param param{};
  param.sched_priority = 10;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (rc != 0) {
    log::warn(
        "cannot give the simulation thread a real-time priority (%s; needs root or "
        "CAP_SYS_NICE): a loaded machine will delay the simulated Uno",
        std::strerror(rc));
  }
  real_time_ = rc == 0;
}

void UnoSimulation::lower_priority_if_too_busy(double busy) {
  // Near a whole core even at real-time priority, it cannot keep up on this
  // machine (other simulated boards, a slow core), and at that priority it
  // would take the core from the graph: three of them on two cores starved
  // their graphs to a tenth of the step's speed. Keeping up, it is busy
  // about a fifth of each millisecond.
  constexpr double kGiveUp = 0.9;
  if (!real_time_ || busy < kGiveUp) return;
  sched_param param{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
  real_time_ = false;
  log::warn(
      "the simulated Uno needs %.0f %% of a core at real-time priority: this machine cannot "
      "run it in real time; back to normal priority (its timings are now the machine's, not "
      "the firmware's)",
      100.0 * busy);
}

std::vector<std::string> UnoSimulation::report() const {
  // After stop(): the simulation thread, which alone writes these, has ended.
  const core::LatencyHistogram& busy = board_.busy_cycles();
  const double period_cycles = options_.robot.sample_period_s * AvrBoard::kHz;
  char text[400];
  std::snprintf(text, sizeof text,
                "firmware per sample: median %lld cycles, p99 %lld, max %lld (%.1f %% of the "
                "%.0f-cycle period at most), over %llu samples",
                static_cast<long long>(busy.quantile_ns(0.5)),
                static_cast<long long>(busy.quantile_ns(0.99)),
                static_cast<long long>(busy.max_ns()),
                100.0 * static_cast<double>(busy.max_ns()) / period_cycles, period_cycles,
                static_cast<unsigned long long>(busy.count()));
  std::vector<std::string> lines{text};
  std::snprintf(
      text, sizeof text,
      "simulated Uno: %llu resets (%llu crashes), %llu unplugs, %llu garbage bytes, "
      "%llu bytes dropped; %llu steps with more than one edge; behind the wall clock: "
      "median %.0f us, p99 %.0f us, max %.0f us (%llu pauses, %.1f ms in all); up to %.0f %% "
      "of a core",
      static_cast<unsigned long long>(resets_), static_cast<unsigned long long>(board_.crashes()),
      static_cast<unsigned long long>(unplugs_), static_cast<unsigned long long>(garbage_bytes_),
      static_cast<unsigned long long>(bridge_.dropped()),
      static_cast<unsigned long long>(edges_late_),
      1e-3 * static_cast<double>(lag_.quantile_ns(0.5)),
      1e-3 * static_cast<double>(lag_.quantile_ns(0.99)), 1e-3 * static_cast<double>(lag_.max_ns()),
      static_cast<unsigned long long>(pauses_),
      1e3 * std::chrono::duration<double>(paused_).count(), 100.0 * busiest_);
  lines.push_back(text);
  return lines;
}

}  // namespace ddsbot::simavr
