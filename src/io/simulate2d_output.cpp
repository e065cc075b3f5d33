#include "seastrip/io/simulate2d_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "seastrip/core/constants.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
std::vector<std::string> timeseries_csv_columns() {
  return {"t", "zeta", "sway", "heave", "roll", "sway_velocity", "heave_velocity", "roll_velocity"};
}

void write_timeseries_csv(const std::filesystem::path& path, const timedomain::TimeSeries& series) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    const auto columns = timeseries_csv_columns();
    for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << '\n';
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      const auto& x = series.motion[i];
      const auto& v = series.velocity[i];
      out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", series.time[i],
                         series.wave_elevation[i], x(0), x(1), x(2), v(0), v(1), v(2));
    }
  });
}

std::filesystem::path summary_csv_path(const std::filesystem::path& result) {
  auto path = result;
  path.replace_filename(result.stem().string() + "_summary.csv");
  return path;
}

void write_summary_csv(const std::filesystem::path& path, const std::vector<scenario::AmplitudeRow>& rows) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "quantity,unit,positive_amplitude,negative_amplitude,mean,standard_deviation,first_harmonic,"
           "first_harmonic_phase_deg,drift_velocity\n";
    for (const auto& r : rows) {
      out << fmt::format("{},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.6g},{:.6g}\n", r.quantity, r.unit, r.positive,
                         r.negative, r.mean, r.standard_deviation, r.first_harmonic, r.first_harmonic_phase_deg,
                         r.drift_velocity);
    }
  });
}

}  // namespace seastrip::io
