// TSV: a header line of column names, then one tab-separated row per tick.
// Numbers are written shortest-exact (std::to_chars), so reading gives the
// same doubles back; to_chars and from_chars also ignore the C locale, which
// would otherwise turn the decimal point into a comma on some machines.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "file_forms.hpp"

namespace ddsbot::recording {

namespace {

// MATLAB's and Octave's spellings, which their readers accept.
void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "NaN";
  } else if (std::isinf(value)) {
    out += value > 0 ? "Inf" : "-Inf";
  } else {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    out.append(text, result.ptr);
  }
}

std::string trim(const std::string& text) {
  const char* const space = " \t\r\n";
  const std::size_t first = text.find_first_not_of(space);
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(space) - first + 1);
}

// Tabs (this writer, the course's serial monitor), commas (spreadsheets) or runs
// of spaces (other terminal programs), judged from the first line.
enum class Separator { tab, comma, spaces };

Separator separator_of(const std::string& line) {
  if (line.find('\t') != std::string::npos) return Separator::tab;
  if (line.find(',') != std::string::npos) return Separator::comma;
  return Separator::spaces;
}

std::vector<std::string> split(const std::string& line, Separator separator) {
  std::vector<std::string> fields;
  if (separator == Separator::spaces) {
    std::size_t at = 0;
    while ((at = line.find_first_not_of(" \r", at)) != std::string::npos) {
      const std::size_t end = line.find_first_of(" \r", at);
      fields.push_back(line.substr(at, end - at));
      at = end;
    }
    return fields;
  }
  const char sep = separator == Separator::tab ? '\t' : ',';
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    fields.push_back(trim(line.substr(start, end - start)));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

// from_chars takes "nan", "inf" and "infinity" in any case, but no leading '+'.
bool parse_number(const std::string& field, double& value) {
  const char* begin = field.data();
  const char* const end = begin + field.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool all_numbers(const std::vector<std::string>& fields) {
  double ignored = 0.0;
  for (const std::string& field : fields) {
    if (!parse_number(field, ignored)) return false;
  }
  return !fields.empty();
}

bool skipped(const std::string& line) {
  const std::string text = trim(line);
  return text.empty() || text[0] == '#';
}

}  // namespace

void write_tsv(const Recording& recording, const std::string& path) {
  const std::string tmp_path = path + ".tmp";
  std::FILE* file = std::fopen(tmp_path.c_str(), "w");
  if (file == nullptr) throw std::runtime_error(path + ": cannot write " + tmp_path);
  std::string line;
  const auto& names = recording.names();
  for (std::size_t c = 0; c < names.size(); ++c) line += (c ? "\t" : "") + names[c];
  line += '\n';
  bool ok = std::fputs(line.c_str(), file) >= 0;
  const auto& columns = recording.columns();
  for (std::size_t r = 0; ok && r < recording.rows(); ++r) {
    line.clear();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) line += '\t';
      append_number(line, columns[c][r]);
    }
    line += '\n';
    ok = std::fputs(line.c_str(), file) >= 0;
  }
  ok = std::fclose(file) == 0 && ok;
  if (!ok) {
    std::remove(tmp_path.c_str());
    throw std::runtime_error(path + ": writing " + tmp_path + " failed (disk full?)");
  }
  replace_with_tmp(tmp_path, path);
}

Recording read_tsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open the recording (" + std::strerror(errno) + ")");
  }
  std::string line;
  int line_number = 0;
  bool found_header = false;
  while (!found_header && std::getline(in, line)) {
    ++line_number;
    found_header = !skipped(line);
  }
  if (!found_header) throw std::runtime_error(path + ": the recording is empty");
  const Separator separator = separator_of(line);
  std::vector<std::string> names = split(line, separator);
  std::vector<std::vector<double>> columns(names.size());
  std::vector<std::string> first_row;
  if (all_numbers(names)) {
    // No header: the course's serial monitor prints t, V and omega, tab-separated.
    if (names.size() != 3) {
      throw std::runtime_error(path +
                               ": line 1 is numbers, not a header of column names; a file "
                               "without a header must have the serial monitor's 3 columns (t, V, omega), "
                               "this one has " +
                               std::to_string(names.size()));
    }
    first_row = names;
    names.assign(std::begin(kCourseColumns), std::end(kCourseColumns));
  }
  Recording recording;
  if (!first_row.empty()) {
    recording.voltage_applied = VoltageApplied::from_sample;
    recording.voltage_applied_because =
        "three bare columns, as the course's serial monitor prints the voltage it just set";
  } else {
    recording.voltage_applied_because = "ddsbot's column names";
  }
  const auto take_row = [&](const std::vector<std::string>& fields) {
    if (fields.size() != names.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " +
                               std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(names.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double value = 0.0;
      if (!parse_number(fields[c], value)) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": column '" +
                                 names[c] + "': '" + fields[c] + "' is not a number");
      }
      columns[c].push_back(value);
    }
  };
  if (!first_row.empty()) take_row(first_row);
  while (std::getline(in, line)) {
    ++line_number;
    if (!skipped(line)) take_row(split(line, separator));
  }
  try {
    for (std::size_t c = 0; c < names.size(); ++c) recording.add(names[c], std::move(columns[c]));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return recording;
}

void replace_with_tmp(const std::string& tmp_path, const std::string& path) {
  if (std::rename(tmp_path.c_str(), path.c_str()) != 0) {
    std::remove(tmp_path.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp_path + " to it");
  }
}

}  // namespace ddsbot::recording
