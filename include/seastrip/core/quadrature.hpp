#pragma once
/// \file
/// Integration weights along a ship's length over unevenly spaced stations.

#include <vector>

namespace seastrip {

/// Weights w_i with sum_i w_i f(x_i) ~ integral of f from x_0 to x_{n-1}, for strictly increasing
/// x (n >= 2). Pairs of intervals use the quadratic through their three points (Simpson's rule
/// for uneven spacing, exact for quadratics); a remaining last interval uses the quadratic through
/// the last three points. Where the two intervals of a pair differ by more than a factor of 2 the
/// pair falls back to the trapezoidal rule (Simpson weights stay >= 0). Two points: trapezoidal.
[[nodiscard]] std::vector<double> longitudinal_weights(const std::vector<double>& x);

}  // namespace seastrip
