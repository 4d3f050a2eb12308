#include "common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "ddsbot_figures/gnuplot.hpp"
#include "ddsbot_recording_files/columns.hpp"

namespace ddsbot::plot::detail {

namespace fs = std::filesystem;
namespace col = recording::column;

const Column* recorded(const Recording& recording, const std::string& name) {
  const Column* column = recording.find(name);
  if (column == nullptr) return nullptr;
  const bool any =
      std::any_of(column->begin(), column->end(), [](double v) { return std::isfinite(v); });
  return any ? column : nullptr;
}

const Column& required(const Recording& recording, const std::string& name, const char* figure) {
  const Column* column = recorded(recording, name);
  if (column == nullptr) {
    throw std::invalid_argument(std::string(figure) + ": the recording has no " + name +
                                (recording.find(name) ? " values (all NaN)" : " column"));
  }
  return *column;
}

bool varies(const Column& column) {
  double first = NAN;
  for (const double v : column) {
    if (!std::isfinite(v)) continue;
    if (std::isnan(first)) {
      first = v;
    } else if (v != first) {
      return true;
    }
  }
  return false;
}

bool same(const Column& a, const Column& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) != std::isnan(b[i])) return false;
    if (!std::isnan(a[i]) && a[i] != b[i]) return false;
  }
  return true;
}

std::string datablock(const std::string& name, const std::vector<const Column*>& columns,
                      const std::vector<std::size_t>& rows) {
  const std::size_t n = columns.empty() ? 0 : columns.front()->size();
  std::string out = "$" + name + " << EOD\n";
  out.reserve(out.size() + (rows.empty() ? n : rows.size()) * columns.size() * 12);
  const auto row = [&](std::size_t i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) out += ' ';
      out += number((*columns[c])[i]);
    }
    out += '\n';
  };
  if (rows.empty()) {
    for (std::size_t i = 0; i < n; ++i) row(i);
  } else {
    for (const std::size_t i : rows) row(i);
  }
  out += "EOD\n";
  return out;
}

std::vector<std::size_t> finite_rows(const std::vector<const Column*>& columns) {
  std::vector<std::size_t> rows;
  const std::size_t n = columns.empty() ? 0 : columns.front()->size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::all_of(columns.begin(), columns.end(),
                                    [i](const Column* c) { return std::isfinite((*c)[i]); });
    if (finite) rows.push_back(i);
  }
  return rows;
}

std::string title(const std::string& main, std::vector<std::string> lines, const Options& options) {
  if (!options.subtitle.empty()) lines.push_back(options.subtitle);
  std::string out = quote(main);
  for (const std::string& line : lines) {
    if (!line.empty()) out += ".\"\\n\"." + quote(line);
  }
  return out;
}

namespace {
constexpr const char* kFont = "DejaVu Sans";
}

std::string style() {
  // Left and bottom border only, light grid behind the data, outward tics.
  return "set encoding utf8\n"
         "set border 3 lc rgb '#404040' lw 1\n"
         "set tics nomirror out scale 0.6\n"
         "set grid xtics ytics back lt 1 lc rgb '#e4e4e4' lw 1\n"
         "set key outside right top vertical Left reverse noautotitle samplen 2.5 spacing 1.15\n"
         "set title font ',13'\n";
}

std::string png_terminal(Size size) {
  return "set terminal pngcairo size " + std::to_string(size.width) + "," +
         std::to_string(size.height) + " noenhanced background rgb 'white' font '" + kFont +
         ",12' linewidth 1.2\n";
}

std::string svg_terminal(Size size) {
  return "set terminal svg size " + std::to_string(size.width) + "," + std::to_string(size.height) +
         " dynamic noenhanced background rgb 'white' font '" + kFont + ",12' linewidth 1.2\n";
}

std::string gif_terminal(Size size, int delay_cs) {
  return "set terminal gif animate delay " + std::to_string(delay_cs) +
         " loop 0 optimize noenhanced size " + std::to_string(size.width) + "," +
         std::to_string(size.height) + " font '" + kFont + ",11' background rgb 'white'\n";
}

Outputs::Outputs(const std::string& dir) : dir_(dir.empty() ? "." : dir) {
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error || !fs::is_directory(dir_)) {
    throw std::runtime_error("cannot create the figure directory " + dir_ + ": " + error.message());
  }
}

Outputs::~Outputs() {
  if (committed_) return;
  for (const std::string& path : finals_) {
    std::error_code ignored;
    fs::remove(path + ".tmp", ignored);
  }
}

std::string Outputs::add(const std::string& file_name) {
  finals_.push_back((fs::path(dir_) / file_name).string());
  const std::string tmp = finals_.back() + ".tmp";
  std::error_code ignored;
  fs::remove(tmp, ignored);
  return tmp;
}

std::vector<std::string> Outputs::commit() {
  for (const std::string& path : finals_) {
    std::error_code error;
    fs::rename(path + ".tmp", path, error);
    if (error) throw std::runtime_error("cannot write " + path + ": " + error.message());
  }
  committed_ = true;
  return finals_;
}

std::vector<std::string> render_static(const std::string& dir, const std::string& file, Size size,
                                       const std::string& data, const std::string& body,
                                       const Options& options) {
  Outputs outputs(dir);
  std::string script = data;
  script += png_terminal(size) + style();
  script += "set output " + quote(outputs.add(file + ".png")) + "\n" + body + "unset output\n";
  if (options.svg) {
    script += svg_terminal(size);
    script += "set output " + quote(outputs.add(file + ".svg")) + "\n" + body + "unset output\n";
  }
  run_gnuplot(file + ".png", script, options.gnuplot);
  return outputs.commit();
}

namespace {

Track track(const Recording& recording, const char* x_name, const char* y_name,
            const char* phi_name) {
  Track track;
  const Column* x = recorded(recording, x_name);
  const Column* y = recorded(recording, y_name);
  const Column* t = recording.find(col::kTime);
  if (x == nullptr || y == nullptr || t == nullptr) return track;
  const Column* phi = recording.find(phi_name);
  for (const std::size_t i : finite_rows({t, x, y})) {
    track.t.push_back((*t)[i]);
    track.x.push_back((*x)[i]);
    track.y.push_back((*y)[i]);
    const double p = phi != nullptr ? (*phi)[i] : 0.0;
    track.phi.push_back(std::isfinite(p) ? p : 0.0);
  }
  return track;
}

}  // namespace

Track odometry_track(const Recording& recording, const char* figure) {
  required(recording, col::kTime, figure);
  required(recording, col::kOdomX, figure);
  required(recording, col::kOdomY, figure);
  Track odometry = track(recording, col::kOdomX, col::kOdomY, col::kOdomPhi);
  if (odometry.empty()) {
    throw std::invalid_argument(std::string(figure) +
                                ": no row has a time and an odometry x and y together");
  }
  return odometry;
}

Track truth_track(const Recording& recording) {
  return track(recording, col::kTruthX, col::kTruthY, col::kTruthPhi);
}

Track compared_track(const Recording& recording) {
  return track(recording, col::kComparedX, col::kComparedY, col::kComparedPhi);
}

Bounds path_bounds(const Track& odometry, const Track& truth, const RobotOutline& robot) {
  Bounds b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Track* track : {&odometry, &truth}) {
    for (std::size_t i = 0; i < track->x.size(); ++i) {
      b.x0 = std::min(b.x0, track->x[i]);
      b.x1 = std::max(b.x1, track->x[i]);
      b.y0 = std::min(b.y0, track->y[i]);
      b.y1 = std::max(b.y1, track->y[i]);
    }
  }
  // The robot's outline, whichever way it faces.
  const double reach = std::hypot(std::max(robot.length_m / 2, robot.wheel_radius_m),
                                  robot.wheel_base_m / 2 + robot.tyre_width_m / 2);
  b.x0 -= reach;
  b.x1 += reach;
  b.y0 -= reach;
  b.y1 += reach;
  const double span = std::max({b.x1 - b.x0, b.y1 - b.y0, 1e-3});
  const double pad = 0.04 * span;
  return {b.x0 - pad, b.x1 + pad, b.y0 - pad, b.y1 + pad};
}

std::vector<Polygon> robot_outline(const RobotOutline& robot, double x, double y, double phi) {
  const double c = std::cos(phi);
  const double s = std::sin(phi);
  const auto place = [&](std::vector<std::pair<double, double>> body) {
    body.push_back(body.front());
    Polygon polygon;
    for (const auto& [u, v] : body) {
      polygon.x.push_back(x + c * u - s * v);
      polygon.y.push_back(y + s * u + c * v);
    }
    return polygon;
  };
  // The course's shape (4.2): a rectangle behind the axle, a point in front of it.
  const double l = robot.length_m / 2;
  const double w = robot.wheel_base_m / 2 - robot.tyre_width_m / 2;
  const double r = robot.wheel_radius_m;
  const double tyre = robot.tyre_width_m / 2;
  const double b = robot.wheel_base_m / 2;
  return {place({{-l, -w}, {0, -w}, {l, 0}, {0, w}, {-l, w}}),
          place({{-r, b - tyre}, {r, b - tyre}, {r, b + tyre}, {-r, b + tyre}}),
          place({{-r, -b - tyre}, {r, -b - tyre}, {r, -b + tyre}, {-r, -b + tyre}})};
}

std::string final_error(const Recording& recording) {
  const std::vector<const Column*> columns = {
      recording.find(col::kOdomX),  recording.find(col::kOdomY),   recording.find(col::kTruthX),
      recording.find(col::kTruthY), recording.find(col::kOdomPhi), recording.find(col::kTruthPhi)};
  if (std::any_of(columns.begin(), columns.begin() + 4, [](const Column* c) { return !c; })) {
    return "";
  }
  const std::vector<std::size_t> rows =
      finite_rows({columns[0], columns[1], columns[2], columns[3]});
  if (rows.empty()) return "";
  const std::size_t i = rows.back();
  // To the micrometre: the last digits of a float sum say nothing.
  const double position = std::round(std::hypot((*columns[0])[i] - (*columns[2])[i],
                                                (*columns[1])[i] - (*columns[3])[i]) *
                                     1e6) /
                          1e6;
  char buffer[160];
  if (position < 1.0) {
    std::snprintf(buffer, sizeof buffer, "final error: position %.3g mm", position * 1e3);
  } else {
    std::snprintf(buffer, sizeof buffer, "final error: position %.3g m", position);
  }
  std::string out = buffer;
  if (columns[4] != nullptr && columns[5] != nullptr && std::isfinite((*columns[4])[i]) &&
      std::isfinite((*columns[5])[i])) {
    const double heading =
        std::remainder((*columns[4])[i] - (*columns[5])[i], 2 * M_PI) * 180 / M_PI;
    std::snprintf(buffer, sizeof buffer, ", heading %.3g°", std::abs(heading));
    out += buffer;
  }
  return out;
}

}  // namespace ddsbot::plot::detail
