// MAT v5 recordings: an exact round trip, the course's `data` layout both ways
// (ours read by a MATLAB-style reader, MATLAB's read by us), and errors.
#include <gtest/gtest.h>
#include <matio.h>

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "ddsbot_recording_files/columns.hpp"
#include "ddsbot_recording_files/recording.hpp"
#include "test_files.hpp"

namespace ddsbot::testing {
namespace {

using recording::Recording;
namespace col = recording::column;

Recording two_wheel_recording() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Recording r;
  r.add(col::kTime, {0.0, 0.01, 0.02, 0.03});
  r.add(col::wheel(core::Side::left, col::kVoltage), {0.0, 2.9976470588235293, 0.1, -0.0});
  r.add(col::wheel(core::Side::left, col::kVelocity),
        {0.0, 0.19634954084936207, 1.0 / 3.0, 5e-324});
  r.add(col::wheel(core::Side::right, col::kVoltage), {0.0, 1.0, 2.0, 3.0});
  r.add(col::wheel(core::Side::right, col::kVelocity), {4.0, 5.0, 6.0, 7.0});
  r.add(col::kTruthX, {nan, nan, 1e-300, 2.0 / 7.0});
  return r;
}

// A matrix as MATLAB's save() stores it: double, column-major.
void write_matrix(const std::string& path, const char* name, std::size_t rows, std::size_t cols,
                  std::vector<double> column_major) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  std::size_t dims[2] = {rows, cols};
  matvar_t* var = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column_major.data(), 0);
  ASSERT_NE(var, nullptr);
  EXPECT_EQ(Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(var);
  Mat_Close(mat);
}

TEST(Mat, RoundTripIsExactWithNaN) {
  const std::string path = fresh_dir("mat_round_trip") + "/run.mat";
  const Recording written = two_wheel_recording();
  recording::write_mat(written, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const Recording read = recording::read_recording(path);
  ASSERT_EQ(read.names(), written.names());
  for (std::size_t c = 0; c < written.names().size(); ++c) {
    expect_same_bits(written.columns()[c], read.columns()[c], written.names()[c]);
  }
}

TEST(Mat, DataAndDataRightAreNByThreeAsTheCoursesStepData) {
  const std::string path = fresh_dir("mat_layout") + "/run.mat";
  const Recording written = two_wheel_recording();
  recording::write_mat(written, path);
  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  const std::pair<const char*, core::Side> matrices[] = {{"data", core::Side::left},
                                                         {"data_right", core::Side::right}};
  for (const auto& [name, side] : matrices) {
    matvar_t* var = Mat_VarRead(mat, name);
    ASSERT_NE(var, nullptr) << name;
    ASSERT_EQ(var->rank, 2);
    EXPECT_EQ(var->dims[0], 4u);
    EXPECT_EQ(var->dims[1], 3u);
    ASSERT_EQ(var->class_type, MAT_C_DOUBLE);
    // MATLAB's data(:,1), data(:,2), data(:,3): column-major storage.
    const double* data = static_cast<const double*>(var->data);
    std::vector<double> t(data, data + 4), v(data + 4, data + 8), w(data + 8, data + 12);
    expect_same_bits(written.at(col::kTime), t, std::string(name) + " t");
    expect_same_bits(written.at(col::wheel(side, col::kVoltage)), v, std::string(name) + " V");
    expect_same_bits(written.at(col::wheel(side, col::kVelocity)), w, std::string(name) + " w");
    Mat_VarFree(var);
  }
  Mat_Close(mat);
}

TEST(Mat, MatlabsDataMatrixAloneIsTheLeftWheel) {
  // What save('stepData.mat','data') writes after pasting the serial
  // monitor's three columns: rows (t, V, omega), stored column by column.
  const std::string path = fresh_dir("mat_seed") + "/stepData.mat";
  write_matrix(path, "data", 3, 3, {0.0, 0.01, 0.02, 0.0, 3.0, 3.0, 0.0, 0.25, 0.5});
  const Recording r = recording::read_recording(path);
  ASSERT_EQ(r.names(), (std::vector<std::string>{"t_s", "left_voltage_v", "left_velocity_rad_s"}));
  EXPECT_EQ(r.at("t_s"), (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(r.at("left_voltage_v"), (std::vector<double>{0.0, 3.0, 3.0}));
  EXPECT_EQ(r.at("left_velocity_rad_s"), (std::vector<double>{0.0, 0.25, 0.5}));
  // Without ddsbot's mark, the course's convention: the voltage just set.
  EXPECT_EQ(r.voltage_applied, recording::VoltageApplied::from_sample);
}

TEST(Mat, OurFilesSayHowTheVoltageIsMeant) {
  const std::string dir = fresh_dir("mat_convention");
  Recording r = two_wheel_recording();
  recording::write_mat(r, dir + "/ours.mat");
  // A string variable MATLAB shows as 'until-sample'.
  mat_t* mat = Mat_Open((dir + "/ours.mat").c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* var = Mat_VarRead(mat, "voltage_applied");
  ASSERT_NE(var, nullptr);
  EXPECT_EQ(var->class_type, MAT_C_CHAR);
  EXPECT_EQ(std::string(static_cast<const char*>(var->data), var->dims[1]), "until-sample");
  Mat_VarFree(var);
  Mat_Close(mat);
  EXPECT_EQ(recording::read_recording(dir + "/ours.mat").voltage_applied,
            recording::VoltageApplied::until_sample);
  // Converted from the course's data, it says so, and reads back so.
  r.voltage_applied = recording::VoltageApplied::from_sample;
  recording::write_mat(r, dir + "/converted.mat");
  EXPECT_EQ(recording::read_recording(dir + "/converted.mat").voltage_applied,
            recording::VoltageApplied::from_sample);
  std::filesystem::remove_all(dir);
}

void expect_error(const std::string& path, const std::string& fragment) {
  try {
    recording::read_recording(path);
    ADD_FAILURE() << "no error reading " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Mat, ErrorsNameTheFile) {
  const std::string dir = fresh_dir("mat_errors");
  expect_error(dir + "/missing.mat", "no such file");
  // Transposed: 3 x 4 is what data' would save.
  write_matrix(dir + "/transposed.mat", "data", 3, 4, std::vector<double>(12, 1.0));
  expect_error(dir + "/transposed.mat", "is 3 x 4, expected N x 3");
  write_matrix(dir + "/other.mat", "x", 4, 1, std::vector<double>(4, 1.0));
  expect_error(dir + "/other.mat", "no recording in it");
}

TEST(Mat, RefusesColumnNamesMatlabCannotHold) {
  Recording r;
  r.add("t_s", {0.0});
  r.add("2nd", {1.0});
  const std::string path = fresh_dir("mat_names") + "/run.mat";
  EXPECT_THROW(recording::write_mat(r, path), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

}  // namespace
}  // namespace ddsbot::testing
