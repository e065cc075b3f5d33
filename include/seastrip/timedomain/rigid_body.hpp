#pragma once
/// \file
/// The time-domain core of a rigid body (Cummins 1962), shared by the ship (six degrees of
/// freedom about an origin O: surge, sway, heave, roll, pitch, yaw) and the section (three per
/// unit length: sway and heave of G, roll about G): the equations of motion
///
///   (M + sum_m A_m) x'' = sum_m F_m(t, x, x', z_m),     z_m' = f_m(t, x, x', z_m),
///
/// composed of force models (BodyForceModel; one per physical effect, one file each under
/// timedomain/forces/, as xdyn's force models): linear excitation, linear springs and dampers
/// (restoring, mooring, course keeping), the radiation memory by convolution or state space, the
/// viscous roll damping, the exact wetted hull or section. A model may move a constant inertia to
/// the left (A_m: the radiation's A_inf) and carry internal states z_m (state-space
/// realisations), which are integrated with the motions. Integrated by RK4, ABM4 or the adaptive
/// Dormand-Prince method (timedomain/integrator.hpp), with the stability check |lambda| h <= 0.8
/// for ABM4 over the linearised body and every model's states.
///
/// Everything is templated on the number of degrees of freedom, Dofs = 6 (ship) or 3 (section);
/// the unsuffixed names (ForceModel, Evaluation, RigidBodySimulator, ...) are the ship's, the
/// Section* names the section's.
///
/// Models are const descriptions; every run gives each model a fresh per-run state
/// (BodyForceModel::start: histories, caches), so a simulator is const to run and running it twice
/// gives the same record.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/timedomain/diagnostics.hpp"
#include "seastrip/timedomain/integrator.hpp"

namespace seastrip::timedomain {

template <int Dofs>
using BodyVector = Eigen::Matrix<double, Dofs, 1>;
template <int Dofs>
using BodyMatrix = Eigen::Matrix<double, Dofs, Dofs>;
using Matrix6 = BodyMatrix<6>;
using Vector6 = BodyVector<6>;

/// The index of roll among the degrees of freedom (for the capsize check).
template <int Dofs>
constexpr int roll_mode = Dofs == 6 ? 3 : 2;

template <int Dofs>
struct BodyOptions {
  static_assert(Dofs == 3 || Dofs == 6, "a section has 3 degrees of freedom, a ship 6");
  double time_step = 0.0;  ///< h [s], > 0 (the adaptive integrator: the recording interval)
  double duration = 0.0;   ///< [s], > 0
  Integrator integrator = Integrator::abm4;
  double relative_tolerance = 1e-7;  ///< of the adaptive integrator, in (0, 0.01)
  int record_every = 1;    ///< store every n-th step
  BodyVector<Dofs> initial_motions = BodyVector<Dofs>::Zero();     ///< x(0) [m, rad]
  BodyVector<Dofs> initial_velocities = BodyVector<Dofs>::Zero();  ///< x'(0) [m/s, rad/s]
  /// Modes held at zero (e.g. surge when strip theory leaves it out): their equations are
  /// replaced by x_k'' = 0.
  std::array<bool, Dofs> held{};
  void validate(IssueList& issues, const std::string& source = "time domain") const;
};

/// One evaluation of the equations of motion: the stage of step n at (n + fraction) h. The
/// fixed-step integrators evaluate at fractions 0, 1/2 (RK4's middle stages) and 1; the adaptive
/// one anywhere in [0, 1).
template <int Dofs>
struct BodyEvaluation {
  std::size_t step = 0;   ///< n: the step from t_n = n h to t_n + h
  double fraction = 0.0;
  double time = 0.0;      ///< (n + fraction) h [s]
  const BodyVector<Dofs>& x;  ///< motions [m, rad]
  const BodyVector<Dofs>& v;  ///< their rates
  /// The model's own states at this stage (empty for models without states).
  Eigen::Ref<const Eigen::VectorXd> states;
};

/// A force on the body. Implementations are immutable; a run's mutable state lives in the Run
/// that start() returns.
template <int Dofs>
class BodyForceModel {
 public:
  using Vector = BodyVector<Dofs>;
  using Matrix = BodyMatrix<Dofs>;
  using Evaluation = BodyEvaluation<Dofs>;
  using Options = BodyOptions<Dofs>;

  class Run {
   public:
    virtual ~Run() = default;
    /// Adds the model's generalised force [N, N m] at the evaluation.
    virtual void add_force(const Evaluation& e, Vector& force) = 0;
    /// z' at the evaluation, for models with states.
    virtual void state_rate(const Evaluation& e, Eigen::Ref<Eigen::VectorXd> rate) {
      (void)e;
      rate.setZero();
    }
    /// Before the first evaluation of step n; `half_steps`: the step evaluates t_n + h/2 (RK4).
    /// Not called by the adaptive integrator.
    virtual void step_starting(std::size_t n, bool half_steps) {
      (void)n;
      (void)half_steps;
    }
    /// After step n, with the state at t_{n+1} = (n + 1) h. Not called by the adaptive
    /// integrator.
    virtual void step_taken(std::size_t n, const Vector& x, const Vector& v) {
      (void)n;
      (void)x;
      (void)v;
    }
    /// At the end of the run: warnings with the time and a hint (a deck under water, ...;
    /// timedomain/physics_checks.hpp).
    virtual void report(Diagnostics& diagnostics) const { (void)diagnostics; }
  };

  virtual ~BodyForceModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// A run of `steps` steps of h [s] from the motions x0 and velocities v0.
  [[nodiscard]] virtual std::unique_ptr<Run> start(const Vector& x0, const Vector& v0, double time_step, std::size_t steps) const = 0;
  /// Inertia moved to the left-hand side (A_inf of the radiation) [kg, kg m, kg m^2].
  [[nodiscard]] virtual Matrix added_inertia() const { return Matrix::Zero(); }
  /// -dF/dx and -dF/dx' at rest, for the integrator's stability check.
  [[nodiscard]] virtual Matrix linear_stiffness() const { return Matrix::Zero(); }
  [[nodiscard]] virtual Matrix linear_damping() const { return Matrix::Zero(); }
  /// Number of internal states and the largest |eigenvalue| of their dynamics [1/s].
  [[nodiscard]] virtual int state_count() const { return 0; }
  [[nodiscard]] virtual double fastest_state_rate() const { return 0.0; }
  /// The internal states at t = 0 (0 unless the model starts in a periodic state).
  virtual void initial_states(Eigen::Ref<Eigen::VectorXd> states) const { states.setZero(); }
  /// Adds what makes this model unusable with `options` (a kernel sampled at another step, a
  /// stored history under the adaptive integrator, ...).
  virtual void check(const Options& options, IssueList& issues) const {
    (void)options;
    (void)issues;
  }
};

/// What an observer sees at the first stage of every step n = 0 .. steps (the last at the end
/// of the run; the adaptive integrator: at every recorded time): the state at t_n, its
/// acceleration, whether t_n is recorded, and every model's run (in the order of the models),
/// for what a run publishes (WettedHullRun's station forces).
template <int Dofs>
struct BodyObservation {
  const BodyEvaluation<Dofs>& evaluation;
  const BodyVector<Dofs>& acceleration;  ///< x'' [m/s^2, rad/s^2]
  bool recorded = false;                 ///< n is a multiple of record_every
  const std::vector<std::unique_ptr<typename BodyForceModel<Dofs>::Run>>& runs;
};

/// What a run records every `record_every` steps.
template <int Dofs>
struct BodyRecord {
  std::vector<double> time;                   ///< [s]
  std::vector<BodyVector<Dofs>> motions;      ///< x [m, rad]
  std::vector<BodyVector<Dofs>> velocities;   ///< x'
  Diagnostics diagnostics;                    ///< the models' reports
  long steps = 0;                             ///< steps taken (accepted steps of the adaptive integrator)
};

template <int Dofs>
class BodySimulator {
 public:
  using Vector = BodyVector<Dofs>;
  using Matrix = BodyMatrix<Dofs>;
  using Model = BodyForceModel<Dofs>;
  using Options = BodyOptions<Dofs>;
  using Record = BodyRecord<Dofs>;
  using Observer = std::function<void(const BodyObservation<Dofs>&)>;

  /// `mass_matrix`: the rigid-body M. Throws InputError with every problem: the options, each
  /// model's check, and for ABM4 the stability limit (with the step that would do).
  BodySimulator(Matrix mass_matrix, std::vector<std::shared_ptr<const Model>> models, Options options);

  /// Integrates from the initial state; `progress(t, duration)` every 1 % of the run; `observer`
  /// at every step's first stage and at the end (BodyObservation). Throws NumericalError with
  /// the time on capsize (|roll| > 90 deg) or divergence.
  [[nodiscard]] Record run(const std::function<void(double, double)>& progress = {}, const Observer& observer = {}) const;

  [[nodiscard]] const Options& options() const noexcept { return options_; }
  /// M + sum of the models' added inertia.
  [[nodiscard]] const Matrix& inertia() const noexcept { return inertia_; }

 private:
  [[nodiscard]] Record run_fixed_step(const std::function<void(double, double)>& progress, const Observer& observer) const;
  [[nodiscard]] Record run_adaptive(const std::function<void(double, double)>& progress, const Observer& observer) const;

  Matrix mass_matrix_, inertia_;
  std::vector<std::shared_ptr<const Model>> models_;
  Options options_;
};

/// Largest |lambda| of x' = v, (M + A) v' = -K x - B v with the held modes removed: what ABM4's
/// stability limit |lambda| h <= 0.8 is checked against.
template <int Dofs>
[[nodiscard]] double largest_mechanical_rate(BodyMatrix<Dofs> inertia, const BodyMatrix<Dofs>& stiffness,
                                             const BodyMatrix<Dofs>& damping, const std::array<bool, Dofs>& held);

// The ship's names (6 degrees of freedom about O).
using RigidBodyOptions = BodyOptions<6>;
using Evaluation = BodyEvaluation<6>;
using ForceModel = BodyForceModel<6>;
using Observation = BodyObservation<6>;
using RigidBodyRecord = BodyRecord<6>;
using RigidBodySimulator = BodySimulator<6>;

// The section's names (sway, heave of G, roll about G, per unit length).
using Vector3 = BodyVector<3>;
using Matrix3 = BodyMatrix<3>;
using SectionBodyOptions = BodyOptions<3>;
using SectionEvaluation = BodyEvaluation<3>;
using SectionForceModel = BodyForceModel<3>;
using SectionObservation = BodyObservation<3>;
using SectionRecord = BodyRecord<3>;
using SectionBodySimulator = BodySimulator<3>;

extern template class BodySimulator<3>;
extern template class BodySimulator<6>;

}  // namespace seastrip::timedomain
