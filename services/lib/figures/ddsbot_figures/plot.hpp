// The course's figures from a recorded run (course §3.3-3.5 and 4.2): the open-loop
// step response against the model, the closed-loop step against its setpoint,
// the x-y path and the localization animation.
//
// Each figure function draws what it is given and throws std::invalid_argument
// when the recording lacks the columns it needs; which figures a recording
// supports is decided apart, by supported_figures(). Drawing is done by gnuplot
// (see gnuplot.hpp); a gnuplot that is missing or fails is a std::runtime_error
// naming the figure. Files are written as NAME.tmp and renamed, so a reader
// never sees half an image; the directory is created when missing.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "ddsbot_recording_files/recording.hpp"

namespace ddsbot::plot {

struct Size {
  int width;
  int height;
};

// The animation's robot, as the course's §4.2: a pentagon body pointing along φ
// with a wheel on each side. (x, y) is the middle of the axle.
struct RobotOutline {
  double wheel_base_m = 0.20;  // between the tyres' contact lines (robot.yaml)
  double length_m = 0.24;      // body, nose to tail
  double wheel_radius_m = 0.035;
  double tyre_width_m = 0.02;
};

struct Options {
  Size time_size{1000, 700};      // open_loop, closed_loop
  Size path_size{1000, 800};      // path
  Size animation_size{800, 700};  // path.gif and path.html's canvas
  bool svg = true;                // an SVG beside each PNG
  std::string subtitle;           // a second title line: run id, model constants, ...
  std::string compared_title = "compared odometry";  // the key of plot --compare's path
  RobotOutline robot;
  int gif_max_frames = 150;
  double gif_fps = 25;          // the GIF plays at this rate, faster than real time when capped
  int html_max_samples = 2000;  // per series embedded in path.html
  std::string gnuplot = "gnuplot";
  std::ostream* progress = nullptr;  // path.gif's progress, when it takes longer than a second
};

// Each returns the files written (PNG first, then SVG).
//
// Course §3.3: top, the applied voltage <side>_voltage_v; bottom, the measured
// <side>_velocity_rad_s and, when present, the model's <side>_model_velocity_rad_s;
// for each wheel with a velocity.
std::vector<std::string> open_loop(const recording::Recording& recording, const std::string& dir,
                                   const Options& options = {});
// Course §3.5: top, measured velocity, setpoint <side>_setpoint_rad_s and, when present,
// the model's <side>_predicted_velocity_rad_s; bottom, <side>_command_v (or the applied
// voltage without it).
std::vector<std::string> closed_loop(const recording::Recording& recording, const std::string& dir,
                                     const Options& options = {});
// x-y path: odometry, and ground truth unless it is all NaN (hardware); equal
// axis scales, start and end marked, the robot's outline at the end.
std::vector<std::string> path(const recording::Recording& recording, const std::string& dir,
                              const Options& options = {});
// Course §4.2 as path.gif: the robot moving along the odometry's (t, x, y, φ),
// with its trail and the truth path faint.
std::string path_animation_gif(const recording::Recording& recording, const std::string& dir,
                               const Options& options = {});
// Course §4.2 as path.html: one self-contained file (no network, works from
// file://) with the data inline, a canvas, play/pause, a time slider.
std::string path_animation_html(const recording::Recording& recording, const std::string& dir,
                                const Options& options = {});

// What a recording supports: the deciding, kept apart from the plotting.
struct Figures {
  bool open_loop = false;    // a voltage that varies, a velocity, and no setpoint
  bool closed_loop = false;  // a setpoint and a velocity
  bool path = false;         // odometry x and y: path, path.gif, path.html
};
Figures supported_figures(const recording::Recording& recording);

// Every figure `which` asks for; the files written, in order.
std::vector<std::string> write_figures(const recording::Recording& recording,
                                       const std::string& dir, const Figures& which,
                                       const Options& options = {});
// Every figure the recording supports.
std::vector<std::string> write_figures(const recording::Recording& recording,
                                       const std::string& dir, const Options& options = {});

}  // namespace ddsbot::plot
