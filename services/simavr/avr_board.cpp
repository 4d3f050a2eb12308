// SPDX-License-Identifier: GPL-3.0-or-later
#include "avr_board.hpp"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

extern "C" {
#include "avr_ioport.h"
#include "sim_elf.h"
#include "sim_io.h"
#include "sim_irq.h"
}

namespace ddsbot::simavr {

namespace {

// ATmega328P data-space addresses (avr-libc's iom328p.h plus 0x20 for I/O).
constexpr std::uint16_t kPortB = 0x25, kDdrB = 0x24, kPortD = 0x2B, kDdrD = 0x2A;
constexpr std::uint16_t kMcusr = 0x54;
constexpr std::uint16_t kTccr1a = 0x80, kTccr1b = 0x81;
constexpr std::uint16_t kOcr1a = 0x88, kOcr1b = 0x8A;
constexpr std::uint8_t kExtResetFlag = 1u << 1;  // EXTRF

// simavr reports Arduino's 8-bit phase-correct timer1 mode as unsupported on
// every OCR write (it does not make the waveform; the duty is read from the
// registers instead), and more of the same: only errors are worth saying.
void quiet_logger(avr_t*, const int level, const char* format, va_list args) {
  if (level > LOG_ERROR) return;
  std::fputs("simavr: ", stderr);
  std::vfprintf(stderr, format, args);
}

void noop_sleep(avr_t*, avr_cycle_count_t) {}

}  // namespace

AvrBoard::AvrBoard(const std::string& elf_path) {
  avr_global_logger_set(quiet_logger);
  elf_firmware_t firmware{};
  if (elf_read_firmware(elf_path.c_str(), &firmware) != 0) {
    throw std::runtime_error("cannot read the firmware ELF " + elf_path +
                             " (build it: cmake --build build --target firmware)");
  }
  avr_ = avr_make_mcu_by_name("atmega328p");
  if (avr_ == nullptr) throw std::runtime_error("simavr knows no atmega328p");
  avr_init(avr_);
  avr_load_firmware(avr_, &firmware);
  // Arduino ELFs name no frequency; it must be set before the first instruction.
  avr_->frequency = kHz;
  // simavr's own sleep waits for the wall clock; the run loop paces itself.
  avr_->sleep = noop_sleep;
  const int pins[2][2] = {{2, 5}, {3, 6}};
  for (int wheel = 0; wheel < 2; ++wheel) {
    for (int channel = 0; channel < 2; ++channel) {
      encoder_irq_[wheel][channel] =
          avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('D'), pins[wheel][channel]);
    }
  }
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('C'), 2), busy_hook, this);
  // The shield pulls nSF up while all is well.
  status_flag_irq_ = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('B'), 4);
  set_driver_fault(false);
}

void AvrBoard::set_driver_fault(bool fault) {
  driver_fault_ = fault;
  // Declared as driven from outside: otherwise simavr lets the pin's internal
  // pull-up win again at every write to PORTB.
  avr_ioport_external_t external{};
  external.name = 'B';
  external.mask = 1u << 4;
  external.value = fault ? 0u : 1u << 4;
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL('B'), &external);
  avr_raise_irq(status_flag_irq_, fault ? 0 : 1);
}

void AvrBoard::raise_again(avr_irq_t* irq, bool level) {
  avr_irq_set_flags(irq, avr_irq_get_flags(irq) | IRQ_FLAG_INIT);
  avr_raise_irq(irq, level ? 1 : 0);
}

AvrBoard::~AvrBoard() {
  if (avr_ != nullptr) avr_terminate(avr_);
}

void AvrBoard::busy_hook(avr_irq_t*, std::uint32_t value, void* param) {
  auto* self = static_cast<AvrBoard*>(param);
  if ((value & 0xFF) != 0) {
    self->busy_since_ = self->avr_->cycle;
  } else if (self->busy_since_ != 0) {
    self->busy_.record(static_cast<std::int64_t>(self->avr_->cycle - self->busy_since_));
    self->busy_since_ = 0;
  }
}

int AvrBoard::duty(int wheel) const {
  const std::uint8_t* data = avr_->data;
  // A faulted MC33926 switches its outputs off, whatever the pins say.
  const bool enabled =
      !driver_fault_ && (data[kDdrD] & (1u << 4)) != 0 && (data[kPortD] & (1u << 4)) != 0;
  // Pin 9 is PB1/OC1A, pin 10 PB2/OC1B; the direction pins are 7 (PD7) and 8 (PB0).
  const std::uint8_t pwm_bit = wheel == 0 ? 1 : 2;
  if (!enabled || (data[kDdrB] & (1u << pwm_bit)) == 0) return 0;
  const std::uint8_t com = (data[kTccr1a] >> (wheel == 0 ? 6 : 4)) & 3u;
  const std::uint8_t wgm =
      static_cast<std::uint8_t>((data[kTccr1a] & 3u) | (((data[kTccr1b] >> 3) & 3u) << 2));
  const bool running = (data[kTccr1b] & 7u) != 0;
  int magnitude = 0;
  if (com == 2 && running && wgm == 1) {
    // analogWrite(1..254): phase-correct 8-bit PWM, OCR1x/255 of the time.
    magnitude = data[wheel == 0 ? kOcr1a : kOcr1b];
  } else {
    // analogWrite(0 or 255) and digitalWrite drive the pin as a plain output.
    magnitude = (data[kPortB] & (1u << pwm_bit)) != 0 ? 255 : 0;
  }
  const bool forward = wheel == 0 ? (data[kPortD] & (1u << 7)) != 0 : (data[kPortB] & 1u) != 0;
  return forward ? magnitude : -magnitude;
}

void AvrBoard::drive_encoder(int wheel, bool a, bool b) {
  const bool levels[2] = {a, b};
  for (int channel = 0; channel < 2; ++channel) {
    if (levels[channel] == level_[wheel][channel]) continue;
    level_[wheel][channel] = levels[channel];
    avr_raise_irq(encoder_irq_[wheel][channel], levels[channel] ? 1 : 0);
  }
}

void AvrBoard::reset() {
  avr_reset(avr_);
  boot_cycle_ = avr_->cycle;
  avr_->data[kMcusr] |= kExtResetFlag;
  busy_since_ = 0;
  // The reset zeroed the PIN registers while the pins' IRQs kept their
  // values: raise the levels again, past the IRQ's filter of repeats.
  for (int wheel = 0; wheel < 2; ++wheel) {
    for (int channel = 0; channel < 2; ++channel) {
      raise_again(encoder_irq_[wheel][channel], level_[wheel][channel]);
    }
  }
  set_driver_fault(driver_fault_);
  raise_again(status_flag_irq_, !driver_fault_);
}

bool AvrBoard::run_until(std::uint64_t cycle) {
  while (avr_->cycle < cycle) {
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) {
      // Stopped for good (it would not advance again): like a board whose
      // watchdog fired, it starts over.
      ++crashes_;
      std::fprintf(stderr, "simavr: the AVR %s at cycle %llu; resetting it\n",
                   state == cpu_Done ? "stopped" : "crashed",
                   static_cast<unsigned long long>(avr_->cycle));
      reset();
      return false;
    }
  }
  return true;
}

}  // namespace ddsbot::simavr
