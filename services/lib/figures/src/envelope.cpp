#include "ddsbot_figures/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ddsbot::plot {

std::vector<std::size_t> envelope_rows(const std::vector<double>& t,
                                       const std::vector<const std::vector<double>*>& series,
                                       std::size_t columns) {
  const std::size_t n = t.size();
  std::vector<std::size_t> all;
  all.reserve(n);
  double t0 = std::numeric_limits<double>::infinity();
  double t1 = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) continue;
    all.push_back(i);
    t0 = std::min(t0, t[i]);
    t1 = std::max(t1, t[i]);
  }
  if (columns == 0 || all.size() <= 2 * columns || !(t1 > t0)) return all;

  const auto slice_of = [&](double time) {
    const auto s = static_cast<std::size_t>((time - t0) / (t1 - t0) * static_cast<double>(columns));
    return std::min(s, columns - 1);
  };
  // Per slice: first, last, and per series the rows of its min and max.
  struct Slice {
    std::size_t first = 0, last = 0;
    bool any = false;
  };
  std::vector<Slice> slices(columns);
  const std::size_t m = series.size();
  std::vector<std::size_t> low(columns * m, n), high(columns * m, n);
  for (const std::size_t i : all) {
    const std::size_t s = slice_of(t[i]);
    Slice& slice = slices[s];
    if (!slice.any) slice.first = i;
    slice.last = i;
    slice.any = true;
    for (std::size_t k = 0; k < m; ++k) {
      const double v = (*series[k])[i];
      if (std::isnan(v)) continue;
      std::size_t& lo = low[s * m + k];
      std::size_t& hi = high[s * m + k];
      if (lo == n || v < (*series[k])[lo]) lo = i;
      if (hi == n || v > (*series[k])[hi]) hi = i;
    }
  }
  std::vector<std::size_t> rows;
  rows.reserve(columns * (2 * m + 2));
  for (std::size_t s = 0; s < columns; ++s) {
    if (!slices[s].any) continue;
    const std::size_t begin = rows.size();
    rows.push_back(slices[s].first);
    rows.push_back(slices[s].last);
    for (std::size_t k = 0; k < m; ++k) {
      if (low[s * m + k] != n) rows.push_back(low[s * m + k]);
      if (high[s * m + k] != n) rows.push_back(high[s * m + k]);
    }
    // In time order within the slice, each row once.
    std::sort(rows.begin() + static_cast<std::ptrdiff_t>(begin), rows.end());
    rows.erase(std::unique(rows.begin() + static_cast<std::ptrdiff_t>(begin), rows.end()),
               rows.end());
  }
  return rows;
}

}  // namespace ddsbot::plot
