// Thinning a long series to what a figure can show: a plot is so many pixel
// columns wide, and a million rows through gnuplot took 192 s and a 42 MB SVG
// for a picture a thousand pixels wide. Per pixel column (an equal slice of
// the time axis) each series keeps the rows of its smallest and its largest
// value, and the slice keeps its first and last row: a line drawn through
// them covers the same pixels (spikes, noise bands) as one through every row.
#pragma once

#include <cstddef>
#include <vector>

namespace ddsbot::plot {

// The rows to draw, in order: all of them when there are at most about
// 2 * columns, else per slice of [min t, max t] the first, the last and each
// series' arg-min and arg-max (NaN values skipped; rows with NaN time too).
std::vector<std::size_t> envelope_rows(const std::vector<double>& t,
                                       const std::vector<const std::vector<double>*>& series,
                                       std::size_t columns);

}  // namespace ddsbot::plot
