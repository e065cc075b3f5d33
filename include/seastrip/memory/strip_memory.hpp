#pragma once
/// \file
/// Time-domain radiation of a ship at forward speed from the 2D sections' memory (the exact
/// time-domain counterpart of Salvesen-Tuck-Faltinsen; docs/theory/strip-theory.md section 9).
///
/// Each section's radiation momentum per unit length is mu = a_inf V + int_0^t Lambda(t - tau)
/// V(tau) d tau with Lambda(t) = int_0^t K_2D(s) ds (so that its transform is
/// a(omega) - a_inf - i b(omega)/omega = m(omega) - a_inf), V = P eta' - U P' eta the section's
/// velocity relative to the water, and the section force is f = -(d/dt - U d/dx) mu. Integrated
/// along the ship (by parts, as in the frequency domain):
///
///   F_rad = -A_inf eta'' - B_inf(U) eta' - C'(U) eta - int K_v(t - tau) eta'(tau) d tau
///           - int K_d(t - tau) eta(tau) d tau,
///   K_v = sum_s w_s (P^T K_s P + U P'^T Lambda_s P),
///   K_d = -sum_s w_s (U P^T K_s P' + U^2 P'^T Lambda_s P')   (+ transom terms when selected).
///
/// Unlike a global kernel of B(omega; U) - B_inf(U) (ship_memory.hpp) this reproduces STF's speed
/// terms, including the U/omega^2 and U^2/omega^2 ones, up to the sections' own Kramers-Kronig
/// accuracy and the truncation of Lambda (which decays like 1/t in deep water; in finite depth it
/// tends to b(0) > 0, which is why the ship simulation refuses speed there). `model_added_mass` /
/// `model_damping` give the frequency response of exactly what the time domain integrates.

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "seastrip/memory/radiation_kernels.hpp"
#include "seastrip/memory/retardation.hpp"
#include "seastrip/memory/state_space.hpp"
#include "seastrip/strip/loads.hpp"
#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::memory {

/// Where a SectionRadiationCache keeps the sections' data between processes (a directory of
/// files: io::DirectoryRadiationStore). Called from several threads at once.
class SectionRadiationStore {
 public:
  virtual ~SectionRadiationStore() = default;
  /// The data saved under `key`, or null when there are none (or none this build can trust).
  [[nodiscard]] virtual std::shared_ptr<const RadiationData> load(const std::string& key) = 0;
  /// Keeps `data` under `key`; a store that cannot write says so in its own report, it never
  /// throws (the cache is an optimisation).
  virtual void save(const std::string& key, const RadiationData& data) = 0;
};

/// The sections' radiation coefficients (compute_radiation_coefficients on the automatic
/// frequency grid) kept across memory builds, so that the cases of a sweep solve each section
/// once whatever their speed, waves or time step (the 2D data do not depend on them; the kernels
/// are sampled from the data for each build), and, with a store, across runs. Keyed by what the
/// data hold, the section's panels, the solver's options and the frequencies; thread-safe: a key
/// is computed once, concurrent requests for it wait.
class SectionRadiationCache {
 public:
  explicit SectionRadiationCache(std::shared_ptr<SectionRadiationStore> store = nullptr) : store_(std::move(store)) {}
  [[nodiscard]] std::shared_ptr<const RadiationData> get(const bem2d::SectionSolver& solver, const std::vector<double>& omegas);
  [[nodiscard]] std::size_t computed() const;  ///< sections solved (misses of the cache and of the store)
  [[nodiscard]] std::size_t reused() const;    ///< requests served from memory
  [[nodiscard]] std::size_t loaded() const;    ///< sections read from the store

 private:
  std::shared_ptr<SectionRadiationStore> store_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_future<std::shared_ptr<const RadiationData>>> entries_;
  std::size_t computed_ = 0, reused_ = 0, loaded_ = 0;
};

struct StripMemoryOptions {
  /// Kernel sampling step [s] (the time integrator uses half its step); required > 0.
  double time_step = 0.0;
  int frequencies = 200;          ///< BEM frequencies per section (automatic_frequency_grid)
  double relative_cutoff = 1e-4;  ///< per-section K cut-off (RetardationOptions)
  /// Length of the kernels [s]; 0 = the longest section cut-off times 3 (Lambda decays slowly).
  double window = 0.0;
  /// Shared sections' data (a sweep's); null: every build solves its sections.
  std::shared_ptr<SectionRadiationCache> cache;
  void validate(const std::string& source = "strip memory options") const;
};

/// The radiation part of the vertical loads at each cut of a strip::VerticalLoadModel, in the
/// form of the global terms: row 0 shear force, row 1 bending moment; the fluid load is
/// -A eta'' - B eta' - C eta - int K_v eta' - int K_d eta. From each section's momentum mu_s:
/// -d/dt of its integral over the forward part and -U times its flux through the cut
/// (strip/loads.hpp; docs/theory/strip-theory.md section 10).
struct LoadRadiation {
  using Rows = Eigen::Matrix<double, 2, 6>;
  struct Cut {
    Rows added_mass = Rows::Zero(), damping = Rows::Zero(), stiffness = Rows::Zero();
    std::vector<Rows> velocity_kernel, displacement_kernel;  ///< at n dt, like StripMemory's
  };
  std::vector<Cut> cuts;
};

class StripMemory {
 public:
  StripMemory(const strip::ShipModel& ship, double speed, const StripMemoryOptions& options,
              const std::function<void(std::size_t, std::size_t)>& progress = {});

  [[nodiscard]] double time_step() const noexcept { return kernels_.time_step; }
  [[nodiscard]] std::size_t samples() const noexcept { return kernels_.samples(); }
  [[nodiscard]] double speed() const noexcept { return speed_; }
  [[nodiscard]] const strip::InfiniteFrequencyTerms& infinite() const noexcept { return kernels_.infinite; }
  /// The global 6x6 memory: K_v, K_d, A_inf, B_inf(U), C'(U) about O.
  [[nodiscard]] const RadiationKernels& kernels() const noexcept { return kernels_; }
  /// K_v(n dt), K_d(n dt) [6x6 about O].
  [[nodiscard]] const strip::Matrix6& velocity_kernel(std::size_t n) const { return kernels_.velocity[n]; }
  [[nodiscard]] const strip::Matrix6& displacement_kernel(std::size_t n) const { return kernels_.displacement[n]; }
  /// The added mass and damping the time-domain model has at omega_e (exact transforms of the
  /// sampled kernels), to compare with strip::radiation_coefficients.
  [[nodiscard]] strip::Matrix6 model_added_mass(double omega) const { return kernels_.model_added_mass(omega); }
  [[nodiscard]] strip::Matrix6 model_damping(double omega) const { return kernels_.model_damping(omega); }
  /// Radiation terms of the vertical loads at the cuts of `loads` (same ship, speed and sampling).
  [[nodiscard]] LoadRadiation vertical_load_radiation(const strip::VerticalLoadModel& loads) const;
  /// Worst Kramers-Kronig error of the sections' heave damping and added mass above 0.1 of their
  /// peak frequency, relative to the largest section's values (small end sections weigh little).
  [[nodiscard]] double section_kramers_kronig_damping() const noexcept { return section_kk_damping_; }
  [[nodiscard]] double section_kramers_kronig_added_mass() const noexcept { return section_kk_added_mass_; }

 private:
  double speed_ = 0.0;
  RadiationKernels kernels_;
  /// Per immersed station: x [m from midship], hull index, the heave rows of K_2D(n dt) and Lambda(n dt), a_inf.
  struct SectionMemory {
    double x = 0.0;
    std::size_t hull_index = 0;
    /// The heave force's row of K(t) and of Lambda(t) = int_0^t K at the ship's samples: all
    /// vertical_load_radiation uses (whole matrices had been three times the memory to fault in).
    std::vector<Eigen::RowVector3d> heave_kernel, heave_integrated_kernel;
    Eigen::Matrix3d added_mass_infinite = Eigen::Matrix3d::Zero();
  };
  std::vector<SectionMemory> sections_;
  /// K_v, K_d and sections_ from the sections' K(t), `count` samples (strip_memory.cpp).
  void assemble_ship_kernels(const strip::ShipModel& ship, const std::vector<RetardationFunctions>& kernels, std::size_t count);
  double section_kk_damping_ = 0.0, section_kk_added_mass_ = 0.0;
};

/// The second radiation engine for ships: every active entry of K_v and K_d as a linear system
/// x' = A x + B u, y = C x (memory::realise_kernel, Kung's Hankel-SVD realisation as for the 2D
/// sections), driven by u = eta_j' (K_v) or eta_j (K_d); the memory force on mode k is -sum y.
/// The cost per step is then independent of the memory window. The Lambda parts of the kernels
/// decay slowly (like 1/t up to the window), so a fit may need a higher order or fail (the
/// error names the entry; the convolution engine always works). A 1 % L2 fit of K is accurate
/// where the damping is large (heave, pitch: TD = FD 0.25 %) but not relative to the tiny wave
/// damping of roll and sway at low frequency (S-175: B44 +19 % at omega_roll), which parametric
/// roll depends on: compare model_damping with StripMemory's before trusting roll results.
class ShipStateSpace {
 public:
  /// Default fit target 1 % (relative L2 error of each kernel entry: the Lambda tails of the pitch
  /// and yaw rows, cut at the memory window, cannot be fitted to the 2D kernels' 0.1 %), orders
  /// up to 40; the resulting A, B are checked against strip theory in the validation tests.
  explicit ShipStateSpace(const RadiationKernels& kernels, const StateSpaceOptions& options = {0.01, 40});
  explicit ShipStateSpace(const StripMemory& memory, const StateSpaceOptions& options = {0.01, 40})
      : ShipStateSpace(memory.kernels(), options) {}
  struct Entry {
    int row = 0, column = 0;
    bool velocity = true;  ///< K_v (driven by eta') or K_d (by eta)
    KernelRealisation realisation;
  };
  [[nodiscard]] const std::vector<Entry>& entries() const noexcept { return entries_; }
  [[nodiscard]] int total_order() const noexcept { return total_order_; }
  /// A_inf, B_inf(U), C'(U) of the memory it realises.
  [[nodiscard]] const strip::InfiniteFrequencyTerms& infinite() const noexcept { return infinite_; }
  /// Added mass and damping of the time-domain model with this engine (compare with
  /// StripMemory::model_added_mass / model_damping and strip theory).
  [[nodiscard]] strip::Matrix6 model_added_mass(double omega) const;
  [[nodiscard]] strip::Matrix6 model_damping(double omega) const;

 private:
  [[nodiscard]] strip::Matrix6c response(double omega) const;
  strip::InfiniteFrequencyTerms infinite_;
  std::vector<Entry> entries_;
  int total_order_ = 0;
};

}  // namespace seastrip::memory
