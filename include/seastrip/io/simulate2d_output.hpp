#pragma once
/// \file
/// Output of `seastrip simulate2d`: the time series (CSV `t,zeta,sway,heave,roll,` then the
/// velocities; netCDF with a `time` dimension) and a summary table of the steady (regular) or
/// statistical (irregular) amplitudes per mode. SI units, roll in rad, motions of G.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/timedomain/simulation.hpp"

namespace seastrip::io {

/// One row of the summary: a mode (or the wave) and its amplitudes.
struct AmplitudeRow {
  std::string quantity;      ///< "zeta", "sway", "heave", "roll"
  std::string unit;          ///< "m" or "rad"
  double positive = 0.0;     ///< regular: mean positive peak; irregular: mean of the highest third of the maxima
  double negative = 0.0;     ///< same for the minima, as a positive number
  double mean = 0.0;
  double standard_deviation = 0.0;
  double first_harmonic = 0.0;        ///< regular: |X| of the first harmonic (0 for irregular)
  double first_harmonic_phase_deg = 0.0;
  double drift_velocity = 0.0;        ///< regular: fitted mean velocity [unit/s]
};

[[nodiscard]] std::vector<std::string> timeseries_csv_columns();
void write_timeseries_csv(const std::filesystem::path& path, const timedomain::TimeSeries& series);
void write_timeseries_netcdf(const std::filesystem::path& path, const timedomain::TimeSeries& series,
                             const std::string& case_source, const std::vector<AmplitudeRow>& summary);
/// `RESULT.csv` -> `RESULT_summary.csv`.
[[nodiscard]] std::filesystem::path summary_csv_path(const std::filesystem::path& result);
void write_summary_csv(const std::filesystem::path& path, const std::vector<AmplitudeRow>& rows);

/// Statistics of an irregular record after `skip` seconds: standard deviation, mean and the
/// significant peaks (mean of the highest third of the maxima above the mean / minima below it).
[[nodiscard]] std::vector<AmplitudeRow> irregular_statistics(const timedomain::TimeSeries& series, double skip);
/// The steady amplitudes of a regular record as rows.
[[nodiscard]] std::vector<AmplitudeRow> regular_statistics(const timedomain::TimeSeries& series, double period,
                                                           int periods);

}  // namespace seastrip::io
