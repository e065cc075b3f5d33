// The section's force models one by one (timedomain/forces/section_*.hpp, wetted_section_force,
// amplitude_dependent_roll_damping), each driven directly through its Run with prescribed
// motions: the convolution's steady force against the kernels' own A(omega), B(omega); the
// state space started in its periodic state; the wetted section's buoyancy, restoring and deck
// warning; the amplitude-dependent roll damping's estimate after one period.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "seastrip/core/constants.hpp"
#include "seastrip/timedomain/forces/amplitude_dependent_roll_damping.hpp"
#include "seastrip/timedomain/forces/section_radiation_convolution.hpp"
#include "seastrip/timedomain/forces/section_radiation_state_space.hpp"
#include "seastrip/timedomain/forces/wetted_section_force.hpp"
#include "seastrip/timedomain/simulation.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::timedomain;
using complex = std::complex<double>;
constexpr double rho = 1025.0, g = 9.81;

// A 1 m x 0.5 m box's hydrodynamics about G on the automatic grid, with the state-space fit.
const SectionHydrodynamics& box_hydrodynamics() {
  static const SectionHydrodynamics hydro = [] {
    bem2d::SolverOptions options;
    options.water_density = rho;
    return prepare_hydrodynamics(geometry::Section::rectangle(1.0, 0.5), {0.0, -0.1}, options, 90.0, true);
  }();
  return hydro;
}

// Drives a run through `steps` RK4-like steps (fractions 0, 1/2, 1) with x = Re[X e^{i omega t}]
// and returns the force at each step's start.
std::vector<Vector3> drive(const SectionForceModel& model, const Eigen::Vector3cd& motion, double omega, double h,
                           std::size_t steps) {
  const auto at = [&](double t, bool velocity) -> Vector3 {
    const complex phasor = std::exp(complex(0.0, omega * t));
    return velocity ? Vector3((motion * complex(0.0, omega) * phasor).real()) : Vector3((motion * phasor).real());
  };
  auto run = model.start(at(0.0, false), at(0.0, true), h, steps);
  std::vector<Vector3> forces;
  const Eigen::VectorXd none;
  for (std::size_t n = 0; n < steps; ++n) {
    run->step_starting(n, true);
    for (double fraction : {0.0, 0.5, 1.0}) {
      const double t = (static_cast<double>(n) + fraction) * h;
      const Vector3 x = at(t, false), v = at(t, true);
      Vector3 force = Vector3::Zero();
      run->add_force(SectionEvaluation{n, fraction, t, x, v, none}, force);
      if (fraction == 0.0) forces.push_back(force);
    }
    const double t_next = static_cast<double>(n + 1) * h;
    run->step_taken(n, at(t_next, false), at(t_next, true));
  }
  return forces;
}

TEST(SectionRadiationConvolution, TheSteadyForceIsTheKernelsOwnAddedMassAndDamping) {
  // Heave at omega from a history prefilled with the periodic motion: the memory force is
  // -[(a(omega) - a_inf) x'' + b(omega) x'] of the kernels' own transforms (rebuilt_added_mass,
  // rebuilt_damping) to the hat quadrature's O((omega h)^2) (h = T/100: 4e-4), with or without
  // the prefilled past once the window has passed.
  const auto& hydro = box_hydrodynamics();
  const std::shared_ptr<const memory::RetardationFunctions> kernels(std::shared_ptr<const void>(), &hydro.kernels);
  const double omega = 4.0, h = 2.0 * pi / omega / 100.0;
  const Eigen::Vector3cd motion(0.0, 0.01, 0.0);
  const auto past = [&](double t) -> Vector3 { return (motion * complex(0.0, omega) * std::exp(complex(0.0, omega * t))).real(); };
  const SectionRadiationConvolution model(kernels, h, past);
  const auto steps = static_cast<std::size_t>(std::ceil(hydro.kernels.cutoff_time() / h)) + 200;
  const auto forces = drive(model, motion, omega, h, steps);
  const double a = hydro.kernels.rebuilt_added_mass(omega)(1, 1) - hydro.kernels.added_mass_infinite()(1, 1);
  const double b = hydro.kernels.rebuilt_damping(omega)(1, 1);
  const complex expected = -(b * complex(0.0, omega) - a * omega * omega) * motion(1);
  ASSERT_GT(std::abs(expected), 0.0);
  double worst = 0.0;
  for (std::size_t n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * h;
    worst = std::max(worst, std::abs(forces[n](1) - (expected * std::exp(complex(0.0, omega * t))).real()));
  }
  EXPECT_LT(worst, 1e-3 * std::abs(expected));
  EXPECT_LT(std::abs(forces.back()(0)), 1e-9 * std::abs(expected));  // heave does not push sway (symmetric box)
  IssueList issues;
  SectionBodyOptions wrong;
  wrong.time_step = 2.0 * h;
  wrong.duration = 1.0;
  wrong.integrator = Integrator::adaptive;
  model.check(wrong, issues);
  EXPECT_EQ(issues.issues().size(), 2u);  // another step, and the adaptive integrator
}

TEST(SectionRadiationStateSpace, StartsInThePeriodicStateOfItsVelocity) {
  // z(0) = Re[(i omega - A)^-1 B V]: the force at t = 0 is the realisation's steady -Re[H(omega) V]
  // for every active entry, and it is zero without a periodic start.
  const auto& hydro = box_hydrodynamics();
  const std::shared_ptr<const memory::StateSpaceRadiation> realisation(std::shared_ptr<const void>(), &hydro.state_space);
  const double omega = 3.0;
  const Eigen::Vector3cd velocity(complex(0.02, 0.01), complex(0.0, -0.03), complex(0.01, 0.0));
  const SectionRadiationStateSpace model(realisation, hydro.kernels.added_mass_infinite(), PeriodicVelocity{omega, velocity});
  Eigen::VectorXd z(model.state_count());
  model.initial_states(z);
  Vector3 expected = Vector3::Zero();
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 3; ++j) expected(k) -= (hydro.state_space.entry(k, j).transfer(omega) * velocity(j)).real();
  }
  auto run = model.start(Vector3::Zero(), Vector3::Zero(), 0.01, 1);
  const Vector3 x = Vector3::Zero(), v = velocity.real();
  Vector3 force = Vector3::Zero();
  run->add_force(SectionEvaluation{0, 0.0, 0.0, x, v, z}, force);
  EXPECT_LT((force - expected).norm(), 1e-10 * expected.norm());
  ASSERT_GT(expected.norm(), 0.0);
  const SectionRadiationStateSpace from_rest(realisation, hydro.kernels.added_mass_infinite());
  from_rest.initial_states(z);
  EXPECT_EQ(z.norm(), 0.0);
}

TEST(WettedSectionForce, FloatsAtRestRestoresLikeCAndWarnsOfTheDeck) {
  // A 1 m x 0.5 m box of its displacement in still water: no force at rest; heaved by dz,
  // -rho g B dz exactly (wall-sided); pushed under by more than its freeboard, the deck warning
  // with the time of the first evaluation.
  const auto section = geometry::Section::rectangle(1.0, 0.5);
  const auto properties = section.properties();
  WettedSectionOptions o;
  o.free_surface = FreeSurfaceModel::still_water;
  o.water_density = rho;
  o.gravity = g;
  o.weight = rho * properties.area * g;
  o.side_y = {-0.6, 0.6};
  const WettedSectionForce model(std::make_shared<const WettedSection>(section, Point2{0.0, -0.1}, 0.2), {}, o, Matrix3::Zero());
  auto run = model.start(Vector3::Zero(), Vector3::Zero(), 0.01, 10);
  const Eigen::VectorXd none;
  const auto force_at = [&](double t, const Vector3& x) {
    Vector3 f = Vector3::Zero();
    const Vector3 v = Vector3::Zero();
    run->add_force(SectionEvaluation{0, 0.0, t, x, v, none}, f);
    return f;
  };
  EXPECT_LT(force_at(0.0, Vector3::Zero()).norm(), 1e-9 * o.weight);
  const double dz = 0.03;
  const Vector3 heaved = force_at(0.1, Vector3(0.0, dz, 0.0));
  EXPECT_NEAR(heaved(1), -rho * g * 1.0 * dz, 1e-9 * rho * g * dz);
  Diagnostics quiet;
  run->report(quiet);
  EXPECT_TRUE(quiet.empty());
  (void)force_at(0.25, Vector3(0.0, -0.3, 0.0));  // 0.3 m down: the deck (0.2 m freeboard) under water
  (void)force_at(0.26, Vector3(0.0, -0.3, 0.0));
  Diagnostics deck;
  run->report(deck);
  ASSERT_EQ(deck.warnings.size(), 1u);
  EXPECT_EQ(deck.warnings.front().time, 0.25);
  EXPECT_EQ(deck.warnings.front().count, 2);
  EXPECT_NE(deck.warnings.front().what.find("deck"), std::string::npos);
}

TEST(AmplitudeDependentRollDamping, TakesTheRollAmplitudeOfTheLastPeriod) {
  // Before a period has passed the damping is B(initial amplitude); after one period of
  // phi = phi_a sin(omega t) it is B(phi_a) (half the peak-to-peak over the period, sampled at
  // T/200: within (pi/200)^2/2 of phi_a).
  const auto section = geometry::Section::rectangle(1.0, 0.5);
  roll::RollDampingModel ikeda;
  const auto particulars = roll::SectionParticulars::from_section(section, {0.0, -0.1}, ikeda.bilge_radius);
  const double omega = 5.0, h = 2.0 * pi / omega / 200.0, phi_a = 0.2;
  const AmplitudeDependentRollDamping model(ikeda, particulars, omega, rho, 0.05);
  ASSERT_GT(std::abs(model.damping(0.2) - model.damping(0.05)), 0.05 * model.damping(0.05));  // amplitude matters
  const auto forces = drive(model, Eigen::Vector3cd(0.0, 0.0, complex(0.0, -phi_a)), omega, h, 300);
  const auto rate = [&](std::size_t n) { return phi_a * omega * std::cos(omega * static_cast<double>(n) * h); };
  EXPECT_NEAR(forces[10](2), -model.damping(0.05) * rate(10), 1e-12 * std::abs(model.damping(0.05) * rate(10)));
  EXPECT_NEAR(forces[299](2) / -rate(299), model.damping(phi_a), 1e-3 * model.damping(phi_a));
  IssueList issues;
  SectionBodyOptions adaptive;
  adaptive.integrator = Integrator::adaptive;
  model.check(adaptive, issues);
  EXPECT_EQ(issues.issues().size(), 1u);
}

}  // namespace
