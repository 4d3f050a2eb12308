// A serial port in raw 8N1 mode through termios. Hand-written rather than
// LibSerial: the gateway needs a non-blocking descriptor it can poll, error
// codes instead of exceptions in its loop, and a baud switch mid-session,
// which is this one page of termios.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ddsbot::gateway {

class SerialPort {
 public:
  // Opens and configures `path`; nullopt with `error` set if it cannot.
  static std::optional<SerialPort> open(const std::string& path, int baud, std::string& error);
  ~SerialPort();
  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  int fd() const { return fd_; }
  // Appends what is waiting; false once reading fails (unplugged: EIO). A
  // hang-up without an error shows as POLLHUP on fd().
  bool read_available(std::vector<std::uint8_t>& out, std::string& error);
  bool write_all(const std::uint8_t* data, std::size_t size, std::string& error);
  bool set_baud(int baud, std::string& error);

 private:
  explicit SerialPort(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace ddsbot::gateway
