// Output files of the probe: CSV and hex lines written from several threads
// (discovery callbacks, the reader thread), each line flushed at once so that
// a test reading a file while the probe runs sees only complete lines.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace ros2_probe {

class LineFile {
 public:
  // Truncates the file; writes header_line first unless it is empty.
  LineFile(const std::filesystem::path& path, const std::string& header_line);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  bool is_open() const { return file_ != nullptr; }
  void write_line(const std::string& line);
  // Lines written after the header.
  std::size_t line_count() const;

 private:
  mutable std::mutex mutex_;
  std::FILE* file_;
  std::size_t line_count_ = 0;
};

// One CSV row built field by field; text fields are quoted (RFC 4180) only
// when they hold a comma, a quote or a line break, so plain rows stay plain.
class CsvRow {
 public:
  CsvRow& text(const std::string& value);
  CsvRow& integer(std::int64_t value);
  CsvRow& unsigned_integer(std::uint64_t value);
  // %.17g: enough digits to give back the exact double.
  CsvRow& real(double value);
  const std::string& str() const { return line_; }

 private:
  void separate();
  std::string line_;
  bool first_ = true;
};

std::string format_real(double value);
std::string hex_bytes(const std::uint8_t* data, std::size_t size_bytes);
std::string join(const std::vector<std::string>& parts, char separator);
// Wall clock, as ROS 2 stamps are: CLOCK_REALTIME in nanoseconds.
std::int64_t realtime_now_ns();

}  // namespace ros2_probe
