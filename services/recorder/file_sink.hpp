// The recording's bytes to a file, as they come: write(2) loops, and a closed
// chunk is made durable with fdatasync(2), so that a power cut loses at most
// the open chunk. A full disk or any other write error throws, naming the
// file and the reason.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "ddsbot_mcap/writer.hpp"

namespace ddsbot::recorder {

class FileSink final : public mcap::ByteSink {
 public:
  explicit FileSink(std::string path);  // creates or truncates; throws why not
  ~FileSink() override;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  void write(const std::uint8_t* data, std::size_t size) override;
  void sync() override;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace ddsbot::recorder
