// `ddsbot sweep`'s figure: each metric against one swept key, a panel per
// metric, every run a point (both wheels), and a line through the mean at
// each value, so that the spread over seeds and over the other keys shows.
#pragma once

#include <string>
#include <vector>

#include "ddsbot_figures/plot.hpp"

namespace ddsbot::plot {

struct SweepMetric {
  std::string title;  // "rise time 10-90 % [ms]"
  std::vector<double> left, right;  // one per run, NaN where it has none
};

// x: the key's value of each run. Writes DIR/FILE.png (and .svg with
// options.svg); returns the files. Throws std::invalid_argument when the
// series' lengths differ from x's, std::runtime_error when gnuplot fails.
std::vector<std::string> sweep_figure(const std::string& key, const std::vector<double>& x,
                                      const std::vector<SweepMetric>& metrics,
                                      const std::string& dir, const std::string& file,
                                      const Options& options = {});

}  // namespace ddsbot::plot
