#include "seastrip/io/motions2d_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "seastrip/core/constants.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

double phase_deg(std::complex<double> value) { return std::arg(value) * 180.0 / pi; }

Eigen::Vector3cd motion_of_g(const scenario::SectionMotionsResult& run, const motions2d::MotionResult& r) {
  return motions2d::motion_of_point(r.rao, run.reference_point, run.body.centre_of_gravity);
}

std::vector<double> row_values(const scenario::SectionMotionsResult& run, double amplitude, const motions2d::MotionResult& r) {
  const Eigen::Vector3cd x = motion_of_g(run, r);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto& d = r.roll_damping;
  return {r.omega,
          std::abs(x(0)), phase_deg(x(0)), std::abs(x(1)), phase_deg(x(1)), std::abs(x(2)), phase_deg(x(2)),
          d.total(),
          amplitude, r.wave_number, std::abs(x(2)) / r.wave_number, r.roll_amplitude * 180.0 / pi,
          d.wave, d.friction, d.eddy, d.bilge_keel_normal + d.bilge_keel_hull_pressure, d.user,
          static_cast<double>(r.iterations),
          x(0).real(), x(0).imag(), x(1).real(), x(1).imag(), x(2).real(), x(2).imag(),
          r.mean_drift_force ? r.reflection : nan, r.mean_drift_force ? r.transmission : nan, r.mean_drift_force.value_or(nan)};
}

// A value, or an empty cell for a quantity the case does not define (NaN marks it: the drift
// force outside beam seas).
std::string cell(double value) { return std::isnan(value) ? std::string() : fmt::format("{:.10g}", value); }

}  // namespace

std::vector<std::string> motions2d_csv_columns() {
  return {"omega",          "sway_amp",          "sway_phase_deg",        "heave_amp",
          "heave_phase_deg", "roll_amp",          "roll_phase_deg",        "roll_damping_total",
          "wave_amplitude",  "wave_number",       "roll_per_wave_slope",   "roll_amplitude_deg",
          "roll_damping_wave", "roll_damping_friction", "roll_damping_eddy", "roll_damping_bilge_keels",
          "roll_damping_user", "iterations",      "sway_re",               "sway_im",
          "heave_re",        "heave_im",          "roll_re",               "roll_im",
          "reflection",      "transmission",      "drift_force"};
}

void write_motions2d_csv(const std::filesystem::path& path, const scenario::SectionMotionsResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = motions2d_csv_columns();
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (std::size_t a = 0; a < run.results.size(); ++a) {
      for (const auto& r : run.results[a]) {
        const auto values = row_values(run, run.wave_amplitudes[a], r);
        for (std::size_t c = 0; c < values.size(); ++c) out << (c ? "," : "") << cell(values[c]);
        out << '\n';
      }
    }
  });
}

}  // namespace seastrip::io
