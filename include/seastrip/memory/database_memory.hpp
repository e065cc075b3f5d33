#pragma once
/// \file
/// The radiation memory of a body from its hydrodynamic database (hydrodb/database.hpp), at zero
/// speed: K(t) = (2/pi) int_0^inf B(omega) cos(omega t) d omega for every 6x6 entry (B linear
/// between the database's frequencies, linear to 0 at omega = 0, a fitted c / omega^n tail
/// beyond the last one; memory::ShipRetardation), and A(inf) from the database's PER = 0 rows (or
/// omega = inf entries) when it has them, else by Ogilvie's (1964) relation
///   A(inf) = A(omega) + (1/omega) int_0^inf K(t) sin(omega t) dt,
/// averaged over the database's frequencies, the spread reported as the residual. A damping
/// entry that still grows at the database's last frequency (its tail is then a guess) is named
/// in a warning.

#include <string>
#include <vector>

#include "seastrip/hydrodb/database.hpp"
#include "seastrip/memory/radiation_kernels.hpp"

namespace seastrip::memory {

struct DatabaseMemoryOptions {
  double time_step = 0.0;         ///< kernel sampling [s] (half the integrator's step); required > 0
  double relative_cutoff = 1e-4;  ///< K is cut where every entry stays below this fraction of its peak
  double window = 0.0;            ///< computed length [s]; 0 = 60 periods of the damping peak
  /// Reference length [m] that makes rotational entries comparable with translations when
  /// deciding which entries are zero (the body's length or beam).
  double length = 1.0;
  void validate(const std::string& source = "database memory options") const;
};

struct DatabaseMemory {
  RadiationKernels kernels;           ///< K_v = K, no K_d, A_inf (B_inf = C' = 0)
  bool infinite_from_database = false;
  /// Ogilvie's A(inf): max over frequencies and diagonal entries of |A(inf; omega) - A(inf)|
  /// relative to the entry's largest |A(omega)| (0 when the database gives A(inf)).
  double ogilvie_residual = 0.0;
  /// Kramers-Kronig quality of the model on the database's frequencies: the worst diagonal entry's
  /// relative error of B and of A (memory::KramersKronigError).
  double kramers_kronig_damping = 0.0, kramers_kronig_added_mass = 0.0;
  std::vector<std::string> warnings;
};

/// Builds the memory; throws InputError for bad options or a database with fewer than 8 frequencies.
[[nodiscard]] DatabaseMemory database_memory(const hydrodb::HydrodynamicDatabase& database, const DatabaseMemoryOptions& options);

}  // namespace seastrip::memory
