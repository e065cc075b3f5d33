#include "seastrip/io/simulate2d_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "netcdf_writer.hpp"
#include "seastrip/core/constants.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

const char* const names[] = {"sway", "heave", "roll"};
const char* const units[] = {"m", "m", "rad"};

double value(const timedomain::TimeSeries& s, int quantity, std::size_t i) {
  return quantity < 0 ? s.wave_elevation[i] : s.motion[i](quantity);
}

}  // namespace

std::vector<std::string> timeseries_csv_columns() {
  return {"t", "zeta", "sway", "heave", "roll", "sway_velocity", "heave_velocity", "roll_velocity"};
}

void write_timeseries_csv(const std::filesystem::path& path, const timedomain::TimeSeries& series) {
  write_text_file_atomically(path, [&](std::ostream& out) {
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

void write_timeseries_netcdf(const std::filesystem::path& path, const timedomain::TimeSeries& series,
                             const std::string& case_source, const std::vector<AmplitudeRow>& summary) {
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  const int dim_time = nc.dimension("time", series.time.size());
  nc.global_text("title", "seastrip simulate2d: time-domain motions of a 2D section");
  nc.global_text("case", case_source);
  nc.global_text("conventions", "SI; sway and heave of the centre of gravity, roll about it (rad, positive starboard "
                                "down); zeta = incident wave elevation at the origin");
  for (const auto& row : summary) {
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

void write_summary_csv(const std::filesystem::path& path, const std::vector<AmplitudeRow>& rows) {
  write_text_file_atomically(path, [&](std::ostream& out) {
    out << "quantity,unit,positive_amplitude,negative_amplitude,mean,standard_deviation,first_harmonic,"
           "first_harmonic_phase_deg,drift_velocity\n";
    for (const auto& r : rows) {
      out << fmt::format("{},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.6g},{:.6g}\n", r.quantity, r.unit, r.positive,
                         r.negative, r.mean, r.standard_deviation, r.first_harmonic, r.first_harmonic_phase_deg,
                         r.drift_velocity);
    }
  });
}

std::vector<AmplitudeRow> irregular_statistics(const timedomain::TimeSeries& series, double skip) {
  std::vector<AmplitudeRow> rows;
  for (int q = -1; q < 3; ++q) {
    AmplitudeRow row{std::string(q < 0 ? "zeta" : names[q]), std::string(q < 0 ? "m" : units[q])};
    double sum = 0.0, sum2 = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      if (series.time[i] < skip) continue;
      sum += value(series, q, i);
      sum2 += value(series, q, i) * value(series, q, i);
      ++count;
    }
    if (count < 3) {
      rows.push_back(row);
      continue;
    }
    row.mean = sum / static_cast<double>(count);
    row.standard_deviation = std::sqrt(std::max(0.0, sum2 / static_cast<double>(count) - row.mean * row.mean));
    std::vector<double> maxima, minima;
    for (std::size_t i = 1; i + 1 < series.time.size(); ++i) {
      if (series.time[i] < skip) continue;
      const double a = value(series, q, i - 1), b = value(series, q, i), c = value(series, q, i + 1);
      if (b > a && b >= c && b > row.mean) maxima.push_back(b - row.mean);
      if (b < a && b <= c && b < row.mean) minima.push_back(row.mean - b);
    }
    auto third = [](std::vector<double>& peaks) {
      if (peaks.empty()) return 0.0;
      std::sort(peaks.begin(), peaks.end(), std::greater<>());
      const std::size_t n = std::max<std::size_t>(1, peaks.size() / 3);
      double s = 0.0;
      for (std::size_t i = 0; i < n; ++i) s += peaks[i];
      return s / static_cast<double>(n);
    };
    row.positive = third(maxima);
    row.negative = third(minima);
    rows.push_back(row);
  }
  return rows;
}

std::vector<AmplitudeRow> regular_statistics(const timedomain::TimeSeries& series, double period, int periods) {
  const auto steady = timedomain::steady_amplitudes(series, period, periods);
  std::vector<AmplitudeRow> rows;
  rows.push_back(AmplitudeRow{std::string("zeta"), std::string("m"), steady.wave_positive, steady.wave_negative});
  for (int k = 0; k < 3; ++k) {
    AmplitudeRow row{std::string(names[k]), std::string(units[k])};
    row.positive = steady.positive(k);
    row.negative = steady.negative(k);
    row.mean = steady.mean(k);
    row.first_harmonic = std::abs(steady.first_harmonic(k));
    row.first_harmonic_phase_deg = std::arg(steady.first_harmonic(k)) * 180.0 / pi;
    row.drift_velocity = steady.mean_velocity(k);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace seastrip::io
