// SPDX-License-Identifier: GPL-3.0-or-later
// An ATmega328P at 16 MHz running the firmware ELF under simavr, seen as an
// Uno on the motor shield: what duty and direction its pins put out, and
// the encoder levels driven into its inputs. Simulation thread only.
#pragma once

#include <cstdint>
#include <string>

#include "ddsbot_core/latency_histogram.hpp"

extern "C" {
#include "sim_avr.h"
}

namespace ddsbot::simavr {

class AvrBoard {
 public:
  static constexpr std::uint32_t kHz = 16'000'000;

  // Throws std::runtime_error if the ELF cannot be loaded (start-up only).
  explicit AvrBoard(const std::string& elf_path);
  ~AvrBoard();
  AvrBoard(const AvrBoard&) = delete;
  AvrBoard& operator=(const AvrBoard&) = delete;

  avr_t* avr() { return avr_; }
  std::uint64_t cycle() const { return avr_->cycle; }
  // Cycles since the last reset: micros() counts from there.
  std::uint64_t since_boot() const { return avr_->cycle - boot_cycle_; }
  std::uint64_t boot_cycle() const { return boot_cycle_; }

  // The duty a motor pin applies, signed by its direction pin (high: +),
  // -255..255; 0 while the driver is not enabled (pin 4 low) or faulted.
  int duty(int wheel) const;
  // The encoder levels of a wheel: A on PD2/PD3, B on PD5/PD6.
  void drive_encoder(int wheel, bool a, bool b);

  // The reset button: MCUSR says external reset, the inputs keep their levels.
  void reset();
  // Runs until `cycle`; false if the AVR stopped for good (it is then reset).
  bool run_until(std::uint64_t cycle);
  std::uint64_t crashes() const { return crashes_; }

  // The motor driver's status flag nSF (pin 12): low while it has a fault.
  void set_driver_fault(bool fault);

  // How long the firmware spent on each sample (its A2 high time), in cycles.
  const core::LatencyHistogram& busy_cycles() const { return busy_; }

 private:
  static void busy_hook(avr_irq_t* irq, std::uint32_t value, void* param);
  static void raise_again(avr_irq_t* irq, bool level);

  avr_t* avr_ = nullptr;
  std::uint64_t boot_cycle_ = 0;
  avr_irq_t* encoder_irq_[2][2] = {{nullptr, nullptr}, {nullptr, nullptr}};  // [wheel][A, B]
  bool level_[2][2] = {{false, false}, {false, false}};
  avr_irq_t* status_flag_irq_ = nullptr;
  bool driver_fault_ = false;
  std::uint64_t busy_since_ = 0;
  core::LatencyHistogram busy_;
  std::uint64_t crashes_ = 0;
};

}  // namespace ddsbot::simavr
