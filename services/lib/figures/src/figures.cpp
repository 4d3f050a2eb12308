// Which figures a recording supports, and making them all.
#include <cmath>
#include <string>
#include <vector>

#include "common.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_figures/plot.hpp"
#include "ddsbot_recording_files/columns.hpp"

namespace ddsbot::plot {

namespace col = recording::column;
using detail::recorded;

namespace {

// A closed-loop run has a setpoint for most of its samples; an open-loop
// experiment may still have one at its very end, where the scenario's
// closing stop holds the wheels at 0 rad/s.
bool mostly_finite(const recording::Recording& recording, const std::string& name) {
  const detail::Column* column = recorded(recording, name);
  if (column == nullptr) return false;
  std::size_t finite = 0;
  for (double v : *column) finite += std::isfinite(v) ? 1u : 0u;
  return 2 * finite > column->size();
}

}  // namespace

Figures supported_figures(const recording::Recording& recording) {
  Figures figures;
  if (recorded(recording, col::kTime) == nullptr) return figures;
  bool setpoint = false;
  bool drive = false;  // a command or applied voltage beside a velocity
  bool step = false;   // an applied voltage that changes beside a velocity
  for (const core::Side side : core::kSides) {
    if (recorded(recording, col::wheel(side, col::kVelocity)) == nullptr) continue;
    const detail::Column* voltage = recorded(recording, col::wheel(side, col::kVoltage));
    setpoint |= mostly_finite(recording, col::wheel(side, col::kSetpoint));
    drive |= voltage != nullptr || recorded(recording, col::wheel(side, col::kCommand)) != nullptr;
    step |= voltage != nullptr && detail::varies(*voltage);
  }
  figures.closed_loop = setpoint && drive;
  figures.open_loop = !setpoint && step;
  figures.path = recorded(recording, col::kOdomX) != nullptr &&
                 recorded(recording, col::kOdomY) != nullptr &&
                 !detail::finite_rows({&recording.at(col::kTime), &recording.at(col::kOdomX),
                                       &recording.at(col::kOdomY)})
                      .empty();
  return figures;
}

std::vector<std::string> write_figures(const recording::Recording& recording,
                                       const std::string& dir, const Figures& which,
                                       const Options& options) {
  std::vector<std::string> files;
  const auto add = [&files](std::vector<std::string> more) {
    files.insert(files.end(), more.begin(), more.end());
  };
  if (which.open_loop) add(open_loop(recording, dir, options));
  if (which.closed_loop) add(closed_loop(recording, dir, options));
  if (which.path) {
    add(path(recording, dir, options));
    files.push_back(path_animation_gif(recording, dir, options));
    files.push_back(path_animation_html(recording, dir, options));
  }
  return files;
}

std::vector<std::string> write_figures(const recording::Recording& recording,
                                       const std::string& dir, const Options& options) {
  return write_figures(recording, dir, supported_figures(recording), options);
}

}  // namespace ddsbot::plot
