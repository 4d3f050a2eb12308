#include "serial_link.hpp"

#include <poll.h>

#include <algorithm>

#include "ddsbot_node/log.hpp"

namespace ddsbot::gateway {

namespace {
constexpr int kPollMs = 10;
}

namespace {

class IdleLink final : public LinkPort {
 public:
  std::vector<protocol::Telemetry> take_samples(bool& board_reset) override {
    board_reset = false;
    return {};
  }
  bool send(const protocol::Command&) override { return false; }
  LinkStatus status() const override { return LinkStatus{}; }
};

}  // namespace

std::unique_ptr<LinkPort> idle_link() { return std::make_unique<IdleLink>(); }

SerialLink::SerialLink(const LinkParams& params, eprosima::fastdds::dds::GuardCondition& wake)
    : params_(params),
      wake_(wake),
      session_(params.session),
      backoff_s_(params.reconnect_min_s),
      open_baud_(params.baud) {
  thread_ = std::thread([this] { run(); });
}

SerialLink::~SerialLink() {
  stop_.store(true);
  thread_.join();
}

std::int64_t SerialLink::now_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

std::vector<protocol::Telemetry> SerialLink::take_samples(bool& board_reset) {
  std::lock_guard<std::mutex> lock(mutex_);
  board_reset = board_reset_;
  board_reset_ = false;
  std::vector<protocol::Telemetry> out;
  out.swap(samples_);
  return out;
}

bool SerialLink::send(const protocol::Command& command) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!port_ || session_.state() != LinkState::linked) return false;
  const std::vector<std::uint8_t> bytes = session_.command(command);
  std::string error;
  if (port_->write_all(bytes.data(), bytes.size(), error)) return true;
  close_port(error);
  return false;
}

LinkStatus SerialLink::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  LinkStatus status = status_;
  status.state = session_.state();
  status.counters = session_.counters();
  if (down_since_) {
    // An outage that has not ended counts too: a summary after Ctrl-C during
    // a long unplug says how long the link had been down.
    status.outage_s = std::chrono::duration<double>(Clock::now() - *down_since_).count();
    status.longest_outage_s = std::max(status.longest_outage_s, status.outage_s);
  }
  return status;
}

void SerialLink::track_link_state() {
  const bool linked = session_.state() == LinkState::linked;
  if (was_linked_ && !linked) down_since_ = Clock::now();
  was_linked_ = linked;
}

void SerialLink::close_port(const std::string& why) {
  if (!heard_ && params_.session.baud != 0) {
    open_baud_ = open_baud_ == params_.baud ? static_cast<int>(params_.session.baud) : params_.baud;
  }
  port_.reset();
  session_.closed();
  track_link_state();
  status_.why = why;
  retry_at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(backoff_s_));
  log::warn("link: %s; opening %s again in %.2f s", why.c_str(), params_.port.c_str(), backoff_s_);
  backoff_s_ = std::min(2.0 * backoff_s_, params_.reconnect_max_s);
  wake_.set_trigger_value(true);  // the node's status says why
}

void SerialLink::try_open() {
  std::string error;
  std::optional<SerialPort> port = SerialPort::open(params_.port, open_baud_, error);
  if (!port) {
    // Said once per distinct problem, not at every attempt. A port missing
    // at start is routine (the board being plugged in, a simulator starting):
    // a warning only once it has been missing for reconnect_max_s.
    const bool starting = !status_.ever_linked;
    if (error != status_.why) {
      if (starting) {
        log::info("link: %s; waiting for it", error.c_str());
      } else {
        log::warn("link: %s; retrying", error.c_str());
      }
      problem_since_ = Clock::now();
      problem_warned_ = !starting;
    } else if (!problem_warned_ && Clock::now() - problem_since_ >=
                                       std::chrono::duration<double>(params_.reconnect_max_s)) {
      log::warn("link: %s, still; retrying", error.c_str());
      problem_warned_ = true;
    }
    status_.why = error;
    retry_at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(backoff_s_));
    backoff_s_ = std::min(2.0 * backoff_s_, params_.reconnect_max_s);
    return;
  }
  if (status_.ever_linked) ++status_.reconnects;
  port_ = std::move(port);
  heard_ = false;
  frames_at_open_ = session_.counters().frames;
  session_.opened(now_ns());
  log::info("link: opened %s at %d baud, waiting for the firmware", params_.port.c_str(),
            open_baud_);
}

void SerialLink::handle(const SessionOutput& out) {
  if (session_.counters().frames > frames_at_open_) heard_ = true;
  const bool was_down = down_since_.has_value();
  const std::optional<Clock::time_point> down_since = down_since_;
  track_link_state();
  if (!out.send.empty() && port_) {
    std::string error;
    if (!port_->write_all(out.send.data(), out.send.size(), error)) return close_port(error);
  }
  if (out.board_reset) {
    board_reset_ = true;
    const protocol::Hello& hello = session_.hello();
    if (session_.counters().board_resets == 0) {
      log::info("link: firmware %u.%u, started by %s", hello.firmware_major, hello.firmware_minor,
                describe_reset_cause(hello.reset_cause).c_str());
    } else {
      log::warn("link: the board restarted (%s); setting it up again",
                describe_reset_cause(hello.reset_cause).c_str());
    }
  }
  if (!out.samples.empty()) {
    samples_.insert(samples_.end(), out.samples.begin(), out.samples.end());
    wake_.set_trigger_value(true);
  }
  if (out.switch_baud != 0 && port_) {
    std::string error;
    if (!port_->set_baud(static_cast<int>(out.switch_baud), error)) return close_port(error);
    open_baud_ = static_cast<int>(out.switch_baud);
  }
  if (session_.state() == LinkState::linked && !status_.ever_linked) {
    status_.ever_linked = true;
    wake_.set_trigger_value(true);  // the node becomes ready
  }
  if (session_.state() == LinkState::linked && was_down) {
    const double outage_s = std::chrono::duration<double>(Clock::now() - *down_since).count();
    status_.longest_outage_s = std::max(status_.longest_outage_s, outage_s);
    log::info("link: up again on %s after %.2f s down%s%s%s", params_.port.c_str(), outage_s,
              status_.why.empty() ? "" : " (", status_.why.c_str(),
              status_.why.empty() ? "" : ")");
    down_since_.reset();
  }
  if (session_.state() == LinkState::linked && !status_.why.empty()) {
    if (!was_down) log::info("link: up on %s (before: %s)", params_.port.c_str(), status_.why.c_str());
    status_.why.clear();
    backoff_s_ = params_.reconnect_min_s;
    wake_.set_trigger_value(true);
  }
  if (out.close) close_port(out.why);
}

void SerialLink::run() {
  std::vector<std::uint8_t> bytes;
  while (!stop_.load()) {
    int fd = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!port_ && Clock::now() >= retry_at_) try_open();
      if (port_) fd = port_->fd();
    }
    if (fd < 0) {
      std::this_thread::sleep_for(
          std::chrono::milliseconds(kPollMs));  // backoff: nothing to wait on
      continue;
    }
    pollfd pfd{fd, POLLIN, 0};
    const int ready = poll(&pfd, 1, kPollMs);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!port_ || port_->fd() != fd) continue;
    if (ready > 0) {
      bytes.clear();
      std::string error;
      const bool open = port_->read_available(bytes, error);
      if (!bytes.empty()) handle(session_.on_bytes(bytes.data(), bytes.size(), now_ns()));
      if (!open && port_) {
        close_port(error);
        continue;
      }
      if ((pfd.revents & (POLLHUP | POLLERR)) != 0 && port_) {
        close_port("the port hung up (unplugged?)");
        continue;
      }
    }
    if (port_) handle(session_.on_tick(now_ns()));
    track_link_state();
  }
}

}  // namespace ddsbot::gateway
