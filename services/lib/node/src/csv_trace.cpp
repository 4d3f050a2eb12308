#include "ddsbot_node/csv_trace.hpp"

#include <filesystem>
#include <stdexcept>
#include <utility>

namespace ddsbot {

CsvTrace::CsvTrace(const std::string& path, const std::string& header_line, Mode mode) {
  file_ = std::fopen(path.c_str(), mode == Mode::append ? "a" : "w");
  if (file_ == nullptr) throw std::runtime_error("cannot write trace file " + path);
  // At the end, 0 means the file is new or empty: it needs its header.
  std::fseek(file_, 0, SEEK_END);
  if (std::ftell(file_) == 0) std::fprintf(file_, "%s\n", header_line.c_str());
}

CsvTrace::~CsvTrace() {
  if (file_ != nullptr) std::fclose(file_);
}

CsvTrace::CsvTrace(CsvTrace&& other) noexcept : file_(std::exchange(other.file_, nullptr)) {}

CsvTrace& CsvTrace::operator=(CsvTrace&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = std::exchange(other.file_, nullptr);
  }
  return *this;
}

void CsvTrace::row(std::initializer_list<double> values) {
  if (file_ == nullptr) return;
  const char* separator = "";
  for (double value : values) {
    std::fprintf(file_, "%s%.17g", separator, value);
    separator = ",";
  }
  std::fputc('\n', file_);
}

std::string trace_path(const std::string& dir, const std::string& name) {
  if (dir.empty()) return "";
  std::filesystem::create_directories(dir);
  return (std::filesystem::path(dir) / (name + ".csv")).string();
}

}  // namespace ddsbot
