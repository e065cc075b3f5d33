#pragma once
/// \file
/// Outputs of `seastrip rao` and `seastrip sea`, written atomically.
///
/// RAO CSV (long format, one row per valid (speed, heading, wave frequency)); columns:
///   froude, speed, heading_deg, omega, omega_e, heave_amp, heave_phase_deg, pitch_amp,
///   pitch_phase_deg, sway_amp, sway_phase_deg, roll_amp, roll_phase_deg, yaw_amp, yaw_phase_deg,
///   surge_amp, surge_phase_deg, wave_number, wave_length_ratio, roll_amplitude_deg,
///   B44_wave_zero_speed, B44_wave_speed_correction, B44_friction, B44_eddy, B44_lift,
///   B44_bilge_keel_normal, B44_bilge_keel_hull_pressure, B44_user, roll_iterations,
///   then per point <name>_vertical_amp, _vertical_phase_deg, _acceleration_amp,
///   _relative_motion_amp, _relative_motion_phase_deg, then per load cut ([loads])
///   <name>_shear_amp [N/m], _shear_phase_deg, _moment_amp [N m/m], _moment_phase_deg (vertical
///   shear force and bending moment per unit wave amplitude, M > 0 hogging; strip/loads.hpp),
///   added_resistance [N/m^2], sigma_aw, added_resistance_reflection, drift_force_y_reflection
///   [N/m^2], drift_moment_z_reflection [N m/m^2] (the short-wave reflection's transverse drift
///   force and yaw drift moment about O, strip/added_resistance.hpp), drift_force_y_beam_sea
///   [N/m^2], drift_moment_z_beam_sea [N m/m^2] (zero speed in beam seas only, else empty: the
///   sections' 2D far-field drift with the motions, strip/beam_sea_drift.hpp), then per pressure point
///   ([[pressure_points]]) <name>_pressure_amp [Pa/m], _pressure_phase_deg (the total first-order
///   pressure on the hull per unit wave amplitude, strip/hull_pressure.hpp).
/// Motions of G: surge, sway, heave per unit wave amplitude [m/m]; pitch, roll, yaw per wave
/// slope k zeta_a [rad/rad]; phases in degrees relative to the incident crest at the origin,
/// x(t) = amp cos(omega_e t + phase). B44 components are about G [N m s/rad].
///
/// The RAO netCDF file is io::rao_dataset written by io::write_netcdf (io/dataset.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/scenario/ship.hpp"

namespace seastrip::io {

/// Writes every file of `paths` by its extension: .csv (write_rao_csv), .nc (rao_dataset) or a
/// WAMIT file .1, .3, .3fk, .3sc, .hst (io::write_wamit with `wamit_ulen` [m]). Returns the files
/// written (a WAMIT path at speed becomes one file per speed) and the WAMIT writer's notes.
struct RaoFiles {
  std::vector<std::filesystem::path> files;
  std::vector<std::string> notes;
};
RaoFiles write_rao_files(const std::vector<std::filesystem::path>& paths, const scenario::ShipRaoResult& run, double wamit_ulen = 1.0);

[[nodiscard]] std::vector<std::string> rao_csv_columns(const std::vector<strip::MotionPoint>& points,
                                                     const std::vector<strip::LoadCut>& load_cuts = {},
                                                     const std::vector<strip::PressurePoint>& pressure_points = {});
void write_rao_csv(const std::filesystem::path& path, const scenario::ShipRaoResult& run);

/// Sea-state statistics CSV: one row per (sea state, response): sea, spectrum, hs, tp, heading_deg,
/// spreading, speed, quantity, unit, significant_amplitude, zero_crossing_period,
/// most_probable_maximum, duration_h, m0, m2, m4, roll_velocity_std, mean_added_resistance [N],
/// mean_drift_force_y_reflection [N], mean_drift_moment_z_reflection [N m], mean_drift_force_y_beam_sea [N],
/// mean_drift_moment_z_beam_sea [N m] (long-crested beam seas at zero speed, with the motions; else nan).
void write_sea_csv(const std::filesystem::path& path, const std::vector<strip::SeaStateResult>& results);
/// Response spectra per unit wave frequency: sea, omega, omega_e, wave_spectrum, then one column
/// per response.
void write_sea_spectra_csv(const std::filesystem::path& path, const std::vector<strip::SeaStateResult>& results);

/// `<stem>_spectra.csv` beside the statistics file.
[[nodiscard]] std::filesystem::path sea_spectra_csv_path(const std::filesystem::path& statistics);

/// The GZ curve of `seastrip hydrostatics`: heel_deg, gz [m], sinkage [m], trim_deg,
/// deck_immersed (1 when the deck edge is under water).
void write_righting_arm_csv(const std::filesystem::path& path, const std::vector<geometry::RightingArm>& curve);

}  // namespace seastrip::io
