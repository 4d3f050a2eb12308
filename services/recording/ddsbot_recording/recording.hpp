// A recorded run as a table of named columns, one row per wheel-state tick,
// and its two file forms: TSV (a header line, then tab-separated rows; MATLAB's
// and Octave's readmatrix/dlmread read it) and MAT v5 (through matio).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ddsbot::recording {

// Column names carry their unit: t_s, left_voltage_v, ... (see columns.hpp).
// A value that was not recorded (no ground truth on hardware) is NaN.
class Recording {
 public:
  void add(std::string name, std::vector<double> values);        // throws if the length differs
  const std::vector<double>* find(std::string_view name) const;  // null when absent
  const std::vector<double>& at(std::string_view name) const;    // throws when absent

  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::vector<double>>& columns() const { return columns_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// Both write to PATH.tmp, then rename, so a reader never sees half a file.
void write_tsv(const Recording& recording, const std::string& path);
// `data` and `data_right` are N x 3 (t_s, voltage V, velocity rad/s) of the
// left and right wheel, as the seed's stepData.mat; every column is also a
// variable of its own name (N x 1).
void write_mat(const Recording& recording, const std::string& path);

// By extension: .tsv (or .txt, .csv with tabs or commas) or .mat. A MAT file
// with only an N x 3 `data` (written by MATLAB, Octave or any other writer)
// gives t_s, left_voltage_v and left_velocity_rad_s; `data_right`, when
// present, the right wheel's. Throws std::runtime_error naming the file.
Recording read_recording(const std::string& path);

}  // namespace ddsbot::recording
