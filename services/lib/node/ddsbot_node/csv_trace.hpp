// A CSV file of one row per sample, written with round-trip precision so that
// two lockstep runs can be compared byte for byte.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <string>

namespace ddsbot {

class CsvTrace {
 public:
  // truncate: a new run's trace; append: a restarted service continues it
  // (the header is written only into an empty file).
  enum class Mode { truncate, append };

  CsvTrace() = default;  // disabled: row() does nothing
  // Throws std::runtime_error if the file cannot be created (start-up only).
  CsvTrace(const std::string& path, const std::string& header_line, Mode mode);
  ~CsvTrace();
  CsvTrace(CsvTrace&& other) noexcept;
  CsvTrace& operator=(CsvTrace&& other) noexcept;

  void row(std::initializer_list<double> values);

 private:
  std::FILE* file_ = nullptr;
};

// "" when dir is empty, else dir/name.csv (creating dir).
std::string trace_path(const std::string& dir, const std::string& name);

}  // namespace ddsbot
