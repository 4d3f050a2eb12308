#include "line_file.hpp"

#include <ctime>

namespace ros2_probe {

LineFile::LineFile(const std::filesystem::path& path, const std::string& header_line)
    : file_(std::fopen(path.c_str(), "w")) {
  if (file_ != nullptr && !header_line.empty()) {
    std::fputs(header_line.c_str(), file_);
    std::fputc('\n', file_);
    std::fflush(file_);
  }
}

LineFile::~LineFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

void LineFile::write_line(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_ == nullptr) {
    return;
  }
  std::fputs(line.c_str(), file_);
  std::fputc('\n', file_);
  std::fflush(file_);
  ++line_count_;
}

std::size_t LineFile::line_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return line_count_;
}

void CsvRow::separate() {
  if (!first_) {
    line_ += ',';
  }
  first_ = false;
}

CsvRow& CsvRow::text(const std::string& value) {
  separate();
  if (value.find_first_of(",\"\r\n") == std::string::npos) {
    line_ += value;
    return *this;
  }
  line_ += '"';
  for (char c : value) {
    if (c == '"') {
      line_ += '"';
    }
    line_ += c;
  }
  line_ += '"';
  return *this;
}

CsvRow& CsvRow::integer(std::int64_t value) {
  separate();
  line_ += std::to_string(value);
  return *this;
}

CsvRow& CsvRow::unsigned_integer(std::uint64_t value) {
  separate();
  line_ += std::to_string(value);
  return *this;
}

CsvRow& CsvRow::real(double value) {
  separate();
  line_ += format_real(value);
  return *this;
}

std::string format_real(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string hex_bytes(const std::uint8_t* data, std::size_t size_bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(size_bytes * 2);
  for (std::size_t i = 0; i < size_bytes; ++i) {
    hex += digits[data[i] >> 4];
    hex += digits[data[i] & 0x0f];
  }
  return hex;
}

std::string join(const std::vector<std::string>& parts, char separator) {
  std::string joined;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) {
      joined += separator;
    }
    joined += parts[i];
  }
  return joined;
}

std::int64_t realtime_now_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

}  // namespace ros2_probe
