// path.png and path.gif: the x-y plane at equal scales.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "common.hpp"
#include "ddsbot_figures/gnuplot.hpp"
#include "ddsbot_figures/plot.hpp"

namespace ddsbot::plot {

namespace {

using detail::Bounds;
using detail::Polygon;
using detail::Track;
using recording::Recording;

constexpr const char* kOdometry = "#1f77b4";
constexpr const char* kTruth = "#b4b4b4";
constexpr const char* kCompared = "#ff7f0e";

std::string polygon_object(int id, const Polygon& polygon, const std::string& look) {
  std::string out = "set object " + std::to_string(id) + " polygon";
  for (std::size_t i = 0; i < polygon.x.size(); ++i) {
    out += (i == 0 ? " from " : " to ") + number(polygon.x[i]) + "," + number(polygon.y[i]);
  }
  return out + " " + look + "\n";
}

enum class Key { right, below };

// Margins fixed in pixels (title above, axis labels left and below, the key to
// the right or in one row under the axis), and the ranges widened so that one
// metre is as long on x as on y and the plot fills its area.
std::string plane(Size size, int title_lines, Bounds b, Key key) {
  const double width = std::max(size.width, 200);
  const double height = std::max(size.height, 200);
  const double left = 85;
  const double right = key == Key::right ? 200 : 25;
  const double top = 22.0 + 21.0 * title_lines;
  const double bottom = key == Key::right ? 60 : 82;
  const double area_w = width - left - right;
  const double area_h = height - top - bottom;
  const double span_x = b.x1 - b.x0;
  const double span_y = b.y1 - b.y0;
  // metres per pixel: the larger need wins, the other range grows about its middle.
  const double scale = std::max(span_x / area_w, span_y / area_h);
  const double mx = (b.x0 + b.x1) / 2;
  const double my = (b.y0 + b.y1) / 2;
  b = {mx - scale * area_w / 2, mx + scale * area_w / 2, my - scale * area_h / 2,
       my + scale * area_h / 2};
  std::string out;
  out += "set lmargin at screen " + number(left / width) + "; set rmargin at screen " +
         number(1 - right / width) + "\n";
  out += "set tmargin at screen " + number(1 - top / height) + "; set bmargin at screen " +
         number(bottom / height) + "\n";
  out += "set xrange [" + number(b.x0) + ":" + number(b.x1) + "]\n";
  out += "set yrange [" + number(b.y0) + ":" + number(b.y1) + "]\n";
  out += "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  if (key == Key::below) {
    out += "set key at screen 0.5, screen " + number(8 / height) +
           " center bottom horizontal maxrows 1\n";
  }
  return out;
}

std::string xy_block(const std::string& name, const Track& track) {
  return detail::datablock(name, {&track.x, &track.y});
}

// Poses drawn in path.png: ten per pixel of its width and more.
constexpr std::size_t kPathPoints = 20000;

// Every stride-th sample and the last: a GIF frame's cost grows with the
// number of segments drawn (thick lines especially), its look does not.
Track thin(const Track& track, std::size_t max_points) {
  const std::size_t n = track.x.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + max_points - 1) / max_points);
  Track out;
  for (std::size_t i = 0; i < n; i += stride) {
    out.t.push_back(track.t[i]);
    out.x.push_back(track.x[i]);
    out.y.push_back(track.y[i]);
    out.phi.push_back(track.phi[i]);
  }
  if (n > 0 && (n - 1) % stride != 0) {
    out.t.push_back(track.t.back());
    out.x.push_back(track.x.back());
    out.y.push_back(track.y.back());
    out.phi.push_back(track.phi.back());
  }
  return out;
}
constexpr std::size_t kGifPathPoints = 400;

int title_lines(const std::vector<std::string>& lines, const Options& options) {
  int n = 1;
  for (const std::string& line : lines) n += line.empty() ? 0 : 1;
  return n + (options.subtitle.empty() ? 0 : 1);
}

}  // namespace

std::vector<std::string> path(const Recording& recording, const std::string& dir,
                              const Options& options) {
  const Track odometry = detail::odometry_track(recording, "path.png");
  const Track truth = detail::truth_track(recording);
  // Another estimate of the same run (plot --compare), when given.
  const Track compared = detail::compared_track(recording);
  const std::string error = detail::final_error(recording);
  const std::string heading =
      truth.empty() ? "Path: odometry (no ground truth)" : "Path: odometry vs ground truth";

  // A path is smooth at the figure's scale: every stride-th pose (and the
  // last) draws the same line as all of a million.
  std::string data = xy_block("odom", thin(odometry, kPathPoints));
  if (!truth.empty()) data += xy_block("truth", thin(truth, kPathPoints));
  if (!compared.empty()) data += xy_block("compared", thin(compared, kPathPoints));
  data +=
      "$start << EOD\n" + number(odometry.x.front()) + " " + number(odometry.y.front()) + "\nEOD\n";
  data += "$end << EOD\n" + number(odometry.x.back()) + " " + number(odometry.y.back()) + "\nEOD\n";
  if (!truth.empty()) {
    data +=
        "$truth_end << EOD\n" + number(truth.x.back()) + " " + number(truth.y.back()) + "\nEOD\n";
  }

  std::string body = "set title " + detail::title(heading, {error}, options) + "\n";
  body += plane(options.path_size, title_lines({error}, options),
                detail::path_bounds(odometry, truth, options.robot), Key::right);
  // The robot at the end, drawn faintly, for scale and heading.
  const std::vector<Polygon> outline = detail::robot_outline(
      options.robot, odometry.x.back(), odometry.y.back(), odometry.phi.back());
  for (std::size_t i = 0; i < outline.size(); ++i) {
    body += polygon_object(static_cast<int>(i) + 1, outline[i],
                           "fillstyle empty border lc rgb '#909090' lw 1.2 dt 2 back");
  }
  std::string plot = "plot ";
  if (!truth.empty()) {
    plot += "$truth using 1:2 with lines lw 6 lc rgb '" + std::string(kTruth) +
            "' title 'ground truth', \\\n     ";
  }
  plot += "$odom using 1:2 with lines lw 2 lc rgb '" + std::string(kOdometry) +
          "' title 'odometry', \\\n";
  if (!compared.empty()) {
    plot += "     $compared using 1:2 with lines lw 2 dt 2 lc rgb '" + std::string(kCompared) +
            "' title " + quote(options.compared_title) + ", \\\n";
  }
  // A ring, a dot and a cross: all three stay visible on a closed path.
  plot +=
      "     $start using 1:2 with points pt 6 ps 3.2 lw 2.5 lc rgb '#2ca02c' title 'start', \\\n";
  plot += "     $end using 1:2 with points pt 7 ps 1.8 lc rgb '#d62728' title 'end (odometry)'";
  if (!truth.empty()) {
    plot +=
        ", \\\n     $truth_end using 1:2 with points pt 2 ps 2.5 lw 2 lc rgb '#404040' "
        "title 'end (truth)'";
  }
  plot += ", \\\n     keyentry with lines lw 1.2 dt 2 lc rgb '#909090' title 'robot at the end'\n";
  body += plot;
  return detail::render_static(dir, "path", options.path_size, data, body, options);
}

std::string path_animation_gif(const Recording& recording, const std::string& dir,
                               const Options& options) {
  const Track odometry = detail::odometry_track(recording, "path.gif");
  const Track truth = detail::truth_track(recording);
  const double fps = options.gif_fps > 0 ? options.gif_fps : 25;
  const double t0 = odometry.t.front();
  const double t1 = odometry.t.back();
  const double wanted = std::floor((t1 - t0) * fps + 0.5) + 1;  // both ends
  const int frames = static_cast<int>(
      std::clamp(wanted, 2.0, static_cast<double>(std::max(options.gif_max_frames, 2))));
  const int delay_cs = std::max(2, static_cast<int>(std::lround(100 / fps)));
  const double speed = (t1 - t0) / (frames - 1) * (100.0 / delay_cs);

  detail::Outputs outputs(dir);
  const std::string file = outputs.add("path.gif");
  Gnuplot gnuplot("path.gif", options.gnuplot);
  const Track trail = thin(odometry, kGifPathPoints);
  std::string setup = xy_block("odom", trail);
  if (!truth.empty()) setup += xy_block("truth", thin(truth, kGifPathPoints));
  setup += detail::gif_terminal(options.animation_size, delay_cs) + detail::style();
  setup += "set output " + quote(file) + "\n";
  char line[96];
  std::snprintf(line, sizeof line, "   (played at %.2g× real time)", speed);
  const std::string speed_note = std::abs(speed - 1) < 0.05 ? "" : line;
  setup += plane(options.animation_size, title_lines({"t"}, options),
                 detail::path_bounds(odometry, truth, options.robot), Key::below);
  gnuplot.write(setup);

  const std::string trail_plot = [&] {
    std::string plot = "plot ";
    if (!truth.empty()) {
      plot += "$truth using 1:2 with lines lw 4 lc rgb '#c8c8c8' title 'ground truth', ";
    }
    return plot;
  }();
  const auto start = std::chrono::steady_clock::now();
  auto reported = start;
  bool said = false;
  std::size_t k = 0;  // the last odometry row at or before the frame's time
  std::size_t j = 0;  // and the trail's
  for (int f = 0; f < frames; ++f) {
    const double t = t0 + (t1 - t0) * f / (frames - 1);
    while (k + 1 < odometry.t.size() && odometry.t[k + 1] <= t) ++k;
    while (j + 1 < trail.t.size() && trail.t[j + 1] <= t) ++j;
    std::snprintf(line, sizeof line, "t = %.2f s", odometry.t[k]);
    std::string frame =
        "set title " +
        detail::title("Localization: the robot along its odometry", {line + speed_note}, options) +
        "\n";
    // The robot above the grid and below the paths ("back": the GIF has no
    // alpha to show a path through a body drawn on top).
    const std::vector<Polygon> outline =
        detail::robot_outline(options.robot, odometry.x[k], odometry.y[k], odometry.phi[k]);
    frame += polygon_object(1, outline[0],
                            "fc rgb '#ffd24d' fillstyle solid 1 border lc rgb '#303030' lw 1.5 "
                            "back");
    for (std::size_t i = 1; i < outline.size(); ++i) {
      frame += polygon_object(static_cast<int>(i) + 1, outline[i],
                              "fc rgb '#303030' fillstyle solid 1 border lc rgb '#303030' back");
    }
    frame += trail_plot + "$odom every ::0::" + std::to_string(j) +
             " using 1:2 with lines lw 2 lc rgb '" + kOdometry +
             "' title 'odometry trail', keyentry with boxes fillstyle solid 1 border lc "
             "rgb '#303030' fc rgb '#ffd24d' title 'robot (odometry)'\n";
    gnuplot.write(frame);
    const auto now = std::chrono::steady_clock::now();
    if (options.progress != nullptr && now - start > std::chrono::seconds(1) &&
        now - reported > std::chrono::seconds(1)) {
      *options.progress << "[plot] path.gif: frame " << f + 1 << "/" << frames << std::endl;
      reported = now;
      said = true;
    }
  }
  gnuplot.write("unset output\n");
  gnuplot.finish();
  if (said) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::snprintf(line, sizeof line, "%.1f", seconds);
    *options.progress << "[plot] path.gif: " << frames << " frames in " << line << " s"
                      << std::endl;
  }
  return outputs.commit().front();
}

}  // namespace ddsbot::plot
