#pragma once
/// \file
/// The time-domain core of a rigid body with six degrees of freedom about an origin O (Cummins
/// 1962): the equations of motion
///
///   (M + sum_m A_m) x'' = sum_m F_m(t, x, x', z_m),     z_m' = f_m(t, x, x', z_m),
///
/// composed of force models (ForceModel; one per physical effect, one file each under
/// timedomain/forces/, as xdyn's force models): linear excitation, linear springs and dampers
/// (restoring, mooring, course keeping), the radiation memory by convolution or state space, the
/// viscous roll damping, the exact wetted hull. A model may move a constant inertia to the left
/// (A_m: the radiation's A_inf) and carry internal states z_m (state-space realisations), which
/// are integrated with the motions. Integrated by ABM4 (default) or RK4 (ShipIntegrator) with
/// the stability check |lambda| h <= 0.8 for ABM4 over the linearised body and every model's
/// states.
///
/// Models are const descriptions; every run gives each model a fresh per-run state
/// (ForceModel::start: histories, caches), so a simulator is const to run and running it twice
/// gives the same record.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"

namespace seastrip::timedomain {

using Matrix6 = strip::Matrix6;
using Vector6 = strip::Vector6;

struct RigidBodyOptions {
  double time_step = 0.0;  ///< h [s], > 0
  double duration = 0.0;   ///< [s], > 0
  ShipIntegrator integrator = ShipIntegrator::abm4;
  int record_every = 1;    ///< store every n-th step
  Vector6 initial_motions = Vector6::Zero();  ///< x(0) [m, rad]; x'(0) = 0
  /// Modes held at zero (e.g. surge when strip theory leaves it out): their equations are
  /// replaced by x_k'' = 0.
  std::array<bool, 6> held{};
  void validate(IssueList& issues, const std::string& source = "time domain") const;
};

/// One evaluation of the equations of motion: the stage of step n at (n + fraction) h.
struct Evaluation {
  std::size_t step = 0;   ///< n: the step from t_n = n h to t_n + h
  double fraction = 0.0;  ///< 0, 1/2 (RK4's middle stages) or 1
  double time = 0.0;      ///< (n + fraction) h [s]
  const Vector6& x;       ///< motions of O [m, rad]
  const Vector6& v;       ///< their rates
  /// The model's own states at this stage (empty for models without states).
  Eigen::Ref<const Eigen::VectorXd> states;
};

/// A force on the body. Implementations are immutable; a run's mutable state lives in the Run
/// that start() returns.
class ForceModel {
 public:
  class Run {
   public:
    virtual ~Run() = default;
    /// Adds the model's generalised force about O [N, N m] at the evaluation.
    virtual void add_force(const Evaluation& e, Vector6& force) = 0;
    /// z' at the evaluation, for models with states.
    virtual void state_rate(const Evaluation& e, Eigen::Ref<Eigen::VectorXd> rate) {
      (void)e;
      rate.setZero();
    }
    /// Before the first evaluation of step n; `half_steps`: the step evaluates t_n + h/2 (RK4).
    virtual void step_starting(std::size_t n, bool half_steps) {
      (void)n;
      (void)half_steps;
    }
    /// After step n, with the state at t_{n+1} = (n + 1) h.
    virtual void step_taken(std::size_t n, const Vector6& x, const Vector6& v) {
      (void)n;
      (void)x;
      (void)v;
    }
    /// At the end of the run: warnings with the time and a hint (a deck under water, ...).
    virtual void report(std::vector<std::string>& warnings) const { (void)warnings; }
  };

  virtual ~ForceModel() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// A run of `steps` steps of h [s] from x0 at rest.
  [[nodiscard]] virtual std::unique_ptr<Run> start(const Vector6& x0, double time_step, std::size_t steps) const = 0;
  /// Inertia moved to the left-hand side (A_inf of the radiation) [kg, kg m, kg m^2].
  [[nodiscard]] virtual Matrix6 added_inertia() const { return Matrix6::Zero(); }
  /// -dF/dx and -dF/dx' at rest, for the integrator's stability check.
  [[nodiscard]] virtual Matrix6 linear_stiffness() const { return Matrix6::Zero(); }
  [[nodiscard]] virtual Matrix6 linear_damping() const { return Matrix6::Zero(); }
  /// Number of internal states and the largest |eigenvalue| of their dynamics [1/s].
  [[nodiscard]] virtual int state_count() const { return 0; }
  [[nodiscard]] virtual double fastest_state_rate() const { return 0.0; }
  /// Adds what makes this model unusable with `options` (a kernel sampled at another step, ...).
  virtual void check(const RigidBodyOptions& options, IssueList& issues) const {
    (void)options;
    (void)issues;
  }
};

/// What an observer sees at the first stage of every step n = 0 .. steps (the last at the end
/// of the run): the state at t_n, its acceleration, whether t_n is recorded, and every model's
/// run (in the order of the models), for what a run publishes (WettedHullRun's station forces).
struct Observation {
  const Evaluation& evaluation;
  const Vector6& acceleration;  ///< x'' [m/s^2, rad/s^2]
  bool recorded = false;        ///< n is a multiple of record_every
  const std::vector<std::unique_ptr<ForceModel::Run>>& runs;
};

/// What a run records every `record_every` steps.
struct RigidBodyRecord {
  std::vector<double> time;        ///< [s]
  std::vector<Vector6> motions;    ///< x of O [m, rad]
  std::vector<Vector6> velocities; ///< x'
  std::vector<std::string> warnings;  ///< the models' reports
};

class RigidBodySimulator {
 public:
  /// `mass_matrix`: the rigid-body M about O. Throws InputError with every problem: the options,
  /// each model's check, and for ABM4 the stability limit (with the step that would do).
  RigidBodySimulator(Matrix6 mass_matrix, std::vector<std::shared_ptr<const ForceModel>> models, RigidBodyOptions options);

  /// Integrates from rest; `progress(t, duration)` every 1 % of the run; `observer` at every
  /// step's first stage and at the end (Observation). Throws NumericalError with the time on
  /// capsize (|roll| > 90 deg) or divergence.
  [[nodiscard]] RigidBodyRecord run(const std::function<void(double, double)>& progress = {},
                                    const std::function<void(const Observation&)>& observer = {}) const;

  [[nodiscard]] const RigidBodyOptions& options() const noexcept { return options_; }
  /// M + sum of the models' added inertia.
  [[nodiscard]] const Matrix6& inertia() const noexcept { return inertia_; }

 private:
  Matrix6 mass_matrix_, inertia_;
  std::vector<std::shared_ptr<const ForceModel>> models_;
  RigidBodyOptions options_;
};

/// Largest |lambda| of x' = v, (M + A) v' = -K x - B v with the held modes removed: what ABM4's
/// stability limit |lambda| h <= 0.8 is checked against.
[[nodiscard]] double largest_mechanical_rate(Matrix6 inertia, const Matrix6& stiffness, const Matrix6& damping,
                                             const std::array<bool, 6>& held);

}  // namespace seastrip::timedomain
