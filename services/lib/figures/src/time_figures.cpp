// open_loop.png and closed_loop.png: two stacked time plots sharing the time axis.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common.hpp"
#include "ddsbot_figures/envelope.hpp"
#include "ddsbot_core/side.hpp"
#include "ddsbot_figures/gnuplot.hpp"
#include "ddsbot_figures/plot.hpp"
#include "ddsbot_recording_files/columns.hpp"

namespace ddsbot::plot {

namespace {

using detail::Column;
using recording::Recording;
namespace col = recording::column;

struct Series {
  const Column* column;
  std::string title;
  std::string style;  // gnuplot's "with ..." and line properties
};

struct Colours {
  const char* measured;
  const char* model;
  const char* reference;
};
// Each wheel one hue: the noisy measurement lighter, the model darker and dashed.
Colours colours(core::Side side) {
  return side == core::Side::left ? Colours{"#5b9bd5", "#08306b", "#000000"}
                                  : Colours{"#f08c6e", "#7f0000", "#707070"};
}
constexpr const char* kBoth = "#303030";

std::string line(const char* colour, double width, int dash = 1, const char* with = "lines") {
  return std::string("with ") + with + " lw " + std::to_string(width) + " dt " +
         std::to_string(dash) + " lc rgb '" + colour + "'";
}

// One series per wheel, or one for both when the two are equal row by row.
void add_pair(std::vector<Series>& out, const std::vector<core::Side>& sides, const char* what,
              const std::string& label, const Recording& recording, const char* both_colour,
              double width, int dash, const char* with, bool use_model_colour = false,
              bool use_reference_colour = false) {
  std::vector<std::pair<core::Side, const Column*>> found;
  for (const core::Side side : sides) {
    if (const Column* c = detail::recorded(recording, col::wheel(side, what))) {
      found.emplace_back(side, c);
    }
  }
  if (found.size() == 2 && detail::same(*found[0].second, *found[1].second)) {
    out.push_back(
        {found[0].second, label + " (both wheels)", line(both_colour, width, dash, with)});
    return;
  }
  for (const auto& [side, column] : found) {
    const Colours c = colours(side);
    const char* colour =
        use_reference_colour ? c.reference : (use_model_colour ? c.model : c.measured);
    out.push_back(
        {column, std::string(core::name(side)) + " " + label, line(colour, width, dash, with)});
  }
}

std::vector<core::Side> wheels_with(const Recording& recording, const char* what) {
  std::vector<core::Side> sides;
  for (const core::Side side : core::kSides) {
    if (detail::recorded(recording, col::wheel(side, what)) != nullptr) sides.push_back(side);
  }
  return sides;
}

// The datablock (time, then every series) and the two stacked plots.
std::vector<std::string> stacked(const Recording& recording, const std::string& dir,
                                 const std::string& file, const std::string& figure_title,
                                 const std::vector<Series>& top, const std::string& top_label,
                                 const std::vector<Series>& bottom, const std::string& bottom_label,
                                 const Options& options) {
  const Column& t = detail::required(recording, col::kTime, file.c_str());
  std::vector<const Column*> columns{&t};
  for (const auto* panel : {&top, &bottom}) {
    for (const Series& s : *panel) columns.push_back(s.column);
  }
  double t0 = INFINITY;
  double t1 = -INFINITY;
  for (const double v : t) {
    if (!std::isfinite(v)) continue;
    t0 = std::min(t0, v);
    t1 = std::max(t1, v);
  }
  if (!(t1 > t0)) t1 = t0 + 1;

  const std::string heading = figure_title;
  const int title_lines = 1 + (options.subtitle.empty() ? 0 : 1);
  // Screen fractions: the title's lines above, the time axis's labels below,
  // the key to the right; both panels share the left and right edges.
  const double height = std::max(options.time_size.height, 200);
  const double top_edge = 1.0 - (20.0 + 22.0 * title_lines) / height;
  const double bottom_edge = 66.0 / height;
  const double gap = 16.0 / height;
  const double middle = (top_edge + bottom_edge) / 2;
  const double width = std::max(options.time_size.width, 200);
  const double left_edge = 80.0 / width;
  // The key sits in the right margin: as wide as its longest title (UTF-8
  // characters at about 9 px in 12 pt DejaVu Sans, plus the line sample).
  std::size_t longest = 0;
  for (const auto* panel : {&top, &bottom}) {
    for (const Series& s : *panel) {
      const auto chars = static_cast<std::size_t>(
          std::count_if(s.title.begin(), s.title.end(), [](char c) { return (c & 0xc0) != 0x80; }));
      longest = std::max(longest, chars);
    }
  }
  const double key_px = std::clamp(50.0 + 9.0 * static_cast<double>(longest), 140.0, width / 3);
  const double right_edge = 1.0 - key_px / width;

  std::string body;
  body += "set multiplot title " + detail::title(heading, {}, options) + " font ',14'\n";
  body += "set lmargin at screen " + number(left_edge) + "; set rmargin at screen " +
          number(right_edge) + "\n";
  body += "set xrange [" + number(t0) + ":" + number(t1) + "]\n";
  body += "set offsets 0, 0, graph 0.08, graph 0.08\n";
  int index = 2;
  const auto plot = [&](const std::vector<Series>& panel) {
    std::string command = "plot ";
    for (std::size_t i = 0; i < panel.size(); ++i) {
      if (i > 0) command += ", \\\n     ";
      command += "$data using 1:" + std::to_string(index++) + " " + panel[i].style + " title " +
                 quote(panel[i].title);
    }
    return command + "\n";
  };
  body += "set tmargin at screen " + number(top_edge) + "; set bmargin at screen " +
          number(middle + gap) + "\n";
  body += "set format x ''\nunset xlabel\nset ylabel " + quote(top_label) + "\n";
  body += plot(top);
  body += "set tmargin at screen " + number(middle - gap) + "; set bmargin at screen " +
          number(bottom_edge) + "\n";
  body += "set format x '%g'\nset xlabel 'time t [s]'\nset ylabel " + quote(bottom_label) + "\n";
  body += plot(bottom);
  body += "unset multiplot\n";
  // The data as the figure can show it: per pixel column of the plot area,
  // every series' extremes (a million rows once took 192 s).
  const auto plot_px = static_cast<std::size_t>(std::max(1.0, (right_edge - left_edge) * width));
  const std::vector<const Column*> drawn(columns.begin() + 1, columns.end());
  const std::vector<std::size_t> rows = envelope_rows(t, drawn, plot_px);
  return detail::render_static(dir, file, options.time_size,
                               detail::datablock("data", columns, rows), body, options);
}

}  // namespace

std::vector<std::string> open_loop(const Recording& recording, const std::string& dir,
                                   const Options& options) {
  const std::vector<core::Side> sides = wheels_with(recording, col::kVelocity);
  if (sides.empty()) {
    throw std::invalid_argument(
        "open_loop.png: the recording has no left_velocity_rad_s or right_velocity_rad_s values");
  }
  std::vector<Series> top;
  add_pair(top, sides, col::kVoltage, "applied", recording, kBoth, 2.0, 1, "lines");
  if (top.empty()) {
    throw std::invalid_argument(
        "open_loop.png: the recording has no voltage of the wheels "
        "with a velocity (<side>_voltage_v)");
  }
  std::vector<Series> bottom;
  for (const core::Side side : sides) {
    const Colours c = colours(side);
    const std::string name = core::name(side);
    bottom.push_back({&recording.at(col::wheel(side, col::kVelocity)), name + " measured",
                      line(c.measured, 1.2)});
  }
  for (const core::Side side : sides) {
    if (const Column* model = detail::recorded(recording, col::wheel(side, col::kModelVelocity))) {
      bottom.push_back(
          {model, std::string(core::name(side)) + " simulated", line(colours(side).model, 2.5, 2)});
    }
  }
  return stacked(recording, dir, "open_loop", "Open-loop step response: measured vs simulated", top,
                 "voltage [V]", bottom, "wheel velocity ω [rad/s]", options);
}

std::vector<std::string> closed_loop(const Recording& recording, const std::string& dir,
                                     const Options& options) {
  const std::vector<core::Side> sides = wheels_with(recording, col::kVelocity);
  if (sides.empty()) {
    throw std::invalid_argument(
        "closed_loop.png: the recording has no left_velocity_rad_s or right_velocity_rad_s "
        "values");
  }
  std::vector<Series> top;
  for (const core::Side side : sides) {
    top.push_back({&recording.at(col::wheel(side, col::kVelocity)),
                   std::string(core::name(side)) + " measured", line(colours(side).measured, 1.2)});
  }
  const std::size_t measured = top.size();
  add_pair(top, sides, col::kSetpoint, "desired", recording, "#000000", 1.6, 1, "steps", false,
           true);
  if (top.size() == measured) {
    throw std::invalid_argument(
        "closed_loop.png: the recording has no setpoint of the wheels "
        "with a velocity (<side>_setpoint_rad_s)");
  }
  add_pair(top, sides, col::kPredictedVelocity, "model", recording, kBoth, 2.5, 2, "lines", true);

  std::vector<Series> bottom;
  std::string bottom_label = "command voltage [V]";
  add_pair(bottom, sides, col::kCommand, "command", recording, kBoth, 1.5, 1, "steps", true);
  if (bottom.empty()) {
    bottom_label = "applied voltage [V]";
    add_pair(bottom, sides, col::kVoltage, "applied", recording, kBoth, 1.5, 1, "steps", true);
  }
  if (bottom.empty()) {
    throw std::invalid_argument(
        "closed_loop.png: the recording has no command or applied voltage (<side>_command_v, "
        "<side>_voltage_v)");
  }
  return stacked(recording, dir, "closed_loop",
                 "Closed-loop velocity: measured vs desired and model", top,
                 "wheel velocity ω [rad/s]", bottom, bottom_label, options);
}

}  // namespace ddsbot::plot
