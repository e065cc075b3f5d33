#pragma once
/// \file
/// Outputs of `seastrip simulate` (ship time domain), written atomically.
///
/// Time series CSV: t [s], zeta [m] (incident elevation at the origin of the moving frame), surge,
/// sway, heave [m], roll, pitch, yaw [rad] of the origin O, then per load cut <name>_shear [N]
/// and <name>_moment [N m] (wave-induced: total minus the still-water value; M > 0 hogging).
/// netCDF: the same variables over the dimension `time`, plus the still-water loads and the
/// summary as attributes. Summary CSV: one row per quantity (statistics after `from_t`):
/// quantity, unit, mean, positive_mean, negative_mean, positive_max, negative_max,
/// positive_significant, negative_significant, positive_extreme, negative_extreme, exposure_h,
/// zero_crossing_period, cycles, from_t (timedomain::PeakStatistics; for loads positive =
/// hogging, negative = sagging). Peaks CSV (`<stem>_peaks.csv`): quantity, cycle, positive_peak,
/// negative_peak: every cycle's crest and trough after from_t, for peak distributions.
/// The netCDF files are the datasets of io/dataset.hpp written by io::write_netcdf.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/scenario/ship.hpp"

namespace seastrip::io {

[[nodiscard]] std::vector<std::string> ship_timeseries_csv_columns(const std::vector<strip::LoadCut>& cuts);
void write_ship_timeseries_csv(const std::filesystem::path& path, const scenario::ShipSimulationResult& run);
/// `<stem>_summary.csv` beside `result`.
[[nodiscard]] std::filesystem::path ship_summary_csv_path(const std::filesystem::path& result);
void write_ship_summary_csv(const std::filesystem::path& path, const scenario::ShipSimulationResult& run);
/// `<stem>_peaks.csv` beside `result`.
[[nodiscard]] std::filesystem::path ship_peaks_csv_path(const std::filesystem::path& result);
void write_ship_peaks_csv(const std::filesystem::path& path, const scenario::ShipSimulationResult& run);

}  // namespace seastrip::io
