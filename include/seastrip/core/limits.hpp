#pragma once
/// \file
/// The upper limits of every count and size an input can set, checked before anything is
/// allocated (docs/user-guide.md, "Limits"). Each follows from the physics (no ship section is
/// 10 km wide, no sea needs a million directions) or from the memory it implies; an input beyond
/// one is an input error naming the key and the limit, never a run that exhausts the machine.

#include <cstddef>
#include <string>

#include "seastrip/core/error.hpp"

namespace seastrip::limits {

/// |y|, |z| of section points, |x|, |y|, |z| of hull offsets, points and cuts [m].
inline constexpr double coordinate = 1.0e4;
/// Points of a section contour, offsets of a hull station.
inline constexpr std::size_t contour_points = 10000;
/// Panels of a (half-)section, lid panels.
inline constexpr int panels = 2000;
inline constexpr int lid_panels = 1000;
/// Hull stations (files and generators).
inline constexpr std::size_t stations = 1000;
/// Wave frequencies of one analysis (a list or a START:STOP:COUNT range), headings, speeds.
inline constexpr std::size_t frequencies = 100000;
inline constexpr std::size_t headings = 3600;
inline constexpr std::size_t speeds = 1000;
/// Conditions (speeds x headings x frequencies) of one `rao` run.
inline constexpr std::size_t conditions = 1000000;
/// Free-surface elevation points of `hydro2d`, motion points and load cuts of a ship.
inline constexpr std::size_t points = 10000;
/// Wave components per direction, spreading directions, sea states.
inline constexpr int components = 100000;
inline constexpr int directions = 361;
inline constexpr std::size_t sea_states = 10000;
/// BEM frequencies of a radiation memory (per section or database).
inline constexpr int memory_frequencies = 5000;
/// Samples of a memory kernel (window / kernel step).
inline constexpr double kernel_samples = 1.0e6;
/// Time steps of a simulation (duration / time step).
inline constexpr double time_steps = 1.0e8;
/// Bytes the stored records of one simulation, or the results of one `rao` run, may take (4 GB).
inline constexpr double record_bytes = 4.0e9;
/// A wavelength must span at least this many of the longest panel (beyond it the boundary
/// element solution is meaningless; below 8 it is only inaccurate, which is a warning).
inline constexpr double panels_per_wavelength = 2.0;

/// Adds to `issues` what is wrong with a run of `duration` [s] in steps of `time_step` [s] that
/// stores `bytes_per_step`: a step longer than the run, more than `time_steps` steps, more than
/// `record_bytes` stored. `prefix` names the keys ("simulation.").
void check_run_size(IssueList& issues, const std::string& source, const std::string& prefix, double duration, double time_step,
                    double bytes_per_step);

}  // namespace seastrip::limits
