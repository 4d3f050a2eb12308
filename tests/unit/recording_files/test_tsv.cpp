// TSV recordings: an exact round trip, the course's header-less three columns,
// and errors that name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "ddsbot_recording_files/recording.hpp"
#include "test_files.hpp"

namespace ddsbot::testing {
namespace {

using recording::Recording;

// Values whose shortest decimal form is long or special: 0.1 and 1/3 are not
// binary fractions, 5e-324 is the smallest subnormal, -0.0 keeps its sign.
Recording awkward_recording() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Recording r;
  r.add("t_s", {0.0, 0.01, 0.02, 0.03, 0.04, 0.05});
  r.add("left_voltage_v", {0.1, 1.0 / 3.0, -2.9976470588235293, 5e-324, -0.0, 1e300});
  r.add("truth_x_m", {nan, nan, 0.123456789012345678, inf, -inf, 2.0 / 7.0});
  return r;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Tsv, RoundTripIsExactWithNaNAndInfinities) {
  const std::string path = fresh_dir("tsv_round_trip") + "/run.tsv";
  const Recording written = awkward_recording();
  recording::write_tsv(written, path);
  const Recording read = recording::read_recording(path);
  ASSERT_EQ(read.names(), written.names());
  for (std::size_t c = 0; c < written.names().size(); ++c) {
    expect_same_bits(written.columns()[c], read.columns()[c], written.names()[c]);
  }
}

TEST(Tsv, WritesTabsAndMatlabSpellingsAndLeavesNoTmpFile) {
  const std::string path = fresh_dir("tsv_text") + "/run.tsv";
  recording::write_tsv(awkward_recording(), path);
  recording::write_tsv(awkward_recording(), path);  // over an existing file
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::ifstream in(path);
  std::string header, first, fourth;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, fourth);
  std::getline(in, fourth);
  std::getline(in, fourth);
  EXPECT_EQ(header, "t_s\tleft_voltage_v\ttruth_x_m");
  // Shortest exact forms: 0.1 stays "0.1", not 0.10000000000000001.
  EXPECT_EQ(first, "0\t0.1\tNaN");
  EXPECT_EQ(fourth, "0.03\t5e-324\tInf");
}

TEST(Tsv, HeaderlessThreeColumnsAreTheCoursesSerialMonitorCopy) {
  // Course §3.3 prints time, voltage and velocity, tab-separated, no header.
  const std::string path = fresh_dir("tsv_seed") + "/step.txt";
  write_text(path, "0\t0\t0\n0.01\t2.9976\t0.19635\n0.02\t2.9976\t0.589\n");
  const Recording r = recording::read_recording(path);
  ASSERT_EQ(r.names(), (std::vector<std::string>{"t_s", "left_voltage_v", "left_velocity_rad_s"}));
  EXPECT_EQ(r.rows(), 3u);
  EXPECT_EQ(r.at("left_velocity_rad_s")[2], 0.589);
  // The course's loop prints the voltage it has just set.
  EXPECT_EQ(r.voltage_applied, recording::VoltageApplied::from_sample);
  // With ddsbot's header, ddsbot's convention.
  const std::string ours = fresh_dir("tsv_ours") + "/run.tsv";
  recording::write_tsv(r, ours);
  EXPECT_EQ(recording::read_recording(ours).voltage_applied,
            recording::VoltageApplied::until_sample);
}

TEST(Tsv, CommasAndCarriageReturnsAreRead) {
  const std::string path = fresh_dir("tsv_csv") + "/run.csv";
  write_text(path, "t_s,left_voltage_v\r\n0,1.5\r\n0.01,NaN\r\n");
  const Recording r = recording::read_recording(path);
  EXPECT_EQ(r.at("left_voltage_v")[0], 1.5);
  EXPECT_TRUE(std::isnan(r.at("left_voltage_v")[1]));
}

// The message must name the file, and for a bad row its line.
void expect_error(const std::string& path, const std::string& fragment) {
  try {
    recording::read_recording(path);
    ADD_FAILURE() << "no error reading " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Tsv, ErrorsNameTheFile) {
  const std::string dir = fresh_dir("tsv_errors");
  expect_error(dir + "/missing.tsv", "no such file");
  write_text(dir + "/short_row.tsv", "t_s\tleft_voltage_v\n0\t1\n0.01\n");
  expect_error(dir + "/short_row.tsv", ":3: 1 fields, the header has 2");
  write_text(dir + "/word.tsv", "t_s\tleft_voltage_v\n0\tfast\n");
  expect_error(dir + "/word.tsv", "'fast' is not a number");
  write_text(dir + "/empty.tsv", "");
  expect_error(dir + "/empty.tsv", "empty");
  write_text(dir + "/two.tsv", "1\t2\n");
  expect_error(dir + "/two.tsv", "3 columns");
  write_text(dir + "/run.xlsx", "PK");
  expect_error(dir + "/run.xlsx", "unknown recording type");
}

TEST(Recording, OnlyRegularFilesOfBoundedSizeAreRead) {
  // A link to /dev/zero once took sysid to 8.4 GB of memory in 30 s.
  const std::string dir = fresh_dir("recording_bounded");
  std::filesystem::create_symlink("/dev/zero", dir + "/zero.tsv");
  expect_error(dir + "/zero.tsv", "is not a regular file");
  expect_error(dir, "is a folder; give the recording in it, such as");
  // A sparse file just above the bound: refused before a byte is read.
  const std::string big = dir + "/big.tsv";
  write_text(big, "");
  std::filesystem::resize_file(big, recording::kMaxRecordingBytes + 1);
  expect_error(big, "a recording may have at most 512 MiB");
  std::filesystem::remove_all(dir);
}

TEST(Recording, RefusesColumnsOfAnotherLengthOrName) {
  Recording r;
  r.add("t_s", {0.0, 0.01});
  EXPECT_THROW(r.add("v", {1.0}), std::invalid_argument);
  EXPECT_THROW(r.add("t_s", {1.0, 2.0}), std::invalid_argument);
  EXPECT_EQ(r.find("v"), nullptr);
  EXPECT_THROW(r.at("v"), std::out_of_range);
}

}  // namespace
}  // namespace ddsbot::testing
