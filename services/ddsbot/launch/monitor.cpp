#include "launch/monitor.hpp"

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>

#include "ddsbot_node/convert.hpp"
#include "ddsbot_node/topics.hpp"
#include "ddsbot_core/stamp.hpp"

namespace ddsbot::launcher {

namespace {

std::string clock_of(const config::Config& config) {
  for (const config::ServiceSpec& spec : config.services) {
    if (spec.clock && config::runs_in_mode(spec, config.mode)) return spec.name;
  }
  return "";
}

}  // namespace

using core::Side;

Monitor::Monitor(dds::Participant& participant, dds::ShutdownSignal& shutdown,
                 const config::Config& config, const std::string& name)
    : status_reader_(participant.make_reader<msg::ServiceStatusPubSubType>(topics::kStatus,
                                                                           dds::Channel::status)),
      tick_reader_(participant.make_reader<msg::TickDigestBatchPubSubType>(topics::kTickDigest,
                                                                           dds::Channel::stream)),
      odometry_reader_(participant.make_reader<msg::OdometryEstimatePubSubType>(
          topics::kMonitorOdometry, dds::Channel::stream)),
      truth_reader_(config.mode == config::Mode::hardware
                        ? participant.make_reader<msg::Pose2DPubSubType>(topics::kGroundTruth,
                                                                         dds::Channel::stream)
                        : dds::Reader<msg::Pose2DPubSubType>()),
      health_reader_(participant.make_reader<msg::LinkHealthPubSubType>(topics::kLinkHealth,
                                                                        dds::Channel::stream)),
      resume_writer_(participant.make_writer<msg::OdometryEstimatePubSubType>(
          topics::kOdometryResume, dds::Channel::stream)),
      waiter_(shutdown),
      status_(participant, name),
      roster_(active_services(config)),
      clock_name_(clock_of(config)),
      summary_(config) {
  waiter_.attach(tick_reader_.condition());
  waiter_.attach(status_reader_.condition());
  waiter_.attach(odometry_reader_.condition());
  if (truth_reader_.entity() != nullptr) waiter_.attach(truth_reader_.condition());
  waiter_.attach(health_reader_.condition());
  awaits_odometry_ = runs_program(config, kOdometryProgram);
  ready_at_latest_ = started_ + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(config.run.startup_timeout_s));
  report_ready_once_heard();
  news_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  thread_ = std::thread([this] { loop(); });
}

// The plant starts its clock only after every READY, this launcher's too, so
// no tick escapes the summary. Nor may an estimate: odometry on another host
// can match its status writer here well before its estimates' writer, and a
// short lockstep run is over by then. So READY waits for that writer, and
// past the startup timeout goes anyway (the run then fails on what is
// missing, as it would have).
void Monitor::report_ready_once_heard() {
  if (reported_ready_) return;
  if (awaits_odometry_ && Clock::now() < ready_at_latest_) {
    eprosima::fastdds::dds::SubscriptionMatchedStatus matched;
    odometry_reader_.entity()->get_subscription_matched_status(matched);
    if (matched.current_count == 0) return;
  }
  status_.report(msg::SERVICE_READY);
  reported_ready_ = true;
}

Monitor::~Monitor() {
  thread_.join();
  if (news_fd_ >= 0) close(news_fd_);
}

void Monitor::loop() {
  constexpr auto kAwaitingMatch = std::chrono::milliseconds(5);
  constexpr auto kRunning = std::chrono::milliseconds(200);
  while (waiter_.wait(reported_ready_ ? kRunning : kAwaitingMatch) != dds::WaitResult::stop) {
    report_ready_once_heard();
    drain();
    // Repeated every second like every service's: a READY that a late-joining
    // plant missed is not lost for good.
    status_.heartbeat();
  }
  drain();
}

void Monitor::drain() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  msg::ServiceStatus status;
  bool news = false;
  while (status_reader_.take(status)) {
    roster_.on_status(status);
    if (status.state() == msg::SERVICE_FINISHED && status.service() == clock_name_ &&
        !snapshot_.clock_finished) {
      snapshot_.clock_finished = true;
      news = true;
    }
    if (status.state() == msg::SERVICE_FAILED) {
      // Once per failure, however often it is repeated.
      const std::string failure = status.service() + ": " + status.detail();
      auto& failures = snapshot_.failures;
      if (std::find(failures.begin(), failures.end(), failure) == failures.end()) {
        failures.push_back(failure);
        news = true;
      }
    }
  }
  if (news && news_fd_ >= 0) {
    const std::uint64_t one = 1;
    (void)!write(news_fd_, &one, sizeof one);
  }
  snapshot_.not_ready = roster_.missing_described();
  snapshot_.services_heard = roster_.heard();
  if (!snapshot_.ready_after_s && roster_.all_ready()) {
    snapshot_.ready_after_s = std::chrono::duration<double>(now - started_).count();
    summary_.set_ready_after_s(*snapshot_.ready_after_s);
  }
  drain_ticks(now);
  msg::OdometryEstimate estimate;
  while (odometry_reader_.take(estimate)) {
    summary_.on_odometry(estimate.header().seq(), convert::to_core(estimate));
    snapshot_.last_odometry_seq = estimate.header().seq();
    last_odometry_ = estimate;
  }
  msg::Pose2D pose;
  while (truth_reader_.take(pose)) {
    summary_.on_ground_truth(pose.header().seq(), convert::to_core(pose));
  }
  msg::LinkHealth health;
  while (health_reader_.take(health)) {
    LinkReport link;
    link.port = health.port();
    link.linked = health.linked();
    link.state = health.state();
    link.frames_received = health.frames_received();
    link.frames_lost = health.frames_lost();
    link.deadlines_missed = health.deadlines_missed();
    link.crc_errors = health.crc_errors();
    link.framing_errors = health.framing_errors();
    link.version_errors = health.version_errors();
    link.reconnects = health.reconnects();
    link.outage_s = health.outage_s();
    link.longest_outage_s = health.longest_outage_s();
    link.board_resets = health.board_resets();
    link.decoder_errors = health.decoder_errors();
    link.watchdog_trips = health.watchdog_trips();
    link.firmware_frame_errors = health.firmware_frame_errors();
    link.driver_fault_samples = health.driver_fault_samples();
    link.commands_sent = health.commands_sent();
    link.commands_incomplete = health.commands_incomplete();
    link.round_trip_p50_us = health.round_trip_p50_us();
    link.round_trip_p99_us = health.round_trip_p99_us();
    link.graph_p50_us = health.graph_p50_us();
    link.graph_p99_us = health.graph_p99_us();
    summary_.set_link(link);
  }
  summary_.set_timing(snapshot_.sim_s, snapshot_.wall_s);
  changed_.notify_all();
}

void Monitor::drain_ticks(Clock::time_point now) {
  msg::TickDigestBatch batch;
  while (tick_reader_.take(batch)) {
    for (const msg::TickDigest& tick : batch.ticks()) on_tick(tick);
  }
  // Tick 1 exists only once the plant heard both controllers: the graph is matched.
  const std::optional<std::uint64_t>& newest = snapshot_.last_state_seq;
  if (!snapshot_.first_step_after_s && newest && *newest >= 1) {
    snapshot_.first_step_after_s = std::chrono::duration<double>(now - started_).count();
    summary_.set_first_step_after_s(*snapshot_.first_step_after_s);
  }
}

void Monitor::on_tick(const msg::TickDigest& tick) {
  const std::uint64_t seq = tick.seq();
  // A replay (history sent again after rediscovery) must not count twice.
  std::optional<std::uint64_t>& newest = snapshot_.last_state_seq;
  if (newest && seq <= *newest) return;
  // Wall time by the clock's own write stamps: the same whether this monitor
  // took the ticks at once or a batch later.
  if (!first_written_ns_) first_written_ns_ = tick.written_ns();
  last_written_ns_ = std::max(last_written_ns_, tick.written_ns());
  summary_.on_wheel_state(Side::left, tick.stamp_ns(), tick.left_velocity_rad_s());
  summary_.on_wheel_state(Side::right, tick.stamp_ns(), tick.right_velocity_rad_s());
  if (tick.has_truth()) {
    summary_.on_ground_truth(seq, core::Pose2D{tick.x_m(), tick.y_m(), tick.phi_rad()});
  }
  // The summary's means are only right if every tick arrived.
  const std::uint64_t expected = newest ? *newest + 1 : 0;
  if (seq > expected) snapshot_.missed_states += seq - expected;
  newest = seq;
  snapshot_.sim_s = std::max(snapshot_.sim_s, core::to_s(tick.stamp_ns()));
  snapshot_.wall_s = core::to_s(last_written_ns_ - *first_written_ns_);
}

bool Monitor::offer_resume() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!last_odometry_) return false;
  return resume_writer_.write(*last_odometry_);
}

MonitorSnapshot Monitor::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return snapshot_;
}

bool Monitor::wait_for_tick(std::uint64_t seq, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] {
    // A graph without an odometry service has no odometry to wait for.
    const bool odometry_done = !snapshot_.last_odometry_seq || *snapshot_.last_odometry_seq >= seq;
    return snapshot_.last_state_seq && *snapshot_.last_state_seq >= seq && odometry_done;
  });
}

}  // namespace ddsbot::launcher
