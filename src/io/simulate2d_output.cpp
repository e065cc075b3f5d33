#include "seastrip/io/simulate2d_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "netcdf_writer.hpp"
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

void write_timeseries_netcdf(const std::filesystem::path& path, const scenario::SectionSimulationResult& run) {
  const auto& series = run.series;
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  const int dim_time = nc.dimension("time", series.time.size());
  nc.global_text("title", "seastrip simulate2d: time-domain motions of a 2D section");
  nc.provenance("simulate2d of " + run.case_source);
  nc.global_text("case", run.case_source);
  nc.global_text("conventions", "SI; sway and heave of the centre of gravity, roll about it (rad, positive starboard "
                                "down); zeta = incident wave elevation at the origin");
  for (const auto& row : run.summary) {
    nc.global_numbers(fmt::format("{}_positive_amplitude", row.quantity).c_str(), {row.positive});
    nc.global_numbers(fmt::format("{}_negative_amplitude", row.quantity).c_str(), {row.negative});
  }
  struct Variable {
    const char* name;
    const char* unit;
    const char* description;
    std::function<double(std::size_t)> get;
    int id = 0;
  };
  std::vector<Variable> variables{
      {"time", "s", "time", [&](std::size_t i) { return series.time[i]; }},
      {"zeta", "m", "incident wave elevation at the origin", [&](std::size_t i) { return series.wave_elevation[i]; }},
      {"sway", "m", "sway of G", [&](std::size_t i) { return series.motion[i](0); }},
      {"heave", "m", "heave of G", [&](std::size_t i) { return series.motion[i](1); }},
      {"roll", "rad", "roll about G", [&](std::size_t i) { return series.motion[i](2); }},
      {"sway_velocity", "m/s", "sway velocity", [&](std::size_t i) { return series.velocity[i](0); }},
      {"heave_velocity", "m/s", "heave velocity", [&](std::size_t i) { return series.velocity[i](1); }},
      {"roll_velocity", "rad/s", "roll velocity", [&](std::size_t i) { return series.velocity[i](2); }},
  };
  for (auto& v : variables) v.id = nc.variable(v.name, {dim_time}, v.unit, v.description);
  nc.end_definitions();
  std::vector<double> data(series.time.size());
  for (auto& v : variables) {
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = v.get(i);
    nc.put(v.id, data.data(), v.name);
  }
  nc.close();
  atomic.commit();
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
