#include "ddsbot_node/lifecycle.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "ddsbot_core/progress_timeout.hpp"
#include "ddsbot_core/stamp.hpp"
#include "ddsbot_node/clock.hpp"
#include "ddsbot_node/service_roster.hpp"
#include "ddsbot_node/topics.hpp"
#include "msg/StatusPubSubTypes.h"

namespace ddsbot {

namespace {
// A service's last samples (odometry's last estimates, a controller's last
// command) may have been lost once under load and wait for a re-send, which
// only this process can make: it waits for them to be acknowledged before it
// goes. A heartbeat comes every 20 ms (dds/src/qos.cpp), so this allows
// many rounds, and stays well inside the launcher's stop grace with the
// recorder's linger.
constexpr auto kFinalDelivery = std::chrono::milliseconds(300);
}  // namespace

Lifecycle::Lifecycle(const config::Config& config, dds::Participant& participant,
                     dds::ShutdownSignal& shutdown, dds::Waiter& waiter, Reactor& reactor,
                     StatusReporter& status, const NodeIo& io, std::vector<std::string> wait_for)
    : config_(config),
      participant_(participant),
      shutdown_(shutdown),
      waiter_(waiter),
      reactor_(reactor),
      status_(status),
      io_(io),
      wait_for_(std::move(wait_for)) {}

Lifecycle::Wait Lifecycle::wait_until(std::optional<Clock::time_point> deadline) {
  const Clock::time_point next_due = reactor_.exclusive([&] {
    Clock::time_point due = status_.next_due();
    for (const SampleBatcher* batcher : io_.batchers()) {
      if (batcher != nullptr) due = std::min(due, batcher->due().value_or(Clock::time_point::max()));
    }
    return due;
  });
  const Clock::time_point wake = std::min(next_due, deadline.value_or(Clock::time_point::max()));
  const auto left = std::max<Clock::duration>(wake - Clock::now(), Clock::duration::zero());
  const dds::WaitResult result = waiter_.wait(left);
  // Before this thread reacts: what arrives from now on triggers it again.
  reactor_.missed().set_trigger_value(false);
  reactor_.exclusive([&] {
    status_.heartbeat();
    for (SampleBatcher* batcher : io_.batchers()) {
      if (batcher != nullptr) batcher->flush_if_due();
    }
  });
  if (result == dds::WaitResult::stop) return Wait::stopped;
  return participant_.conflict() ? Wait::conflict : Wait::ok;
}

Lifecycle::Wait Lifecycle::rest_until(Clock::time_point until) {
  const auto left = until - Clock::now();
  if (left <= Clock::duration::zero()) return Wait::ok;
  // Samples trigger missed() (the reactor is not armed for a batched node):
  // they wait; the node's own conditions and a signal do not.
  waiter_.detach(reactor_.missed());
  const dds::WaitResult result = waiter_.wait(left);
  waiter_.attach(reactor_.missed());
  return result == dds::WaitResult::stop ? Wait::stopped : Wait::ok;
}

Lifecycle::Wait Lifecycle::until_ready(Node& node, std::string& failure) {
  const double limit_s = io_.context().ready_timeout_s;
  core::ProgressTimeout timeout(core::to_ns(limit_s > 0.0 ? limit_s : 3600.0),
                                core::kTimeoutSliceNs);
  timeout.progress(to_ns(Clock::now()));
  log::Throttle progress(std::chrono::seconds(5));
  progress.allow();  // the first notice only after five seconds of waiting
  for (;;) {
    const bool node_ready = node.ready();
    const std::vector<std::string> unmatched = io_.unmatched();
    if (node_ready && unmatched.empty()) break;
    // Why it is not ready yet, say: in the status, and now and then in the log.
    if (unmatched.empty()) {
      report_detail(node);
    } else {
      report_detail("waiting for a writer of " + join(unmatched));
    }
    timeout.observe(to_ns(Clock::now()));
    if (limit_s > 0.0 && timeout.expired()) {
      char why[512];
      std::snprintf(why, sizeof why, "not ready within %.1f s (--ready-timeout): %s", limit_s,
                    detail_.c_str());
      failure = why;
      return Wait::ok;
    }
    if (progress.allow()) log::info("not ready yet: %s", detail_.c_str());
    const auto check = Clock::time_point(std::chrono::nanoseconds(timeout.next_check_ns()));
    const Wait wait = wait_until(std::min(node.deadline().value_or(check), check));
    if (wait != Wait::ok) return wait;
  }
  const std::string wiring = "reads " + (io_.reads().empty() ? "nothing" : join(io_.reads())) +
                             "; writes " + (io_.writes().empty() ? "nothing" : join(io_.writes()));
  status_.report(msg::SERVICE_READY, wiring);
  log::info("ready: %s", wiring.c_str());
  return Wait::ok;
}

Lifecycle::Wait Lifecycle::wait_for_graph(std::string& failure) {
  std::vector<std::string> others = wait_for_;
  for (const std::string& service : active_services(config_)) {
    if (service != io_.context().name) others.push_back(service);
  }
  ServiceRoster roster(others);
  auto reader =
      participant_.make_reader<msg::ServiceStatusPubSubType>(topics::kStatus, dds::Channel::status);
  waiter_.attach(reader.condition());
  core::ProgressTimeout timeout(core::to_ns(config_.run.startup_timeout_s), core::kTimeoutSliceNs);
  timeout.progress(to_ns(Clock::now()));
  log::Throttle progress(std::chrono::seconds(2));
  progress.allow();  // the first notice only after two seconds of waiting
  Wait wait = Wait::ok;
  msg::ServiceStatus status;
  for (;;) {
    while (reader.take(status)) roster.on_status(status);
    if (roster.all_ready()) break;
    timeout.observe(to_ns(Clock::now()));
    if (timeout.expired()) {
      char why[512];
      std::snprintf(why, sizeof why, "startup: no READY within %.1f s from: %s",
                    config_.run.startup_timeout_s, join(roster.missing()).c_str());
      failure = why;
      break;
    }
    if (progress.allow()) log::info("waiting for READY from: %s", join(roster.missing()).c_str());
    const auto check = Clock::time_point(std::chrono::nanoseconds(timeout.next_check_ns()));
    wait = wait_until(check);
    if (wait != Wait::ok) break;
  }
  // Statuses do not concern the clock from here on: they must not wake it.
  waiter_.detach(reader.condition());
  participant_.remove(reader);
  if (wait == Wait::ok && failure.empty()) log::info("all %zu others ready", others.size());
  return wait;
}

Verdict Lifecycle::step(Node& node) {
  const Verdict verdict = node.react(Clock::now());
  report_progress(node);
  // A reaction in the receive thread may have brought the node's deadline
  // forward (a timeout that a sample started): this thread, asleep until the
  // old one, must look again.
  const std::optional<Clock::time_point> deadline = node.deadline();
  if (deadline && (!sleeping_until_ || *deadline < *sleeping_until_)) {
    reactor_.missed().set_trigger_value(true);
  }
  return verdict;
}

void Lifecycle::report_progress(const Node& node) {
  if (!running_ && io_.active()) {
    running_ = true;
    status_.report(msg::SERVICE_RUNNING);
  }
  report_detail(node);
}

int Lifecycle::run(Node& node) {
  std::string not_ready;
  Wait wait = until_ready(node, not_ready);
  if (wait == Wait::ok && !not_ready.empty()) {
    node.shutdown();
    return fail(not_ready);
  }
  std::string failure;
  if (wait == Wait::ok && io_.context().clock) wait = wait_for_graph(failure);
  Verdict verdict = failure.empty() ? Verdict::carry_on() : Verdict::failed(failure);
  if (wait == Wait::ok && failure.empty()) {
    verdict = node.start(Clock::now());
    report_progress(node);
  }
  const Reactor::Step step_here = [this, &node] { return step(node); };
  // However this ends, even by an exception, the receive thread must stop
  // calling into the node before it is destroyed.
  ReactorArmed armed(reactor_, node.wake() == Node::Wake::on_arrival ? step_here : nullptr);
  // Samples may run the node in the receive thread now; this one reacts to
  // deadlines, the node's own conditions and what the reactor left to it.
  const Clock::duration interval =
      node.wake() == Node::Wake::batched ? node.react_interval() : Clock::duration::zero();
  std::optional<Clock::time_point> reacted;
  while (wait == Wait::ok && verdict.kind == Verdict::Kind::carry_on) {
    if (reacted && interval > Clock::duration::zero()) {
      Clock::time_point until = *reacted + interval;
      if (const auto due = reactor_.exclusive([&] { return node.deadline(); })) {
        until = std::min(until, *due);
      }
      wait = rest_until(until);
    }
    if (wait != Wait::ok) break;
    wait = wait_until(reactor_.exclusive([&] { return sleeping_until_ = node.deadline(); }));
    if (wait == Wait::ok) {
      verdict = reactor_.react(step_here);
      reacted = Clock::now();
    }
  }
  armed.disarm();
  if (wait == Wait::stopped) return stopped(node);
  if (wait == Wait::conflict) {
    verdict = Verdict::failed(*participant_.conflict());
    linger_for_conflict();
  }
  return end(node, verdict);
}

void Lifecycle::linger_for_conflict() {
  // The other writer must learn of the conflict too, and it may discover us
  // only after we found it: stay visible until it has gone, for a while.
  const auto until = Clock::now() + kConflictLinger;
  participant_.conflict_condition().set_trigger_value(false);  // it fires again when gone
  while (!participant_.conflict_gone() && Clock::now() < until) {
    if (waiter_.wait(until - Clock::now()) == dds::WaitResult::stop) return;
  }
}

void Lifecycle::report_detail(const Node& node) { report_detail(node.status_detail()); }

void Lifecycle::report_detail(std::string detail) {
  if (detail == detail_) return;
  detail_ = std::move(detail);
  status_.report(status_.state(), detail_);
}

int Lifecycle::end(Node& node, const Verdict& verdict) {
  node.shutdown();
  if (verdict.kind == Verdict::Kind::finished) {
    node.finish();
    // After finish(), which may write the run's last samples itself.
    flush_batches();
    participant_.deliver_written(kFinalDelivery);
    // FINISHED before the report's lines: the launcher stops the others on
    // it, while this process waits for its acknowledgement.
    status_.report(msg::SERVICE_FINISHED);
    log_report(node);
    status_.flush();
    return 0;
  }
  flush_batches();
  participant_.deliver_written(kFinalDelivery);
  log_report(node);
  return fail(verdict.why);
}

int Lifecycle::fail(const std::string& why, int code) {
  log::error("%s", why.c_str());
  status_.report(msg::SERVICE_FAILED, why);
  status_.flush();
  return code;
}

int Lifecycle::stopped(Node& node) {
  node.shutdown();
  flush_batches();
  participant_.deliver_written(kFinalDelivery);
  log_report(node);
  status_.report(msg::SERVICE_STOPPING);
  status_.flush();
  const int signal_number = shutdown_.signal_number();
  return signal_number == 0 ? 0 : 128 + signal_number;
}

void Lifecycle::flush_batches() {
  for (SampleBatcher* batcher : io_.batchers()) {
    if (batcher != nullptr) batcher->flush();
  }
}

void Lifecycle::log_report(const Node& node) const {
  for (const std::string& line : node.report()) log::info("%s", line.c_str());
}

}  // namespace ddsbot
