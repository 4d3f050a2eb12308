// What the figures share: column lookups, datablocks, terminals, output files.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_figures/plot.hpp"
#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::plot::detail {

using recording::Recording;
using Column = std::vector<double>;

// The column when it holds at least one number; null when absent or all NaN.
const Column* recorded(const Recording& recording, const std::string& name);
// Throws std::invalid_argument "<figure>: the recording has no <name> column".
const Column& required(const Recording& recording, const std::string& name, const char* figure);
// Two finite values that differ.
bool varies(const Column& column);
// Equal row by row, NaN equal to NaN: one line drawn for both wheels.
bool same(const Column& a, const Column& b);

// "$name << EOD", one row per index in `rows` (all rows when empty), "EOD".
std::string datablock(const std::string& name, const std::vector<const Column*>& columns,
                      const std::vector<std::size_t>& rows = {});
// The rows where every one of `columns` is finite.
std::vector<std::size_t> finite_rows(const std::vector<const Column*>& columns);

// The title as a gnuplot string expression: the figure's line, then any extra
// lines (the options' subtitle last), each escaped.
std::string title(const std::string& main, std::vector<std::string> lines, const Options& options);

// The look every figure shares (font, grid, key), after a terminal is set.
std::string style();
std::string png_terminal(Size size);
std::string svg_terminal(Size size);
std::string gif_terminal(Size size, int delay_cs);

// The figure's files: each is written as PATH.tmp and renamed by commit(), or
// removed if commit() is never reached.
class Outputs {
 public:
  explicit Outputs(const std::string& dir);  // creates the directory
  ~Outputs();
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;

  // The temporary path to hand to gnuplot's `set output`.
  std::string add(const std::string& file_name);
  std::vector<std::string> commit();

 private:
  std::string dir_;
  std::vector<std::string> finals_;
  bool committed_ = false;
};

// Writes `body` (everything after the terminal) once to FILE.png and, when
// options.svg, again to FILE.svg, in one gnuplot run.
std::vector<std::string> render_static(const std::string& dir, const std::string& file, Size size,
                                       const std::string& data, const std::string& body,
                                       const Options& options);

// Pose samples for the path figures.
struct Track {
  std::vector<double> t, x, y, phi;
  bool empty() const { return x.empty(); }
};
// The rows with a finite x and y: odometry (throws when there is none) or
// ground truth (empty when all NaN). A missing or NaN phi reads as 0.
Track odometry_track(const Recording& recording, const char* figure);
Track truth_track(const Recording& recording);
// Another estimate of the run's path (plot --compare); empty when absent.
Track compared_track(const Recording& recording);

struct Bounds {
  double x0, x1, y0, y1;
};
// Around both tracks and the robot at any pose, padded, never degenerate.
Bounds path_bounds(const Track& odometry, const Track& truth, const RobotOutline& robot);

// The robot's outline at a pose: body pentagon, then the two wheels, each a
// closed polygon (first vertex repeated).
struct Polygon {
  std::vector<double> x, y;
};
std::vector<Polygon> robot_outline(const RobotOutline& robot, double x, double y, double phi);

// "final error: position ..., heading ..." at the last row with both odometry
// and ground truth; empty without ground truth.
std::string final_error(const Recording& recording);

}  // namespace ddsbot::plot::detail
