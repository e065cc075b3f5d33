#include "seastrip/io/ship_simulation_output.hpp"

#include <fmt/format.h>

#include <functional>

#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

constexpr const char* mode_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr const char* mode_units[6] = {"m", "m", "m", "rad", "rad", "rad"};

// Every column of the time series: name, unit, description and value at record i.
struct Column {
  std::string name, unit, description;
  std::function<double(std::size_t)> value;
};

std::vector<Column> columns(const scenario::ShipSimulationResult& run) {
  const auto& s = run.series;
  std::vector<Column> c{{"t", "s", "time", [&s](std::size_t i) { return s.time[i]; }},
                        {"zeta", "m", "incident wave elevation at the origin of the moving frame",
                         [&s](std::size_t i) { return s.wave[i]; }}};
  for (int m = 0; m < 6; ++m) {
    c.push_back({mode_names[m], mode_units[m], fmt::format("{} of the origin O", mode_names[m]),
                 [&s, m](std::size_t i) { return s.motions[i](m); }});
  }
  for (std::size_t k = 0; k < run.load_cuts.size(); ++k) {
    const auto& cut = run.load_cuts[k];
    c.push_back({cut.name + "_shear", "N", fmt::format("wave-induced vertical shear force at x = {:g} m", cut.x),
                 [&s, k](std::size_t i) { return s.shear[i][k]; }});
    c.push_back({cut.name + "_moment", "N m",
                 fmt::format("wave-induced vertical bending moment at x = {:g} m (positive hogging)", cut.x),
                 [&s, k](std::size_t i) { return s.moment[i][k]; }});
  }
  return c;
}

}  // namespace

std::vector<std::string> ship_timeseries_csv_columns(const std::vector<strip::LoadCut>& cuts) {
  scenario::ShipSimulationResult run;
  run.load_cuts = cuts;
  std::vector<std::string> names;
  for (const auto& c : columns(run)) names.push_back(c.name);
  return names;
}

void write_ship_timeseries_csv(const std::filesystem::path& path, const scenario::ShipSimulationResult& run) {
  const auto c = columns(run);
  write_csv_file_atomically(path, [&](std::ostream& out) {
    for (std::size_t j = 0; j < c.size(); ++j) out << (j ? "," : "") << c[j].name;
    out << '\n';
    for (std::size_t i = 0; i < run.series.time.size(); ++i) {
      for (std::size_t j = 0; j < c.size(); ++j) out << (j ? "," : "") << fmt::format("{:.8g}", c[j].value(i));
      out << '\n';
    }
  });
}

std::filesystem::path ship_summary_csv_path(const std::filesystem::path& result) {
  auto summary = result;
  summary.replace_filename(result.stem().string() + "_summary.csv");
  return summary;
}

void write_ship_summary_csv(const std::filesystem::path& path, const scenario::ShipSimulationResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "quantity,unit,mean,positive_mean,negative_mean,positive_max,negative_max,positive_significant,"
           "negative_significant,positive_extreme,negative_extreme,exposure_h,zero_crossing_period,cycles,from_t\n";
    for (const auto& row : run.summary) {
      const auto& p = row.statistics;
      out << fmt::format("{},{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.6g},{:.6g},{},{:.6g}\n",
                         row.quantity, row.unit, p.mean, p.positive_mean, p.negative_mean, p.positive_max, p.negative_max,
                         p.positive_significant, p.negative_significant, p.positive_extreme, p.negative_extreme,
                         p.exposure / 3600.0, p.zero_crossing_period, p.cycles, run.statistics_from);
    }
  });
}

std::filesystem::path ship_peaks_csv_path(const std::filesystem::path& result) {
  auto peaks = result;
  peaks.replace_filename(result.stem().string() + "_peaks.csv");
  return peaks;
}

void write_ship_peaks_csv(const std::filesystem::path& path, const scenario::ShipSimulationResult& run) {
  write_csv_file_atomically(path, [&](std::ostream& out) {
    out << "quantity,cycle,positive_peak,negative_peak\n";
    for (const auto& row : run.summary) {
      const auto& p = row.statistics;
      for (std::size_t i = 0; i < p.positive_peaks.size(); ++i) {
        out << fmt::format("{},{},{:.8g},{:.8g}\n", row.quantity, i + 1, p.positive_peaks[i], p.negative_peaks[i]);
      }
    }
  });
}

}  // namespace seastrip::io
