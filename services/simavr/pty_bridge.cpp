// SPDX-License-Identifier: GPL-3.0-or-later
#include "pty_bridge.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "ddsbot_node/log.hpp"
#include "ddsbot_node/pty_link.hpp"

extern "C" {
#include "avr_uart.h"
#include "sim_io.h"
#include "sim_irq.h"
}

namespace ddsbot::simavr {

PtyBridge::PtyBridge(avr_t* avr, std::string link_path)
    : avr_(avr), link_path_(std::move(link_path)) {
  uart_in_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          out_hook, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                          xon_hook, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                          xoff_hook, this);
  // Otherwise simavr prints the binary stream as text lines.
  std::uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_STDIO);
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
}

PtyBridge::~PtyBridge() { disconnect(); }

void PtyBridge::out_hook(avr_irq_t*, std::uint32_t value, void* param) {
  auto* self = static_cast<PtyBridge*>(param);
  const auto byte = static_cast<std::uint8_t>(value & 0xFF);
  if (self->on_avr_byte) self->on_avr_byte(byte);
  if (self->master_ < 0) return;  // unplugged: the bytes go nowhere
  ++self->sent_;
  if (self->drop_every_ > 0 && self->sent_ % static_cast<std::uint64_t>(self->drop_every_) == 0) {
    ++self->dropped_;
    return;
  }
  self->to_host_.push_back(byte);
}

void PtyBridge::xon_hook(avr_irq_t*, std::uint32_t, void* param) {
  auto* self = static_cast<PtyBridge*>(param);
  self->xon_ = true;
  self->feed();
}

void PtyBridge::xoff_hook(avr_irq_t*, std::uint32_t value, void* param) {
  if (value != 0) static_cast<PtyBridge*>(param)->xon_ = false;
}

void PtyBridge::feed() {
  while (xon_ && !to_avr_.empty()) {
    const std::uint8_t byte = to_avr_.front();
    to_avr_.pop_front();
    avr_raise_irq(uart_in_, byte);
  }
}

bool PtyBridge::connect(std::string& error) {
  // Only a link of a simulated Uno may be replaced (this one's, or a killed
  // run's: the node holds the port's claim); anything else at the path is the
  // user's, such as a file or /dev/ttyACM0 itself. Checked before openpty,
  // which may hand out the very number the old link points at.
  const PtyLinkCheck there = check_pty_link(link_path_);
  if (there.state == PtyLinkState::not_a_link) {
    error = "will not replace " + link_path_ + ": " + there.why;
    return false;
  }
  if (there.state == PtyLinkState::own_link) {
    if (!replaced_stale_) {
      log::info("%s: replacing the link a killed simulated Uno left", link_path_.c_str());
      replaced_stale_ = true;
    }
    unlink(link_path_.c_str());
  }
  int slave = -1;
  char name[64];
  if (openpty(&master_, &slave, name, nullptr, nullptr) != 0) {
    error = std::string("openpty: ") + std::strerror(errno);
    master_ = -1;
    return false;
  }
  termios tio{};
  tcgetattr(slave, &tio);
  cfmakeraw(&tio);
  tcsetattr(slave, TCSANOW, &tio);
  // Closed here, the master reports POLLHUP until a host opens the slave.
  close(slave);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  pty_name_ = name;
  if (symlink(name, link_path_.c_str()) != 0) {
    error = "cannot link " + link_path_ + " to " + name + ": " + std::strerror(errno);
    disconnect();
    return false;
  }
  return true;
}

void PtyBridge::disconnect() {
  if (master_ < 0) return;
  close(master_);
  master_ = -1;
  remove_own_link();
  to_host_.clear();
  to_avr_.clear();
}

void PtyBridge::remove_own_link() {
  char target[4096];
  const ssize_t n = readlink(link_path_.c_str(), target, sizeof target - 1);
  if (n < 0) return;
  target[n] = '\0';
  if (pty_name_ == target) unlink(link_path_.c_str());
}

void PtyBridge::inject(const std::vector<std::uint8_t>& bytes) {
  if (master_ >= 0) to_host_.insert(to_host_.end(), bytes.begin(), bytes.end());
}

void PtyBridge::wait_until(std::chrono::steady_clock::time_point until) {
  const auto left = until - std::chrono::steady_clock::now();
  if (left <= std::chrono::steady_clock::duration::zero()) return;
  if (master_ < 0 || !host_open_) {
    // No host: the master reports POLLHUP at once, so there is nothing to wait on.
    std::this_thread::sleep_until(until);
    return;
  }
  pollfd pfd{master_, POLLIN, 0};
  const auto left_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
  const timespec timeout{static_cast<time_t>(left_ns / 1'000'000'000),
                         static_cast<long>(left_ns % 1'000'000'000)};
  ::ppoll(&pfd, 1, &timeout, nullptr);
}

void PtyBridge::poll() {
  if (master_ < 0) return;
  pollfd pfd{master_, POLLIN | POLLOUT, 0};
  ::poll(&pfd, 1, 0);
  const bool host_open = (pfd.revents & POLLHUP) == 0;
  host_open_ = host_open;
  if ((pfd.revents & POLLIN) != 0) {
    std::uint8_t buffer[256];
    const ssize_t n = read(master_, buffer, sizeof buffer);
    for (ssize_t i = 0; i < n; ++i) {
      if (on_host_byte) on_host_byte(buffer[i]);
      to_avr_.push_back(buffer[i]);
    }
  }
  if (!host_open) {
    // Nobody has the port open: like a USB serial adapter, the bytes are lost.
    to_host_.clear();
  } else if (!to_host_.empty()) {
    const ssize_t n = write(master_, to_host_.data(), to_host_.size());
    if (n > 0) to_host_.erase(to_host_.begin(), to_host_.begin() + n);
  }
  feed();
}

}  // namespace ddsbot::simavr
