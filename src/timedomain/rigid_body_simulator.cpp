// The rigid-body time-domain core (timedomain/rigid_body.hpp): the sum of the force models and
// the three steppers, for the section (3 degrees of freedom) and the ship (6).
#include "seastrip/timedomain/rigid_body.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "seastrip/core/constants.hpp"

namespace seastrip::timedomain {
namespace {

// The per-run state: every model's Run, where its states sit in z, and the factorised inertia.
template <int Dofs>
class Integration {
 public:
  using Vector = BodyVector<Dofs>;
  using Matrix = BodyMatrix<Dofs>;
  using Run = typename BodyForceModel<Dofs>::Run;

  Integration(const Matrix& inertia, const std::vector<std::shared_ptr<const BodyForceModel<Dofs>>>& models,
              const BodyOptions<Dofs>& o, std::size_t steps)
      : held_(o.held), h_(o.time_step) {
    Matrix solve = inertia;
    for (int k = 0; k < Dofs; ++k) {
      if (!held_[static_cast<std::size_t>(k)]) continue;
      solve.row(k).setZero();
      solve.col(k).setZero();
      solve(k, k) = 1.0;
    }
    lu_.compute(solve);
    for (const auto& m : models) {
      runs_.push_back(m->start(o.initial_motions, o.initial_velocities, o.time_step, steps));
      offsets_.push_back(state_size_);
      counts_.push_back(m->state_count());
      state_size_ += m->state_count();
    }
  }

  [[nodiscard]] Eigen::Index state_size() const { return state_size_; }

  /// The models' states at t = 0.
  [[nodiscard]] Eigen::VectorXd initial_states(const std::vector<std::shared_ptr<const BodyForceModel<Dofs>>>& models) const {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(state_size_);
    for (std::size_t m = 0; m < models.size(); ++m) {
      if (counts_[m] > 0) models[m]->initial_states(z.segment(offsets_[m], counts_[m]));
    }
    return z;
  }

  // At stage `fraction` of step n, t = (n + fraction) h.
  Vector acceleration(std::size_t n, double fraction, const Vector& x, const Vector& v, const Eigen::VectorXd& z) {
    return acceleration_at(n, fraction, (static_cast<double>(n) + fraction) * h_, x, v, z);
  }
  // At any time t (the adaptive integrator).
  Vector acceleration_at(double t, const Vector& x, const Vector& v, const Eigen::VectorXd& z) {
    const double steps = std::max(0.0, std::floor(t / h_));
    return acceleration_at(static_cast<std::size_t>(steps), t / h_ - steps, t, x, v, z);
  }
  void state_rates_at(double t, const Vector& x, const Vector& v, const Eigen::VectorXd& z, Eigen::VectorXd& rate) {
    const double steps = std::max(0.0, std::floor(t / h_));
    state_rates(static_cast<std::size_t>(steps), t / h_ - steps, t, x, v, z, rate);
  }
  void state_rates(std::size_t n, double fraction, const Vector& x, const Vector& v, const Eigen::VectorXd& z, Eigen::VectorXd& rate) {
    state_rates(n, fraction, (static_cast<double>(n) + fraction) * h_, x, v, z, rate);
  }

  Vector acceleration_at(std::size_t n, double fraction, double t, const Vector& x, const Vector& v, const Eigen::VectorXd& z) {
    Vector force = Vector::Zero();
    for (std::size_t m = 0; m < runs_.size(); ++m) {
      const BodyEvaluation<Dofs> e{n, fraction, t, x, v, z.segment(offsets_[m], counts_[m])};
      runs_[m]->add_force(e, force);
    }
    for (int k = 0; k < Dofs; ++k) {
      if (held_[static_cast<std::size_t>(k)]) force(k) = 0.0;
    }
    return lu_.solve(force);
  }

  void state_rates(std::size_t n, double fraction, double t, const Vector& x, const Vector& v, const Eigen::VectorXd& z,
                   Eigen::VectorXd& rate) {
    for (std::size_t m = 0; m < runs_.size(); ++m) {
      if (counts_[m] == 0) continue;
      const BodyEvaluation<Dofs> e{n, fraction, t, x, v, z.segment(offsets_[m], counts_[m])};
      runs_[m]->state_rate(e, rate.segment(offsets_[m], counts_[m]));
    }
  }

  void step_starting(std::size_t n, bool half_steps) {
    for (auto& r : runs_) r->step_starting(n, half_steps);
  }
  void step_taken(std::size_t n, const Vector& x, const Vector& v) {
    for (auto& r : runs_) r->step_taken(n, x, v);
  }
  void report(Diagnostics& diagnostics) const {
    for (const auto& r : runs_) r->report(diagnostics);
  }
  [[nodiscard]] const std::vector<std::unique_ptr<Run>>& runs() const { return runs_; }

 private:
  std::array<bool, Dofs> held_;
  double h_;
  Eigen::PartialPivLU<Matrix> lu_;
  std::vector<std::unique_ptr<Run>> runs_;
  std::vector<Eigen::Index> offsets_, counts_;
  Eigen::Index state_size_ = 0;
};

// The integrated state: motions, velocities, internal states.
template <int Dofs>
struct State {
  BodyVector<Dofs> x, v;
  Eigen::VectorXd z;
};

// Vectors of the states' size for the stages, allocated once per run.
struct Workspace {
  explicit Workspace(Eigen::Index n) : z_stage(n), rate2(n), rate3(n), rate4(n) {}
  Eigen::VectorXd z_stage, rate2, rate3, rate4;
};

// Classical RK4 on (x, v, z) with stages at t_n, t_n + h/2 (twice), t_n + h; a1 is the first
// stage's acceleration (already evaluated), rate1 its state rates.
template <int Dofs>
void runge_kutta_step(Integration<Dofs>& in, std::size_t n, double h, State<Dofs>& s, const BodyVector<Dofs>& a1,
                      const Eigen::VectorXd& rate1, Workspace& w) {
  using Vector = BodyVector<Dofs>;
  const bool states = s.z.size() > 0;
  if (states) w.z_stage = s.z + 0.5 * h * rate1;
  const Vector x2 = s.x + 0.5 * h * s.v, v2 = s.v + 0.5 * h * a1;
  const Vector a2 = in.acceleration(n, 0.5, x2, v2, w.z_stage);
  if (states) {
    in.state_rates(n, 0.5, x2, v2, w.z_stage, w.rate2);
    w.z_stage = s.z + 0.5 * h * w.rate2;
  }
  const Vector x3 = s.x + 0.5 * h * v2, v3 = s.v + 0.5 * h * a2;
  const Vector a3 = in.acceleration(n, 0.5, x3, v3, w.z_stage);
  if (states) {
    in.state_rates(n, 0.5, x3, v3, w.z_stage, w.rate3);
    w.z_stage = s.z + h * w.rate3;
  }
  const Vector x4 = s.x + h * v3, v4 = s.v + h * a3;
  const Vector a4 = in.acceleration(n, 1.0, x4, v4, w.z_stage);
  if (states) {
    in.state_rates(n, 1.0, x4, v4, w.z_stage, w.rate4);
    s.z += h / 6.0 * (rate1 + 2.0 * w.rate2 + 2.0 * w.rate3 + w.rate4);
  }
  s.x += h / 6.0 * (s.v + 2.0 * v2 + 2.0 * v3 + v4);
  s.v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

// The rates of the last four steps, newest first, for ABM4.
template <int Dofs>
struct History {
  std::array<BodyVector<Dofs>, 4> velocity, acceleration;
  std::array<Eigen::VectorXd, 4> state_rate;
  void push(const BodyVector<Dofs>& v, const BodyVector<Dofs>& a, const Eigen::VectorXd& rate) {
    std::rotate(velocity.rbegin(), velocity.rbegin() + 1, velocity.rend());
    std::rotate(acceleration.rbegin(), acceleration.rbegin() + 1, acceleration.rend());
    std::rotate(state_rate.rbegin(), state_rate.rbegin() + 1, state_rate.rend());  // swaps, no allocation
    velocity[0] = v;
    acceleration[0] = a;
    state_rate[0] = rate;
  }
};

// ABM4 in PECE form: Adams-Bashforth predictor, evaluation at t_n + h, Adams-Moulton corrector
// (the corrected state is evaluated as the next step's first stage, the last E).
template <int Dofs>
void adams_step(Integration<Dofs>& in, std::size_t n, double h, State<Dofs>& s, const History<Dofs>& p, Workspace& w) {
  using Vector = BodyVector<Dofs>;
  const double c = h / 24.0;
  const auto predict = [](const auto& r) { return 55.0 * r[0] - 59.0 * r[1] + 37.0 * r[2] - 9.0 * r[3]; };
  const auto correct = [](const auto& predicted, const auto& r) { return 9.0 * predicted + 19.0 * r[0] - 5.0 * r[1] + r[2]; };
  const bool states = s.z.size() > 0;
  const Vector x_predicted = s.x + c * predict(p.velocity);
  const Vector v_predicted = s.v + c * predict(p.acceleration);
  if (states) w.z_stage = s.z + c * predict(p.state_rate);
  const Vector a_predicted = in.acceleration(n, 1.0, x_predicted, v_predicted, w.z_stage);
  if (states) {
    in.state_rates(n, 1.0, x_predicted, v_predicted, w.z_stage, w.rate2);
    s.z += c * correct(w.rate2, p.state_rate);
  }
  s.x += c * correct(v_predicted, p.velocity);
  s.v += c * correct(a_predicted, p.acceleration);
}

template <int Dofs>
void check_state(const BodyVector<Dofs>& x, const BodyVector<Dofs>& v, const Eigen::VectorXd& z, double t, double h) {
  const char* body = Dofs == 6 ? "the ship" : "the section";
  const double roll = x(roll_mode<Dofs>);
  if (std::abs(roll) > 0.5 * pi) {
    throw NumericalError(fmt::format(
        "time domain: {} capsized (roll {:.0f} deg) at t = {:.4g} s; check the restoring (GM), the roll damping and the "
        "wave steepness (parametric roll?){}",
        body, roll * 180.0 / pi, t, Dofs == 6 ? ", and at speed give course keeping" : ""));
  }
  if (!x.allFinite() || !v.allFinite() || !z.allFinite() || x.cwiseAbs().maxCoeff() > 1e6) {
    throw NumericalError(
        fmt::format("time domain: the motions of {} diverged at t = {:.4g} s; reduce the time step (now {:.4g} s) or check the inputs",
                    body, t, h));
  }
}

// The step after which progress is reported: every 1 % of the run.
std::size_t progress_interval(std::size_t steps) { return std::max<std::size_t>(1, steps / 100); }

}  // namespace

template <int Dofs>
void BodyOptions<Dofs>::validate(IssueList& issues, const std::string& source) const {
  if (!(time_step > 0.0) || !std::isfinite(time_step)) issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be > 0"});
  if (!(duration > 0.0) || !std::isfinite(duration)) issues.add({source, 0, "duration", fmt::format("{}", duration), "must be > 0"});
  if (record_every < 1) issues.add({source, 0, "record_every", std::to_string(record_every), "must be >= 1"});
  if (!initial_motions.allFinite()) issues.add({source, 0, "initial_motions", "", "must be finite"});
  if (!initial_velocities.allFinite()) issues.add({source, 0, "initial_velocities", "", "must be finite"});
  if (integrator == Integrator::adaptive && !(relative_tolerance > 0.0 && relative_tolerance < 0.01)) {
    issues.add({source, 0, "relative_tolerance", fmt::format("{}", relative_tolerance), "must be in (0, 0.01)"});
  }
}

template <int Dofs>
double largest_mechanical_rate(BodyMatrix<Dofs> inertia, const BodyMatrix<Dofs>& stiffness, const BodyMatrix<Dofs>& damping,
                               const std::array<bool, Dofs>& held) {
  using Matrix = BodyMatrix<Dofs>;
  for (int k = 0; k < Dofs; ++k) {
    if (!held[static_cast<std::size_t>(k)]) continue;
    inertia.row(k).setZero();
    inertia.col(k).setZero();
    inertia(k, k) = 1.0;
  }
  const Eigen::PartialPivLU<Matrix> lu(inertia);
  Matrix k = lu.solve(stiffness), b = lu.solve(damping);
  for (int m = 0; m < Dofs; ++m) {
    if (!held[static_cast<std::size_t>(m)]) continue;
    k.row(m).setZero();
    b.row(m).setZero();
  }
  Eigen::Matrix<double, 2 * Dofs, 2 * Dofs> system = Eigen::Matrix<double, 2 * Dofs, 2 * Dofs>::Zero();
  system.template topRightCorner<Dofs, Dofs>().setIdentity();
  system.template bottomLeftCorner<Dofs, Dofs>() = -k;
  system.template bottomRightCorner<Dofs, Dofs>() = -b;
  return Eigen::EigenSolver<Eigen::Matrix<double, 2 * Dofs, 2 * Dofs>>(system, false).eigenvalues().cwiseAbs().maxCoeff();
}

template <int Dofs>
BodySimulator<Dofs>::BodySimulator(Matrix mass_matrix, std::vector<std::shared_ptr<const Model>> models, Options options)
    : mass_matrix_(std::move(mass_matrix)), models_(std::move(models)), options_(std::move(options)) {
  IssueList issues;
  options_.validate(issues);
  inertia_ = mass_matrix_;
  Matrix stiffness = Matrix::Zero(), damping = Matrix::Zero();
  double rate = 0.0;
  std::string fastest = "the motions (natural frequencies and damping)";
  for (const auto& m : models_) {
    m->check(options_, issues);
    inertia_ += m->added_inertia();
    stiffness += m->linear_stiffness();
    damping += m->linear_damping();
    if (m->fastest_state_rate() > rate) {
      rate = m->fastest_state_rate();
      fastest = "the states of " + m->name();
    }
  }
  if (!inertia_.allFinite()) issues.add({"time domain", 0, "inertia", "", "the mass and added inertia must be finite"});
  if (options_.integrator == Integrator::abm4 && issues.empty()) {
    // ABM4's stability region (timedomain/integrator.hpp): |lambda| h <= 0.8.
    const double mechanical = largest_mechanical_rate<Dofs>(inertia_, stiffness, damping, options_.held);
    if (mechanical >= rate) {
      rate = mechanical;
      fastest = "the motions (natural frequencies and damping)";
    }
    if (rate * options_.time_step > 0.8) {
      issues.add({"time domain", 0, "time_step", fmt::format("{:g}", options_.time_step),
                  fmt::format("too long for the ABM4 integrator: {} have |lambda| = {:.3g} 1/s, |lambda| h = {:.2f} > 0.8; "
                              "reduce the time step to {:.3g} s or use integrator = \"rk4\"",
                              fastest, rate, rate * options_.time_step, 0.8 / rate)});
    }
  }
  issues.throw_if_any();
}

template <int Dofs>
typename BodySimulator<Dofs>::Record BodySimulator<Dofs>::run(const std::function<void(double, double)>& progress,
                                                              const Observer& observer) const {
  return options_.integrator == Integrator::adaptive ? run_adaptive(progress, observer) : run_fixed_step(progress, observer);
}

template <int Dofs>
typename BodySimulator<Dofs>::Record BodySimulator<Dofs>::run_fixed_step(const std::function<void(double, double)>& progress,
                                                                         const Observer& observer) const {
  const double h = options_.time_step;
  const auto steps = static_cast<std::size_t>(std::ceil(options_.duration / h - 1e-9));
  const auto every = static_cast<std::size_t>(options_.record_every);
  Integration<Dofs> in(inertia_, models_, options_, steps);
  State<Dofs> s{options_.initial_motions, options_.initial_velocities, in.initial_states(models_)};
  Record out;
  const auto record = [&](std::size_t n) {
    out.time.push_back(static_cast<double>(n) * h);
    out.motions.push_back(s.x);
    out.velocities.push_back(s.v);
  };
  record(0);
  const bool multistep = options_.integrator == Integrator::abm4;
  History<Dofs> past;
  for (auto& r : past.state_rate) r = s.z;
  Eigen::VectorXd rate1 = s.z;
  Workspace work(in.state_size());
  const std::size_t report = progress_interval(steps);
  for (std::size_t n = 0; n < steps; ++n) {
    const bool runge_kutta = !multistep || n < 3;
    in.step_starting(n, runge_kutta);
    const Vector a1 = in.acceleration(n, 0.0, s.x, s.v, s.z);
    if (s.z.size() > 0) in.state_rates(n, 0.0, s.x, s.v, s.z, rate1);
    if (observer) {
      const BodyEvaluation<Dofs> e{n, 0.0, static_cast<double>(n) * h, s.x, s.v, s.z};
      observer(BodyObservation<Dofs>{e, a1, n % every == 0, in.runs()});
    }
    if (multistep) past.push(s.v, a1, rate1);
    if (runge_kutta) {
      runge_kutta_step(in, n, h, s, a1, rate1, work);
    } else {
      adams_step(in, n, h, s, past, work);
    }
    check_state<Dofs>(s.x, s.v, s.z, static_cast<double>(n + 1) * h, h);
    in.step_taken(n, s.x, s.v);
    if ((n + 1) % every == 0) record(n + 1);
    if (progress && (n + 1) % report == 0) progress(static_cast<double>(n + 1) * h, options_.duration);
  }
  if (observer) {
    in.step_starting(steps, !multistep);
    const Vector a = in.acceleration(steps, 0.0, s.x, s.v, s.z);
    const BodyEvaluation<Dofs> e{steps, 0.0, static_cast<double>(steps) * h, s.x, s.v, s.z};
    observer(BodyObservation<Dofs>{e, a, steps % every == 0, in.runs()});
  }
  in.report(out.diagnostics);
  out.steps = static_cast<long>(steps);
  return out;
}

// Dormand-Prince 5(4) with step-size control (Boost.Odeint) on y = (x, v, z), its output at the
// recorded multiples of the time step; the observer sees those.
template <int Dofs>
typename BodySimulator<Dofs>::Record BodySimulator<Dofs>::run_adaptive(const std::function<void(double, double)>& progress,
                                                                       const Observer& observer) const {
  namespace odeint = boost::numeric::odeint;
  using StateVector = std::vector<double>;
  const double h = options_.time_step;
  const auto steps = static_cast<std::size_t>(std::ceil(options_.duration / h - 1e-9));
  const auto every = static_cast<std::size_t>(options_.record_every);
  Integration<Dofs> in(inertia_, models_, options_, steps);
  const Eigen::Index n_states = in.state_size();
  StateVector y(static_cast<std::size_t>(2 * Dofs + n_states));
  Eigen::Map<Eigen::VectorXd>(y.data(), 2 * Dofs) << options_.initial_motions, options_.initial_velocities;
  Eigen::Map<Eigen::VectorXd>(y.data() + 2 * Dofs, n_states) = in.initial_states(models_);
  Vector x, v;
  Eigen::VectorXd z(n_states), rate(n_states);
  const auto unpack = [&](const StateVector& state) {
    x = Eigen::Map<const Vector>(state.data());
    v = Eigen::Map<const Vector>(state.data() + Dofs);
    z = Eigen::Map<const Eigen::VectorXd>(state.data() + 2 * Dofs, n_states);
  };
  const auto rhs = [&](const StateVector& state, StateVector& rates, double t) {
    unpack(state);
    const Vector a = in.acceleration_at(t, x, v, z);
    Eigen::Map<Vector>(rates.data()) = v;
    Eigen::Map<Vector>(rates.data() + Dofs) = a;
    if (n_states > 0) {
      in.state_rates_at(t, x, v, z, rate);
      Eigen::Map<Eigen::VectorXd>(rates.data() + 2 * Dofs, n_states) = rate;
    }
  };
  std::vector<double> times;
  for (std::size_t n = 0; n <= steps; n += every) times.push_back(static_cast<double>(n) * h);
  Record out;
  std::size_t recorded = 0;
  const std::size_t report = progress_interval(times.size());
  const auto record = [&](const StateVector& state, double t) {
    unpack(state);
    check_state<Dofs>(x, v, z, t, h);
    out.time.push_back(t);
    out.motions.push_back(x);
    out.velocities.push_back(v);
    if (observer) {
      const Vector a = in.acceleration_at(t, x, v, z);
      const BodyEvaluation<Dofs> e{recorded * every, 0.0, t, x, v, z};
      observer(BodyObservation<Dofs>{e, a, true, in.runs()});
    }
    ++recorded;
    if (progress && recorded % report == 0) progress(t, options_.duration);
  };
  auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<StateVector>>(1e-9, options_.relative_tolerance);
  out.steps = static_cast<long>(odeint::integrate_times(stepper, rhs, y, times.begin(), times.end(), h, record));
  in.report(out.diagnostics);
  return out;
}

template struct BodyOptions<3>;
template struct BodyOptions<6>;
template class BodySimulator<3>;
template class BodySimulator<6>;
template double largest_mechanical_rate<3>(BodyMatrix<3>, const BodyMatrix<3>&, const BodyMatrix<3>&, const std::array<bool, 3>&);
template double largest_mechanical_rate<6>(BodyMatrix<6>, const BodyMatrix<6>&, const BodyMatrix<6>&, const std::array<bool, 6>&);

}  // namespace seastrip::timedomain
