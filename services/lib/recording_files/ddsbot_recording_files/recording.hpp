// A recorded run as a table of named columns, one row per wheel-state tick,
// and its two file forms: TSV (a header line, then tab-separated rows; MATLAB's
// and Octave's readmatrix/dlmread read it) and MAT v5 (through matio).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ddsbot::recording {

// Over which interval a row's voltage was applied. until_sample: during the
// tick that ends at the row's t (ddsbot's recordings: the wheel state says
// what it got). from_sample: from the row's t until the next row (the
// course's Arduino loop prints the speed over the last period beside the
// voltage it has just set). Read the one way, data of the other shows a
// spurious delay of one sample.
enum class VoltageApplied { until_sample, from_sample };
const char* to_string(VoltageApplied applied);  // "until-sample", "from-sample"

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

  // How the voltage column is meant, and how that was known (for sysid to
  // say): set by the readers, until_sample for a recording made here.
  VoltageApplied voltage_applied = VoltageApplied::until_sample;
  std::string voltage_applied_because = "a ddsbot recording";

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// Both write to PATH.tmp, then rename, so a reader never sees half a file.
void write_tsv(const Recording& recording, const std::string& path);
// `data` and `data_right` are N x 3 (t_s, voltage V, velocity rad/s) of the
// left and right wheel, as the course's stepData.mat; every column is also a
// variable of its own name (N x 1).
void write_mat(const Recording& recording, const std::string& path);

// By extension: .tsv (or .txt, .csv with tabs or commas) or .mat. A MAT file
// with only an N x 3 `data` (written by MATLAB, Octave or any other writer)
// gives t_s, left_voltage_v and left_velocity_rad_s; `data_right`, when
// present, the right wheel's. The voltage convention: ddsbot's MAT files say
// it (a `voltage_applied` string); a MAT `data` without it, or a text file of
// bare numbers, is the course's (from_sample); a file with ddsbot's column
// names is ddsbot's. Only regular files of at most kMaxRecordingBytes are
// read. Throws std::runtime_error naming the file.
Recording read_recording(const std::string& path);

// A recording larger than this is refused before it is read (a link to
// /dev/zero, a wrong file): 512 MiB, some 4 million rows of every column.
inline constexpr std::size_t kMaxRecordingBytes = std::size_t{512} << 20;

}  // namespace ddsbot::recording
