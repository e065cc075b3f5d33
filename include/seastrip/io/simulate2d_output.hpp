#pragma once
/// \file
/// Output of `seastrip simulate2d`: the time series (CSV `t,zeta,sway,heave,roll,` then the
/// velocities; netCDF with a `time` dimension) and a summary table of the steady (regular) or
/// statistical (irregular) amplitudes per mode. SI units, roll in rad, motions of G.
/// The netCDF files are the datasets of io/dataset.hpp written by io::write_netcdf.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/scenario/section.hpp"

namespace seastrip::io {

[[nodiscard]] std::vector<std::string> timeseries_csv_columns();
void write_timeseries_csv(const std::filesystem::path& path, const timedomain::TimeSeries& series);
/// `RESULT.csv` -> `RESULT_summary.csv`.
[[nodiscard]] std::filesystem::path summary_csv_path(const std::filesystem::path& result);
void write_summary_csv(const std::filesystem::path& path, const std::vector<scenario::AmplitudeRow>& rows);

}  // namespace seastrip::io
