#pragma once

#include <vector>

namespace ddsbot::core {

// Linear interpolation between closest ranks (the "R-7"/NumPy default).
// p in [0, 1]; NaN for an empty set.
double percentile(std::vector<double> values, double p);
double mean(const std::vector<double>& values);

}  // namespace ddsbot::core
