// Everything the Uno's firmware decides, without Arduino: what it answers to
// the host's bytes, when it samples, what each sample says, and what PWM the
// motors get. The sketch only wires pins, interrupts and Serial to this, and
// the host tests drive it with simulated time.
#ifndef DDSBOT_FIRMWARE_H
#define DDSBOT_FIRMWARE_H

#include <stdint.h>

#include "ddsbot_protocol.h"
#include "ddsbot_sample_clock.h"
#include "ddsbot_watchdog.h"

namespace ddsbot {
namespace firmware {

const uint8_t kFirmwareMajor = 1;
const uint8_t kFirmwareMinor = 0;
const uint32_t kHelloPeriodUs = 500000UL;
const int16_t kPwmMax = 255;

// One wheel's encoder as the interrupts left it, taken with interrupts off.
struct WheelSnapshot {
  int32_t counts;
  uint32_t last_edge_us;
  uint16_t edges;   // since the previous snapshot
  uint16_t errors;  // total decoder errors
};

class Firmware {
 public:
  Firmware()
      : reset_cause_(0),
        set_up_(false),
        next_hello_us_(0),
        hello_sent_(false),
        reply_size_(0),
        pending_baud_(0),
        seq_(0),
        frame_errors_(0),
        frame_error_since_sample_(false),
        decoder_errors_seen_(0),
        command_seq_(0),
        command_delay_us_(0xFFFFFFFFUL) {
    setup_.sample_period_us = 10000UL;
    setup_.watchdog_ms = 200;
    setup_.flags = 0;
    setup_.baud = 0;
    pwm_[0] = pwm_[1] = 0;
    for (uint8_t i = 0; i < kSampleHistory; ++i) sample_seq_[i] = sample_us_[i] = 0;
  }

  // The AVR's MCUSR at boot, for the hello.
  void set_reset_cause(uint8_t cause) { reset_cause_ = cause; }

  // One byte from the host.
  void on_byte(uint8_t byte, uint32_t now_us) {
    const protocol::Decoded result = decoder_.feed(byte);
    if (result == protocol::Decoded::nothing) return;
    if (result != protocol::Decoded::frame) return frame_error();
    if (decoder_.type() == protocol::kCommand) {
      protocol::Command command;
      decoder_.payload(command);
      on_command(command, now_us);
    } else if (decoder_.type() == protocol::kSetup) {
      protocol::Setup setup;
      decoder_.payload(setup);
      on_setup(setup, now_us);
    } else {
      frame_error();  // a frame the firmware never receives
    }
  }

  // The hello, until the host has set the firmware up. Returns its size in
  // `out` (kMaxWire bytes), or 0 when none is due.
  uint8_t hello(uint32_t now_us, uint8_t* out) {
    if (set_up_ ||
        (hello_sent_ && static_cast<uint32_t>(now_us - next_hello_us_) >= 0x80000000UL)) {
      return 0;
    }
    hello_sent_ = true;
    next_hello_us_ = now_us + kHelloPeriodUs;
    protocol::Hello hello;
    hello.firmware_major = kFirmwareMajor;
    hello.firmware_minor = kFirmwareMinor;
    hello.reset_cause = reset_cause_;
    hello.max_payload = protocol::kMaxPayload;
    return protocol::encode_frame(protocol::kHello, hello, out);
  }

  // A reply owed to the host (a setup's acknowledgment), once.
  uint8_t take_reply(uint8_t* out) {
    const uint8_t size = reply_size_;
    for (uint8_t i = 0; i < size; ++i) out[i] = reply_[i];
    reply_size_ = 0;
    return size;
  }
  // A baud rate to switch to, once the reply has gone out; 0 for none.
  uint32_t take_baud() {
    const uint32_t baud = pending_baud_;
    pending_baud_ = 0;
    return baud;
  }

  // True when a sample is due; the sketch then takes the wheel snapshots and
  // calls telemetry().
  bool sample_due(uint32_t now_us) { return clock_.due(now_us); }

  // `driver_fault`: the motor driver's status flag says it has a fault.
  uint8_t telemetry(const WheelSnapshot (&wheels)[2], bool driver_fault, uint32_t now_us,
                    uint8_t* out) {
    const uint8_t slot = static_cast<uint8_t>(seq_ % kSampleHistory);
    sample_seq_[slot] = seq_;
    sample_us_[slot] = clock_.deadline_us();
    protocol::Telemetry t;
    // A skipped deadline keeps its number, so seq and time stay in step and
    // the host sees the gap.
    t.seq = seq_;
    seq_ += 1 + (clock_.skipped() - skipped_seen_);
    skipped_seen_ = clock_.skipped();
    t.time_us = clock_.deadline_us() - origin_us_;
    uint16_t decoder_errors = 0;
    for (uint8_t i = 0; i < 2; ++i) {
      t.counts[i] = wheels[i].counts;
      t.last_edge_us[i] = wheels[i].last_edge_us - origin_us_;
      t.edges[i] = wheels[i].edges;
      decoder_errors = static_cast<uint16_t>(decoder_errors + wheels[i].errors);
    }
    const bool motors_on = watchdog_.check(now_us);
    for (uint8_t i = 0; i < 2; ++i) t.pwm[i] = motors_on ? pwm_[i] : 0;
    t.command_seq = command_seq_;
    t.command_delay_us = command_delay_us_;
    t.flags = 0;
    if (watchdog_.tripped()) t.flags |= protocol::kFlagWatchdog;
    if (decoder_errors != decoder_errors_seen_) t.flags |= protocol::kFlagDecoderError;
    if (frame_error_since_sample_) t.flags |= protocol::kFlagFrameError;
    if (driver_fault) t.flags |= protocol::kFlagDriverFault;
    decoder_errors_seen_ = decoder_errors;
    frame_error_since_sample_ = false;
    t.decoder_errors = decoder_errors;
    t.frame_errors = frame_errors_;
    t.watchdog_trips = watchdog_.trips();
    t.deadlines_missed = static_cast<uint16_t>(clock_.skipped());
    return protocol::encode_frame(protocol::kTelemetry, t, out);
  }

  // The duty a motor gets now: 0 until commanded and whenever the watchdog
  // has tripped. In the host's sense (+ drives the robot forward).
  int16_t motor_pwm(uint8_t wheel, uint32_t now_us) {
    return watchdog_.check(now_us) ? pwm_[wheel] : 0;
  }
  // The pin's sense: a mirrored motor is driven the other way round.
  bool motor_inverted(uint8_t wheel) const {
    return (setup_.flags &
            (wheel == 0 ? protocol::kInvertLeftMotor : protocol::kInvertRightMotor)) != 0;
  }
  bool encoder_inverted(uint8_t wheel) const {
    return (setup_.flags &
            (wheel == 0 ? protocol::kInvertLeftEncoder : protocol::kInvertRightEncoder)) != 0;
  }
  bool set_up() const { return set_up_; }
  uint32_t sample_period_us() const { return clock_.period_us(); }
  uint16_t frame_errors() const { return frame_errors_; }

 private:
  static const uint8_t kSampleHistory = 8;

  void frame_error() {
    ++frame_errors_;
    frame_error_since_sample_ = true;
  }

  static int16_t clamp_pwm(int16_t pwm) {
    return pwm > kPwmMax ? kPwmMax : pwm < -kPwmMax ? -kPwmMax : pwm;
  }

  void on_command(const protocol::Command& command, uint32_t now_us) {
    if (!set_up_) return;  // not sampling yet: nothing to answer
    pwm_[0] = clamp_pwm(command.pwm[0]);
    pwm_[1] = clamp_pwm(command.pwm[1]);
    command_seq_ = command.seq;
    // The loop's real delay: from the sample answered to the command's arrival.
    command_delay_us_ = 0xFFFFFFFFUL;
    const uint8_t slot = static_cast<uint8_t>(command.answers % kSampleHistory);
    if (sample_seq_[slot] == command.answers && command.answers < seq_) {
      command_delay_us_ = now_us - sample_us_[slot];
    }
    watchdog_.feed(now_us);
  }

  void on_setup(const protocol::Setup& setup, uint32_t now_us) {
    protocol::SetupAck ack;
    const bool baud_ok = setup.baud == 0 || (setup.baud >= 9600UL && setup.baud <= 1000000UL);
    ack.accepted = setup.sample_period_us >= 1000UL && setup.sample_period_us <= 1000000UL &&
                           setup.watchdog_ms >= 10 && setup.watchdog_ms <= 10000 && baud_ok
                       ? 1
                       : 0;
    if (ack.accepted != 0) {
      setup_ = setup;
      watchdog_.set_timeout_ms(setup.watchdog_ms);
      // The first setup starts sampling; a later one (a host that came back)
      // keeps the sample numbers going, at the new period.
      if (!set_up_) {
        clock_.start(now_us, setup.sample_period_us);
        origin_us_ = now_us + setup.sample_period_us;  // sample 0's deadline
      } else if (setup.sample_period_us != clock_.period_us()) {
        // A new period from here on; sample times keep counting from 0.
        clock_.start(now_us, setup.sample_period_us);
      }
      set_up_ = true;
      pending_baud_ = setup.baud;
    }
    ack.setup = setup_;
    reply_size_ = protocol::encode_frame(protocol::kSetupAck, ack, reply_);
  }

  uint8_t reset_cause_;
  bool set_up_;
  protocol::Setup setup_;
  protocol::FrameDecoder decoder_;
  SampleClock clock_;
  CommandWatchdog watchdog_;
  uint32_t next_hello_us_;
  bool hello_sent_;
  uint8_t reply_[protocol::kMaxWire];
  uint8_t reply_size_;
  uint32_t pending_baud_;
  uint32_t seq_;
  uint32_t skipped_seen_ = 0;
  uint16_t frame_errors_;
  bool frame_error_since_sample_;
  uint16_t decoder_errors_seen_;
  int16_t pwm_[2];
  uint32_t command_seq_;
  uint32_t command_delay_us_;
  uint32_t sample_seq_[kSampleHistory];
  uint32_t sample_us_[kSampleHistory];
  uint32_t origin_us_ = 0;  // micros() of sample 0
};

}  // namespace firmware
}  // namespace ddsbot

#endif
