#include "ddsbot_uno_link/session.hpp"

#include <cstdio>

namespace ddsbot::gateway {

std::string describe_reset_cause(std::uint8_t mcusr) {
  // MCUSR bits: PORF 0, EXTRF 1, BORF 2, WDRF 3.
  static const char* const kCauses[] = {"power-on", "the reset pin (or the port being opened)",
                                        "a brown-out (the supply sagged)",
                                        "the watchdog (the firmware's loop hung)"};
  std::string out;
  for (int bit = 0; bit < 4; ++bit) {
    if ((mcusr & (1u << bit)) == 0) continue;
    out += (out.empty() ? "" : ", ") + std::string(kCauses[bit]);
  }
  // The Uno's bootloader clears MCUSR before the sketch can read it.
  return out.empty() ? "unknown (the bootloader cleared the cause)" : out;
}

namespace {
constexpr int kSetupAttempts = 3;
}

const char* describe(LinkState state) {
  switch (state) {
    case LinkState::closed:
      return "port closed";
    case LinkState::waiting_hello:
      return "waiting for the firmware's hello";
    case LinkState::waiting_ack:
      return "waiting for the firmware to acknowledge the setup";
    case LinkState::linked:
      return "linked";
  }
  return "?";
}

void Session::opened(std::int64_t wall_ns) {
  const std::int64_t now_ns = clock_.advance(wall_ns);
  decoder_ = protocol::FrameDecoder();
  state_ = LinkState::waiting_hello;
  since_ns_ = now_ns;
  last_rx_ns_ = now_ns;
  setups_sent_ = 0;
}

void Session::closed() { state_ = LinkState::closed; }

std::vector<std::uint8_t> Session::command(const protocol::Command& command) const {
  std::uint8_t wire[protocol::kMaxWire];
  const std::uint8_t size = protocol::encode_frame(protocol::kCommand, command, wire);
  return std::vector<std::uint8_t>(wire, wire + size);
}

void Session::send_setup(SessionOutput& out, std::int64_t now_ns) {
  const protocol::Setup setup{params_.sample_period_us, params_.watchdog_ms, params_.flags,
                              params_.baud};
  std::uint8_t wire[protocol::kMaxWire];
  const std::uint8_t size = protocol::encode_frame(protocol::kSetup, setup, wire);
  out.send.insert(out.send.end(), wire, wire + size);
  state_ = LinkState::waiting_ack;
  since_ns_ = now_ns;
  ++setups_sent_;
}

void Session::lose(SessionOutput& out, const std::string& why) {
  if (state_ == LinkState::linked) ++counters_.link_losses;
  out.close = true;
  out.why = why;
  state_ = LinkState::closed;
}

SessionOutput Session::on_bytes(const std::uint8_t* data, std::size_t size, std::int64_t wall_ns) {
  const std::int64_t now_ns = clock_.advance(wall_ns);
  SessionOutput out;
  for (std::size_t i = 0; i < size && !out.close; ++i) {
    switch (decoder_.feed(data[i])) {
      case protocol::Decoded::nothing:
        break;
      case protocol::Decoded::frame:
        on_frame(out, now_ns);
        break;
      case protocol::Decoded::bad_crc:
        ++counters_.crc_errors;
        break;
      case protocol::Decoded::bad_version: {
        ++counters_.version_errors;
        char why[160];
        std::snprintf(why, sizeof why,
                      "the firmware speaks protocol version %u, this gateway %u: flash "
                      "firmware/ddsbot_uno from this tree",
                      decoder_.version(), protocol::kVersion);
        lose(out, why);
        break;
      }
      case protocol::Decoded::bad_cobs:
      case protocol::Decoded::bad_length:
      case protocol::Decoded::overflow:
        ++counters_.framing_errors;
        break;
    }
  }
  return out;
}

void Session::on_frame(SessionOutput& out, std::int64_t now_ns) {
  ++counters_.frames;
  last_rx_ns_ = now_ns;
  switch (decoder_.type()) {
    case protocol::kHello:
      decoder_.payload(hello_);
      // Every hello is a board that started afresh: a new session, set up again.
      if (seen_hello_) ++counters_.board_resets;
      seen_hello_ = true;
      out.board_reset = true;
      send_setup(out, now_ns);
      break;
    case protocol::kSetupAck: {
      protocol::SetupAck ack{};
      decoder_.payload(ack);
      if (state_ != LinkState::waiting_ack) break;
      if (ack.accepted == 0) {
        lose(out, "the firmware refused the setup (sample period, watchdog or baud out of range)");
        break;
      }
      state_ = LinkState::linked;
      since_ns_ = now_ns;
      out.switch_baud = params_.baud;
      break;
    }
    case protocol::kTelemetry: {
      protocol::Telemetry t{};
      decoder_.payload(t);
      if (state_ == LinkState::linked) {
        out.samples.push_back(t);
      } else if (state_ == LinkState::waiting_hello) {
        // Sampling already: the board kept running while the port was away.
        send_setup(out, now_ns);
      }
      break;
    }
    default:
      ++counters_.framing_errors;  // a host-bound type from the firmware: not ours
      break;
  }
}

SessionOutput Session::on_tick(std::int64_t wall_ns) {
  const std::int64_t now_ns = clock_.advance(wall_ns);
  SessionOutput out;
  const std::int64_t in_state = now_ns - since_ns_;
  switch (state_) {
    case LinkState::closed:
      break;
    case LinkState::waiting_hello:
      if (in_state > params_.hello_timeout_ns) {
        lose(out,
             "no hello from the firmware: is firmware/ddsbot_uno flashed, and is this its port?");
      }
      break;
    case LinkState::waiting_ack:
      if (in_state > params_.ack_timeout_ns) {
        if (setups_sent_ >= kSetupAttempts) {
          lose(out, "the firmware did not acknowledge the setup");
        } else {
          send_setup(out, now_ns);
        }
      }
      break;
    case LinkState::linked:
      if (now_ns - last_rx_ns_ > params_.silence_timeout_ns) {
        lose(out, "no telemetry from the firmware: the link is down");
      }
      break;
  }
  return out;
}

}  // namespace ddsbot::gateway
