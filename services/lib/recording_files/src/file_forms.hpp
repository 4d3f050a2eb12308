// The readers behind read_recording(), one per file form.
#pragma once

#include <string>

#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::recording {

Recording read_tsv(const std::string& path);
Recording read_mat(const std::string& path);

// ".mat", ".tsv", ...: lower case, with the dot; "" without one.
std::string lower_extension(const std::string& path);

}  // namespace ddsbot::recording

namespace ddsbot::recording {

// The writers write PATH.tmp; this renames it over PATH (atomic on one file
// system), or removes it and throws naming PATH.
void replace_with_tmp(const std::string& tmp_path, const std::string& path);

// The course's three columns (t, V, omega of one wheel) as this recording names them.
inline constexpr const char* kCourseColumns[3] = {"t_s", "left_voltage_v", "left_velocity_rad_s"};

}  // namespace ddsbot::recording
