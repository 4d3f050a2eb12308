// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated Uno's USB serial port: a pseudo-terminal whose slave the
// gateway opens like /dev/ttyACM0, reached through a symlink at a path from
// the config. Hand-made rather than simavr's uart_pty, whose stop hangs in
// pthread_join and cannot be reopened: unplugging must close the port for
// real, so the host sees it go away, and plugging in makes a new one.
// Everything here runs on the simulation thread.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

extern "C" {
#include "sim_avr.h"
}

namespace ddsbot::simavr {

class PtyBridge {
 public:
  PtyBridge(avr_t* avr, std::string link_path);
  ~PtyBridge();
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  // Plugs in: a new pty, the symlink pointing at it. Replaces only a link to
  // a pty (check_pty_link; the caller holds the port's PathClaim, so no live
  // board owns it); false with `error` set when anything else is there.
  bool connect(std::string& error);
  // Unplugs: the host's reads end, and the port's path disappears (if it is
  // still our link: nothing else there is removed).
  void disconnect();
  bool connected() const { return master_ >= 0; }
  // Moves bytes both ways; call often (every simulated millisecond).
  void poll();
  // Sleeps until `until`, or until the host has written: its bytes then reach
  // the AVR at the next poll, not a whole simulated millisecond later.
  void wait_until(std::chrono::steady_clock::time_point until);

  // Bytes towards the host that the AVR did not send (a burst of noise).
  void inject(const std::vector<std::uint8_t>& bytes);
  // Drops one host-bound byte in every `every` (0: none), as a bad cable would.
  void drop_every(int every) { drop_every_ = every; }

  std::function<void(std::uint8_t)> on_avr_byte;   // every byte the AVR sends
  std::function<void(std::uint8_t)> on_host_byte;  // every byte the host sends
  std::uint64_t dropped() const { return dropped_; }
  const std::string& link_path() const { return link_path_; }

 private:
  static void out_hook(avr_irq_t* irq, std::uint32_t value, void* param);
  static void xon_hook(avr_irq_t* irq, std::uint32_t value, void* param);
  static void xoff_hook(avr_irq_t* irq, std::uint32_t value, void* param);
  void feed();
  void remove_own_link();

  avr_t* avr_;
  std::string link_path_;
  std::string pty_name_;  // the slave our link points at
  bool replaced_stale_ = false;
  int master_ = -1;
  avr_irq_t* uart_in_ = nullptr;
  bool xon_ = false;
  bool host_open_ = false;
  std::deque<std::uint8_t> to_avr_;
  std::vector<std::uint8_t> to_host_;
  int drop_every_ = 0;
  std::uint64_t sent_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace ddsbot::simavr
