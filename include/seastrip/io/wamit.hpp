#pragma once
/// \file
/// WAMIT's numeric output files (WAMIT User Manual, "Output files", numeric output), the
/// interchange format of OpenFAST HydroDyn, WEC-Sim BEMIO, OrcaFlex and BEMRosetta: written by
/// `seastrip rao --out NAME.1` (and .3, .3fk, .3sc, .hst) and read as a hydrodynamic database
/// (`[hydrodynamics] database = "NAME.1"`).
///
///   NAME.1    PER  I  J  Abar  Bbar          added mass and damping; PER = -1 is the zero
///                                            frequency and PER = 0 the infinite frequency
///                                            (Abar only)
///   NAME.3    PER  BETA  I  |Xbar|  phase  Re  Im   exciting force per unit wave amplitude
///   NAME.3fk  the same for its Froude-Krylov part
///   NAME.3sc  the same for its scattering (diffraction) part
///   NAME.hst  I  J  Cbar                     linear restoring (hydrostatic and gravity)
///
/// PER is the period [s] (2 pi / omega; at speed the encounter period), BETA the heading [deg],
/// I and J the modes 1..6 (force, motion), phases in degrees. Non-dimensional with rho, g and
/// the length ulen L: Abar = A / (rho L^k), Bbar = B / (rho omega L^k) with k = 3, 4, 5 when
/// none, one or both of I, J are rotations; Xbar = X / (rho g L^m), m = 2 for forces and 3 for
/// moments; Cbar = C / (rho g L^k), k = 2, 3, 4. WAMIT's axes (right-handed, z up), time
/// convention e^{+i omega t}, phase reference (the incident crest at the origin) and headings
/// (the direction the waves travel, from +x towards +y) are seastrip's (docs/conventions.md), so
/// no value changes sign.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/hydrodb/database.hpp"
#include "seastrip/scenario/ship.hpp"

namespace seastrip::io {

/// The WAMIT files seastrip writes and reads, by extension.
enum class WamitFileKind { radiation, excitation, froude_krylov, scattering, hydrostatics };

/// The kind of `path` from its extension (.1, .3, .3fk, .3sc, .hst), or none.
[[nodiscard]] std::optional<WamitFileKind> wamit_file_kind(const std::filesystem::path& path);

/// The file of one speed of a run with several (or one non-zero) speeds: NAME_U<speed>.ext with
/// the speed in m/s to two decimals and the point written as 'p' (NAME_U7p25.1 for 7.25 m/s),
/// so that the extension stays the last dot.
[[nodiscard]] std::filesystem::path wamit_path_at_speed(const std::filesystem::path& path, double speed);

/// What write_wamit wrote.
struct WamitExport {
  std::vector<std::filesystem::path> files;
  std::vector<std::string> notes;  ///< conditions left out (rejected, omega_e <= 0), the PER = -1 rows' source
};

/// Writes the WAMIT file `path` (its kind from the extension) of a `rao` result, atomically. A
/// single speed of zero writes `path` itself; otherwise one file per speed
/// (wamit_path_at_speed) whose periods are the encounter periods 2 pi / omega_e of the valid
/// conditions with omega_e > 0 (the .1 rows every distinct omega_e of the headings, the .3 rows
/// each heading's own). The PER = 0 rows are A(infinity); strip theory has no finite A(0) (the 2D
/// heave added mass grows like ln(omega) as omega -> 0), so the PER = -1 rows repeat the lowest
/// frequency's A, as a note says. Throws InputError when ulen is not > 0.
WamitExport write_wamit(const std::filesystem::path& path, const scenario::ShipRaoResult& run, double ulen);

/// One WAMIT file's text and the name it is reported under.
struct WamitText {
  std::string text;
  std::string source;
};
/// A WAMIT database's files; radiation is required, and excitation or both Froude-Krylov and
/// scattering (then X = FK + scattering).
struct WamitTexts {
  std::optional<WamitText> radiation, excitation, froude_krylov, scattering, hydrostatics;
};

/// Parses a WAMIT database with the length ulen [m] and the rho, g the files were made
/// non-dimensional with. Strict: every row must have its fields as numbers, modes 1..6,
/// positive periods (besides -1 and 0 in .1) in a monotonic order with the rows of one period
/// together, no duplicate entries, the six diagonal entries (k, k) at every period of .1, the
/// same periods in .1 and .3 and every heading at every period; |Xbar| and the phase must agree
/// with Re, Im. Throws InputError with file:line for every problem (at most 30, then a count).
/// Entries a file leaves out are zero (WAMIT omits them).
[[nodiscard]] hydrodb::HydrodynamicDatabase parse_wamit_database(const WamitTexts& texts, double ulen, double rho, double g);

/// Reads NAME.1 and the NAME.3, .3fk, .3sc and .hst beside it that exist (parse_wamit_database).
[[nodiscard]] hydrodb::HydrodynamicDatabase read_wamit_database(const std::filesystem::path& radiation_file, double ulen,
                                                                double rho, double g);

}  // namespace seastrip::io

template <>
struct seastrip::EnumNames<seastrip::io::WamitFileKind> {
  using E = io::WamitFileKind;
  static constexpr std::array<EnumName<E>, 5> table{{{E::radiation, ".1"},
                                                     {E::excitation, ".3"},
                                                     {E::froude_krylov, ".3fk"},
                                                     {E::scattering, ".3sc"},
                                                     {E::hydrostatics, ".hst"}}};
};
