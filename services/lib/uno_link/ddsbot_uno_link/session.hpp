// The gateway's side of the link, without any I/O: what to send when the
// port opens, which frames to believe, when the link counts as down, and the
// counters that say how healthy it is. The serial thread feeds it bytes and
// time and carries out what it says.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ddsbot_core/progress_timeout.hpp"
#include "ddsbot_protocol.h"

namespace ddsbot::gateway {

struct SessionParams {
  std::uint32_t sample_period_us = 0;
  std::uint16_t watchdog_ms = 0;
  std::uint8_t flags = 0;  // protocol::kInvert*
  std::uint32_t baud = 0;  // asked of the firmware in the setup; 0: keep
  std::int64_t hello_timeout_ns = 0;
  std::int64_t ack_timeout_ns = 0;
  std::int64_t silence_timeout_ns = 0;
};

enum class LinkState { closed, waiting_hello, waiting_ack, linked };
const char* describe(LinkState state);
// What restarted the board, from its hello's MCUSR: "power-on", "the
// watchdog (a hung loop)", ...
std::string describe_reset_cause(std::uint8_t mcusr);

struct LinkCounters {
  std::uint64_t frames = 0;  // valid frames received
  std::uint64_t crc_errors = 0;
  std::uint64_t framing_errors = 0;  // not COBS, overflow, bad length
  std::uint64_t version_errors = 0;
  std::uint64_t board_resets = 0;  // hellos after the first
  std::uint64_t link_losses = 0;   // the link went down after being up
};

struct SessionOutput {
  std::vector<std::uint8_t> send;            // write these bytes now
  std::vector<protocol::Telemetry> samples;  // in order
  bool board_reset = false;                  // the board (re)started: a new session
  bool close = false;                        // close the port and reopen later
  std::string why;                           // for close, or a problem worth saying
  std::uint32_t switch_baud = 0;             // the firmware acknowledged this baud: switch
};

class Session {
 public:
  explicit Session(const SessionParams& params) : params_(params) {}

  void opened(std::int64_t now_ns);
  void closed();
  SessionOutput on_bytes(const std::uint8_t* data, std::size_t size, std::int64_t now_ns);
  SessionOutput on_tick(std::int64_t now_ns);
  // The bytes of a command frame, to send while linked.
  std::vector<std::uint8_t> command(const protocol::Command& command) const;

  LinkState state() const { return state_; }
  const LinkCounters& counters() const { return counters_; }
  const protocol::Hello& hello() const { return hello_; }

 private:
  void send_setup(SessionOutput& out, std::int64_t now_ns);
  void on_frame(SessionOutput& out, std::int64_t now_ns);
  void lose(SessionOutput& out, const std::string& why);

  SessionParams params_;
  // The timeouts run on the gateway's own waking time: a machine that stops
  // every process for a second (a loaded virtual machine, Ctrl-Z) stops the
  // board's simulator too, and that is no silence of the firmware.
  core::OwnClock clock_;
  protocol::FrameDecoder decoder_;
  LinkState state_ = LinkState::closed;
  std::int64_t since_ns_ = 0;    // entered the current state (own time)
  std::int64_t last_rx_ns_ = 0;  // last valid frame (own time)
  int setups_sent_ = 0;
  bool seen_hello_ = false;
  protocol::Hello hello_{};
  LinkCounters counters_;
};

}  // namespace ddsbot::gateway
