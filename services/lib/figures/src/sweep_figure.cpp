#include "ddsbot_figures/sweep_figure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "common.hpp"
#include "ddsbot_figures/gnuplot.hpp"

namespace ddsbot::plot {

namespace {

// The mean of the finite values at each distinct x, in x's order.
std::map<double, double> means(const std::vector<double>& x, const std::vector<double>& left,
                               const std::vector<double>& right) {
  std::map<double, std::pair<double, int>> sums;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (double y : {left[i], right[i]}) {
      if (!std::isfinite(y)) continue;
      auto& [sum, n] = sums[x[i]];
      sum += y;
      ++n;
    }
  }
  std::map<double, double> out;
  for (const auto& [at, sum] : sums) out[at] = sum.first / sum.second;
  return out;
}

}  // namespace

std::vector<std::string> sweep_figure(const std::string& key, const std::vector<double>& x,
                                      const std::vector<SweepMetric>& metrics,
                                      const std::string& dir, const std::string& file,
                                      const Options& options) {
  std::string data;
  std::string body;
  const int columns = 2;
  const int rows = (static_cast<int>(metrics.size()) + columns - 1) / columns;
  body += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) +
          " title " + detail::title("metrics against " + key, {}, options) + "\n";
  body += "set xlabel " + quote(key) + "\n";
  body += "set key inside top right\n";
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    const SweepMetric& metric = metrics[m];
    if (metric.left.size() != x.size() || metric.right.size() != x.size()) {
      throw std::invalid_argument("sweep figure: " + metric.title + " has " +
                                  std::to_string(metric.left.size()) + " values for " +
                                  std::to_string(x.size()) + " runs");
    }
    const std::string points = "p" + std::to_string(m);
    const std::string line = "m" + std::to_string(m);
    data += detail::datablock(points, {&x, &metric.left, &metric.right});
    std::vector<double> at;
    std::vector<double> mean;
    for (const auto& [value, average] : means(x, metric.left, metric.right)) {
      at.push_back(value);
      mean.push_back(average);
    }
    data += detail::datablock(line, {&at, &mean});
    body += "set title " + quote(metric.title) + "\n";
    // A metric of the robot rather than of a wheel (the pose error) has no
    // right-hand values: one series, named for what it is.
    const bool per_wheel =
        std::any_of(metric.right.begin(), metric.right.end(), [](double v) { return !std::isnan(v); });
    body += "plot $" + points + " using 1:2 with points pt 7 ps 0.6 lc rgb '#1f77b4' title '" +
            (per_wheel ? "left" : "each run") + "', ";
    if (per_wheel) {
      body += "$" + points + " using 1:3 with points pt 6 ps 0.7 lc rgb '#d62728' title 'right', ";
    }
    body += "$" + line + " using 1:2 with lines lw 1.5 lc rgb '#404040' title 'mean'\n";
  }
  body += "unset multiplot\n";
  const Size size{1100, 300 * rows + 60};
  return detail::render_static(dir, file, size, data, body, options);
}

}  // namespace ddsbot::plot
