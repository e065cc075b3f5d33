// The rigid-body time-domain core (timedomain/rigid_body.hpp): the sum of the force models and
// the two steppers.
#include "seastrip/timedomain/rigid_body.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace seastrip::timedomain {
namespace {

// The per-run state: every model's Run, where its states sit in z, and the factorised inertia.
class Integration {
 public:
  Integration(const Matrix6& inertia, const std::vector<std::shared_ptr<const ForceModel>>& models, const RigidBodyOptions& o,
              std::size_t steps)
      : held_(o.held) {
    Matrix6 solve = inertia;
    for (int k = 0; k < 6; ++k) {
      if (!held_[static_cast<std::size_t>(k)]) continue;
      solve.row(k).setZero();
      solve.col(k).setZero();
      solve(k, k) = 1.0;
    }
    lu_.compute(solve);
    for (const auto& m : models) {
      runs_.push_back(m->start(o.initial_motions, o.time_step, steps));
      offsets_.push_back(state_size_);
      counts_.push_back(m->state_count());
      state_size_ += m->state_count();
    }
  }

  [[nodiscard]] Eigen::Index state_size() const { return state_size_; }

  Vector6 acceleration(std::size_t n, double fraction, double h, const Vector6& x, const Vector6& v, const Eigen::VectorXd& z) {
    Vector6 force = Vector6::Zero();
    for (std::size_t m = 0; m < runs_.size(); ++m) {
      const Evaluation e{n, fraction, (static_cast<double>(n) + fraction) * h, x, v, z.segment(offsets_[m], counts_[m])};
      runs_[m]->add_force(e, force);
    }
    for (int k = 0; k < 6; ++k) {
      if (held_[static_cast<std::size_t>(k)]) force(k) = 0.0;
    }
    return lu_.solve(force);
  }

  void state_rates(std::size_t n, double fraction, double h, const Vector6& x, const Vector6& v, const Eigen::VectorXd& z,
                   Eigen::VectorXd& rate) {
    for (std::size_t m = 0; m < runs_.size(); ++m) {
      if (counts_[m] == 0) continue;
      const Evaluation e{n, fraction, (static_cast<double>(n) + fraction) * h, x, v, z.segment(offsets_[m], counts_[m])};
      runs_[m]->state_rate(e, rate.segment(offsets_[m], counts_[m]));
    }
  }

  void step_starting(std::size_t n, bool half_steps) {
    for (auto& r : runs_) r->step_starting(n, half_steps);
  }
  void step_taken(std::size_t n, const Vector6& x, const Vector6& v) {
    for (auto& r : runs_) r->step_taken(n, x, v);
  }
  void report(std::vector<std::string>& warnings) const {
    for (const auto& r : runs_) r->report(warnings);
  }
  [[nodiscard]] const std::vector<std::unique_ptr<ForceModel::Run>>& runs() const { return runs_; }

 private:
  std::array<bool, 6> held_;
  Eigen::PartialPivLU<Matrix6> lu_;
  std::vector<std::unique_ptr<ForceModel::Run>> runs_;
  std::vector<Eigen::Index> offsets_, counts_;
  Eigen::Index state_size_ = 0;
};

// The integrated state: motions, velocities, internal states.
struct State {
  Vector6 x, v;
  Eigen::VectorXd z;
};

// Vectors of the states' size for the stages, allocated once per run.
struct Workspace {
  explicit Workspace(Eigen::Index n) : z_stage(n), rate2(n), rate3(n), rate4(n) {}
  Eigen::VectorXd z_stage, rate2, rate3, rate4;
};

// Classical RK4 on (x, v, z) with stages at t_n, t_n + h/2 (twice), t_n + h; a1 is the first
// stage's acceleration (already evaluated), rate1 its state rates.
void runge_kutta_step(Integration& in, std::size_t n, double h, State& s, const Vector6& a1, const Eigen::VectorXd& rate1,
                      Workspace& w) {
  const bool states = s.z.size() > 0;
  if (states) w.z_stage = s.z + 0.5 * h * rate1;
  const Vector6 x2 = s.x + 0.5 * h * s.v, v2 = s.v + 0.5 * h * a1;
  const Vector6 a2 = in.acceleration(n, 0.5, h, x2, v2, w.z_stage);
  if (states) {
    in.state_rates(n, 0.5, h, x2, v2, w.z_stage, w.rate2);
    w.z_stage = s.z + 0.5 * h * w.rate2;
  }
  const Vector6 x3 = s.x + 0.5 * h * v2, v3 = s.v + 0.5 * h * a2;
  const Vector6 a3 = in.acceleration(n, 0.5, h, x3, v3, w.z_stage);
  if (states) {
    in.state_rates(n, 0.5, h, x3, v3, w.z_stage, w.rate3);
    w.z_stage = s.z + h * w.rate3;
  }
  const Vector6 x4 = s.x + h * v3, v4 = s.v + h * a3;
  const Vector6 a4 = in.acceleration(n, 1.0, h, x4, v4, w.z_stage);
  if (states) {
    in.state_rates(n, 1.0, h, x4, v4, w.z_stage, w.rate4);
    s.z += h / 6.0 * (rate1 + 2.0 * w.rate2 + 2.0 * w.rate3 + w.rate4);
  }
  s.x += h / 6.0 * (s.v + 2.0 * v2 + 2.0 * v3 + v4);
  s.v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

// The rates of the last four steps, newest first, for ABM4.
struct History {
  std::array<Vector6, 4> velocity, acceleration;
  std::array<Eigen::VectorXd, 4> state_rate;
  void push(const Vector6& v, const Vector6& a, const Eigen::VectorXd& rate) {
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
void adams_step(Integration& in, std::size_t n, double h, State& s, const History& p, Workspace& w) {
  const double c = h / 24.0;
  const auto predict = [](const auto& r) { return 55.0 * r[0] - 59.0 * r[1] + 37.0 * r[2] - 9.0 * r[3]; };
  const auto correct = [](const auto& predicted, const auto& r) { return 9.0 * predicted + 19.0 * r[0] - 5.0 * r[1] + r[2]; };
  const bool states = s.z.size() > 0;
  const Vector6 x_predicted = s.x + c * predict(p.velocity);
  const Vector6 v_predicted = s.v + c * predict(p.acceleration);
  if (states) w.z_stage = s.z + c * predict(p.state_rate);
  const Vector6 a_predicted = in.acceleration(n, 1.0, h, x_predicted, v_predicted, w.z_stage);
  if (states) {
    in.state_rates(n, 1.0, h, x_predicted, v_predicted, w.z_stage, w.rate2);
    s.z += c * correct(w.rate2, p.state_rate);
  }
  s.x += c * correct(v_predicted, p.velocity);
  s.v += c * correct(a_predicted, p.acceleration);
}

void check_state(const State& s, double t) {
  if (std::abs(s.x(3)) > 0.5 * pi) {
    throw NumericalError(fmt::format(
        "time domain: the body capsized (roll {:.0f} deg) at t = {:.4g} s; check the restoring (GM), the roll damping and the "
        "wave steepness (parametric roll?), and at speed give course keeping",
        s.x(3) * 180.0 / pi, t));
  }
  if (!s.x.allFinite() || !s.v.allFinite() || !s.z.allFinite() || s.x.cwiseAbs().maxCoeff() > 1e6) {
    throw NumericalError(fmt::format("time domain: the motions diverged at t = {:.4g} s; reduce the time step", t));
  }
}

}  // namespace

void RigidBodyOptions::validate(IssueList& issues, const std::string& source) const {
  if (!(time_step > 0.0) || !std::isfinite(time_step)) issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be > 0"});
  if (!(duration > 0.0) || !std::isfinite(duration)) issues.add({source, 0, "duration", fmt::format("{}", duration), "must be > 0"});
  if (record_every < 1) issues.add({source, 0, "record_every", std::to_string(record_every), "must be >= 1"});
  if (!initial_motions.allFinite()) issues.add({source, 0, "initial_motions", "", "must be finite"});
}

double largest_mechanical_rate(Matrix6 inertia, const Matrix6& stiffness, const Matrix6& damping, const std::array<bool, 6>& held) {
  for (int k = 0; k < 6; ++k) {
    if (!held[static_cast<std::size_t>(k)]) continue;
    inertia.row(k).setZero();
    inertia.col(k).setZero();
    inertia(k, k) = 1.0;
  }
  const Eigen::PartialPivLU<Matrix6> lu(inertia);
  Matrix6 k = lu.solve(stiffness), b = lu.solve(damping);
  for (int m = 0; m < 6; ++m) {
    if (!held[static_cast<std::size_t>(m)]) continue;
    k.row(m).setZero();
    b.row(m).setZero();
  }
  Eigen::Matrix<double, 12, 12> system = Eigen::Matrix<double, 12, 12>::Zero();
  system.topRightCorner<6, 6>().setIdentity();
  system.bottomLeftCorner<6, 6>() = -k;
  system.bottomRightCorner<6, 6>() = -b;
  return Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>>(system, false).eigenvalues().cwiseAbs().maxCoeff();
}

RigidBodySimulator::RigidBodySimulator(Matrix6 mass_matrix, std::vector<std::shared_ptr<const ForceModel>> models, RigidBodyOptions options)
    : mass_matrix_(std::move(mass_matrix)), models_(std::move(models)), options_(std::move(options)) {
  IssueList issues;
  options_.validate(issues);
  inertia_ = mass_matrix_;
  Matrix6 stiffness = Matrix6::Zero(), damping = Matrix6::Zero();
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
  issues.throw_if_any();
  if (options_.integrator != ShipIntegrator::abm4) return;
  // ABM4's stability region (ShipIntegrator): |lambda| h <= 0.8.
  const double mechanical = largest_mechanical_rate(inertia_, stiffness, damping, options_.held);
  if (mechanical >= rate) {
    rate = mechanical;
    fastest = "the motions (natural frequencies and damping)";
  }
  if (rate * options_.time_step > 0.8) {
    throw InputError({{"time domain", 0, "time_step", fmt::format("{:g}", options_.time_step),
                       fmt::format("too long for the ABM4 integrator: {} have |lambda| = {:.3g} 1/s, |lambda| h = {:.2f} > 0.8; "
                                   "reduce the time step to {:.3g} s or use integrator = \"rk4\"",
                                   fastest, rate, rate * options_.time_step, 0.8 / rate)}});
  }
}

RigidBodyRecord RigidBodySimulator::run(const std::function<void(double, double)>& progress,
                                        const std::function<void(const Observation&)>& observer) const {
  const double h = options_.time_step;
  const auto steps = static_cast<std::size_t>(std::ceil(options_.duration / h - 1e-9));
  const auto every = static_cast<std::size_t>(options_.record_every);
  Integration in(inertia_, models_, options_, steps);
  State s{options_.initial_motions, Vector6::Zero(), Eigen::VectorXd::Zero(in.state_size())};
  RigidBodyRecord out;
  const auto record = [&](std::size_t n) {
    out.time.push_back(static_cast<double>(n) * h);
    out.motions.push_back(s.x);
    out.velocities.push_back(s.v);
  };
  record(0);
  const bool multistep = options_.integrator == ShipIntegrator::abm4;
  History past;
  for (auto& r : past.state_rate) r = s.z;
  Eigen::VectorXd rate1 = s.z;
  Workspace work(in.state_size());
  const std::size_t report = std::max<std::size_t>(1, steps / 100);
  for (std::size_t n = 0; n < steps; ++n) {
    const bool runge_kutta = !multistep || n < 3;
    in.step_starting(n, runge_kutta);
    const Vector6 a1 = in.acceleration(n, 0.0, h, s.x, s.v, s.z);
    if (s.z.size() > 0) in.state_rates(n, 0.0, h, s.x, s.v, s.z, rate1);
    if (observer) {
      const Evaluation e{n, 0.0, static_cast<double>(n) * h, s.x, s.v, s.z};
      observer(Observation{e, a1, n % every == 0, in.runs()});
    }
    if (multistep) past.push(s.v, a1, rate1);
    if (runge_kutta) {
      runge_kutta_step(in, n, h, s, a1, rate1, work);
    } else {
      adams_step(in, n, h, s, past, work);
    }
    check_state(s, static_cast<double>(n + 1) * h);
    in.step_taken(n, s.x, s.v);
    if ((n + 1) % every == 0) record(n + 1);
    if (progress && (n + 1) % report == 0) progress(static_cast<double>(n + 1) * h, options_.duration);
  }
  if (observer) {
    in.step_starting(steps, !multistep);
    const Vector6 a = in.acceleration(steps, 0.0, h, s.x, s.v, s.z);
    const Evaluation e{steps, 0.0, static_cast<double>(steps) * h, s.x, s.v, s.z};
    observer(Observation{e, a, steps % every == 0, in.runs()});
  }
  in.report(out.warnings);
  return out;
}

}  // namespace seastrip::timedomain
