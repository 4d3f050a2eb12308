#include "file_sink.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace ddsbot::recorder {

FileSink::FileSink(std::string path) : path_(std::move(path)) {
  // A file-size limit (ulimit -f) is then a write error, said as such (like
  // a full disk), instead of a signal that kills the process mid-chunk.
  std::signal(SIGXFSZ, SIG_IGN);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create " + path_ + ": " + std::strerror(errno));
}

FileSink::~FileSink() {
  if (fd_ >= 0) ::close(fd_);
}

void FileSink::write(const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error("cannot write " + path_ + ": " +
                               (n < 0 ? std::strerror(errno) : "nothing written"));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void FileSink::sync() {
  if (::fdatasync(fd_) != 0 && errno != EINVAL) {
    throw std::runtime_error("cannot sync " + path_ + ": " + std::strerror(errno));
  }
}

}  // namespace ddsbot::recorder
