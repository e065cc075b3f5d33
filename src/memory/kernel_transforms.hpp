#pragma once
// Private to the memory module: the exact transforms behind every retardation function.
#include <utility>
#include <vector>

#include "seastrip/memory/retardation.hpp"

namespace seastrip::memory::detail {

/// int_0^inf f(omega) cos(omega t) d omega for f linear between ascending frequencies, linear from
/// (0, f_zero) to the first one, plus the analytic tail; cos_table/sin_table hold cos, sin(omega_i t).
double cosine_transform(const std::vector<double>& omegas, const std::vector<double>& values, double f_zero,
                        const Tail& tail, double t, const std::vector<double>& cos_table,
                        const std::vector<double>& sin_table);

/// int_0^T f(t) {cos, sin}(omega t) dt of a piecewise-linear f sampled every dt, exactly.
std::pair<double, double> fourier_of_samples(const std::vector<double>& f, double dt, double omega);

/// cos(omega_i t), sin(omega_i t) for all omegas.
void trig_tables(const std::vector<double>& omegas, double t, std::vector<double>& c, std::vector<double>& s);

}  // namespace seastrip::memory::detail
