#include "serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace ddsbot::gateway {

namespace {

std::optional<speed_t> speed_of(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 500000:
      return B500000;
    case 1000000:
      return B1000000;
    default:
      return std::nullopt;  // 250000 has no termios constant: pseudo-terminals ignore it anyway
  }
}

std::string describe_errno(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

std::optional<SerialPort> SerialPort::open(const std::string& path, int baud, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = describe_errno("cannot open " + path);
    return std::nullopt;
  }
  SerialPort port(fd);
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    error = describe_errno(path + " is not a serial port");
    return std::nullopt;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    error = describe_errno("cannot configure " + path);
    return std::nullopt;
  }
  if (!port.set_baud(baud, error)) return std::nullopt;
  tcflush(fd, TCIOFLUSH);  // whatever was there is from before us
  return port;
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

SerialPort::SerialPort(SerialPort&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

bool SerialPort::set_baud(int baud, std::string& error) {
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    error = describe_errno("tcgetattr");
    return false;
  }
  const std::optional<speed_t> speed = speed_of(baud);
  if (!speed) return true;  // see speed_of
  cfsetispeed(&tio, *speed);
  cfsetospeed(&tio, *speed);
  if (tcsetattr(fd_, TCSADRAIN, &tio) != 0) {
    error = describe_errno("cannot set " + std::to_string(baud) + " baud");
    return false;
  }
  return true;
}

bool SerialPort::read_available(std::vector<std::uint8_t>& out, std::string& error) {
  std::uint8_t buffer[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n > 0) {
      out.insert(out.end(), buffer, buffer + n);
      continue;
    }
    // A tty in raw mode with VMIN = VTIME = 0 answers "nothing now" with 0,
    // not EAGAIN: a hang-up shows as EIO, or as POLLHUP to the caller.
    if (n == 0 || errno == EAGAIN || errno == EINTR) return true;
    error = describe_errno("reading the port");
    return false;
  }
}

bool SerialPort::write_all(const std::uint8_t* data, std::size_t size, std::string& error) {
  std::size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd_, data + written, size - written);
    if (n > 0) {
      written += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) {
      // The driver's buffer is full: wait a little for it to drain.
      pollfd pfd{fd_, POLLOUT, 0};
      if (poll(&pfd, 1, 50) > 0) continue;
      error = "the port does not take bytes";
      return false;
    }
    error = describe_errno("writing the port");
    return false;
  }
  return true;
}

}  // namespace ddsbot::gateway
