// The rigid-body time-domain core: each stepper (RK4, ABM4, adaptive Dormand-Prince) against the
// closed form of a spring-mass-damper with 6 and with 3 degrees of freedom, forced steady states,
// composition of force models, repeatable runs, observers, held modes, the ABM4 stability check,
// and the two radiation engines against each other.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>

#include "seastrip/memory/strip_memory.hpp"
#include "seastrip/timedomain/forces/linear_excitation.hpp"
#include "seastrip/timedomain/forces/linear_spring_damper.hpp"
#include "seastrip/timedomain/forces/radiation_convolution.hpp"
#include "seastrip/timedomain/forces/radiation_state_space.hpp"
#include "seastrip/timedomain/rigid_body.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::timedomain;

constexpr double mass = 2.0e3, stiffness = 8.0e3, damping = 400.0;  // omega_n = 2 rad/s, zeta = 0.05
const double omega_n = std::sqrt(stiffness / mass), zeta = damping / (2.0 * std::sqrt(stiffness * mass));

Matrix6 heave_only(double value) {
  Matrix6 m = Matrix6::Zero();
  m(2, 2) = value;
  return m;
}

std::shared_ptr<const ForceModel> spring(double k, double b) {
  return std::make_shared<LinearSpringDamper>("heave spring", heave_only(k), heave_only(b));
}

RigidBodyOptions decay_options(Integrator integrator) {
  RigidBodyOptions o;
  o.time_step = 2.0 * pi / omega_n / 100.0;
  o.duration = 30.0;
  o.integrator = integrator;
  o.initial_motions(2) = 0.5;
  return o;
}

// x(t) of the free decay from x0 at rest (underdamped).
double decay(double x0, double t) {
  const double omega_d = omega_n * std::sqrt(1.0 - zeta * zeta);
  return x0 * std::exp(-zeta * omega_n * t) * (std::cos(omega_d * t) + zeta * omega_n / omega_d * std::sin(omega_d * t));
}

class Steppers : public ::testing::TestWithParam<Integrator> {};

TEST_P(Steppers, FreeDecayConvergesToTheClosedFormAtFourthOrder) {
  // Ten periods of free decay at h = T/50 and T/100: both steppers are fourth order (the error
  // falls about 16 times when h halves) and at T/100 within 1e-5 of the amplitude (ABM4's error
  // constant, 251/720, is larger than RK4's).
  std::array<double, 2> worst{};
  for (int refine = 0; refine < 2; ++refine) {
    auto options = decay_options(GetParam());
    options.time_step = 2.0 * pi / omega_n / (50.0 * (refine + 1));
    const RigidBodySimulator sim(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options);
    const auto record = sim.run();
    for (std::size_t i = 0; i < record.time.size(); ++i) {
      worst[refine] = std::max(worst[refine], std::abs(record.motions[i](2) - decay(0.5, record.time[i])));
    }
  }
  EXPECT_LT(worst[1], 1e-5 * 0.5) << to_string(GetParam());
  EXPECT_GT(worst[0] / worst[1], 12.0) << to_string(GetParam());
}

TEST_P(Steppers, ForcedResponseReachesTheFrequencyDomainAmplitude) {
  const double omega = 1.5;
  ExcitationComponent wave{1.0, omega, 0.3, strip::Vector6c::Zero()};
  wave.force(2) = {1.0e3, -500.0};
  auto options = decay_options(GetParam());
  options.initial_motions.setZero();
  options.duration = 200.0;
  const RigidBodySimulator sim(Matrix6::Identity() * mass,
                               {spring(stiffness, damping), std::make_shared<LinearExcitation>(std::vector{wave}, 20.0)}, options);
  const auto record = sim.run();
  ShipTimeSeries series;
  series.time = record.time;
  series.motions = record.motions;
  const std::complex<double> expected =
      wave.force(2) * std::polar(1.0, 0.3) / std::complex<double>(stiffness - mass * omega * omega, omega * damping);
  const auto fitted = first_harmonic(series, 2, omega, 10);
  EXPECT_LT(std::abs(fitted - expected), 1e-5 * std::abs(expected));
}

TEST_P(Steppers, ConvolutionReproducesItsKernelsFrequencyResponseWhateverTheirHighFrequencyContent) {
  // K33(t) = c e^{-alpha t} cos(beta t) with beta = 12 omega: at h = T/100 the kernel turns by
  // beta h = 0.75 rad per step, so the trapezoidal rule on K(tau) x'(t - tau) would be 5 % off in
  // the memory force (the response 4.8 % off); product integration (x' linear over a step, K
  // linear between its samples) must reach the steady state of the kernels' own A(omega),
  // B(omega) within 5e-4 (RK4 2.4e-4, ABM4 less).
  const double omega = 1.5, beta = 12.0 * omega, alpha = 0.8, c = 1.0e5;
  ExcitationComponent wave{1.0, omega, 0.0, strip::Vector6c::Zero()};
  wave.force(2) = {1.0e3, 0.0};
  auto options = decay_options(GetParam());
  options.initial_motions.setZero();
  options.time_step = 2.0 * pi / omega / 100.0;
  options.duration = 120.0;
  auto kernels = std::make_shared<memory::RadiationKernels>();
  kernels->time_step = 0.5 * options.time_step;
  kernels->infinite.added_mass = heave_only(500.0);
  for (int n = 0; n * kernels->time_step < 30.0; ++n) {
    const double t = n * kernels->time_step;
    kernels->velocity.push_back(heave_only(c * std::exp(-alpha * t) * std::cos(beta * t)));
  }
  const RigidBodySimulator sim(Matrix6::Identity() * mass,
                               {spring(stiffness, damping), std::make_shared<RadiationConvolution>(kernels),
                                std::make_shared<LinearExcitation>(std::vector{wave}, 15.0)},
                               options);
  const auto record = sim.run();
  ShipTimeSeries series;
  series.time = record.time;
  series.motions = record.motions;
  const double a33 = kernels->model_added_mass(omega)(2, 2), b33 = kernels->model_damping(omega)(2, 2);
  const std::complex<double> expected = wave.force(2) / std::complex<double>(stiffness - (mass + a33) * omega * omega, omega * (damping + b33));
  // The memory must matter: its A and B move the response by more than 10 %.
  const std::complex<double> without = wave.force(2) / std::complex<double>(stiffness - (mass + 500.0) * omega * omega, omega * damping);
  ASSERT_GT(std::abs(expected - without), 0.1 * std::abs(expected));
  EXPECT_LT(std::abs(first_harmonic(series, 2, omega, 10) - expected), 5e-4 * std::abs(expected)) << to_string(GetParam());
}

INSTANTIATE_TEST_SUITE_P(RigidBody, Steppers, ::testing::Values(Integrator::rk4, Integrator::abm4),
                         [](const ::testing::TestParamInfo<Integrator>& stepper) { return std::string(to_string(stepper.param)); });

TEST(RigidBody, ModelsComposeAndRunsRepeat) {
  const auto options = decay_options(Integrator::abm4);
  const RigidBodySimulator one(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options);
  const RigidBodySimulator two(Matrix6::Identity() * mass, {spring(0.5 * stiffness, 0.25 * damping), spring(0.5 * stiffness, 0.75 * damping)},
                               options);
  const auto a = one.run(), b = two.run(), again = two.run();
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    EXPECT_NEAR(a.motions[i](2), b.motions[i](2), 1e-12);
    EXPECT_EQ(b.motions[i](2), again.motions[i](2));  // the same simulator twice: the same record
  }
}

TEST(RigidBody, TheObserverSeesEveryStepWithItsAccelerationAndKnowsTheRecordedOnes) {
  auto options = decay_options(Integrator::rk4);
  options.record_every = 5;
  const RigidBodySimulator sim(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options);
  std::size_t calls = 0;
  std::vector<Vector6> observed;
  const auto record = sim.run({}, [&](const timedomain::Observation& o) {
    EXPECT_EQ(o.evaluation.step, calls);  // every step, in order
    EXPECT_EQ(o.recorded, o.evaluation.step % 5 == 0);
    EXPECT_EQ(o.runs.size(), 1u);
    EXPECT_NEAR(o.acceleration(2), -(stiffness * o.evaluation.x(2) + damping * o.evaluation.v(2)) / mass, 1e-9);
    if (o.recorded) observed.push_back(o.evaluation.x);
    ++calls;
  });
  ASSERT_EQ(observed.size(), record.time.size());
  for (std::size_t i = 0; i < observed.size(); ++i) EXPECT_EQ(observed[i], record.motions[i]);
}

TEST(RigidBody, HeldModesStayAtRest) {
  ExcitationComponent push{1.0, 1.0, 0.0, strip::Vector6c::Constant({100.0, 0.0})};
  auto options = decay_options(Integrator::abm4);
  options.held[0] = true;
  Matrix6 k = Matrix6::Identity() * stiffness;
  const RigidBodySimulator sim(Matrix6::Identity() * mass,
                               {std::make_shared<LinearSpringDamper>("springs", k), std::make_shared<LinearExcitation>(std::vector{push}, 0.0)},
                               options);
  const auto record = sim.run();
  double surge = 0.0, sway = 0.0;
  for (const auto& x : record.motions) {
    surge = std::max(surge, std::abs(x(0)));
    sway = std::max(sway, std::abs(x(1)));
  }
  EXPECT_EQ(surge, 0.0);
  EXPECT_GT(sway, 1e-3);
}

TEST(RigidBody, Abm4RefusesAStepBeyondItsStabilityLimit) {
  auto options = decay_options(Integrator::abm4);
  options.time_step = 0.5;  // |lambda| h = 2 x 0.5 = 1 > 0.8
  try {
    (void)RigidBodySimulator(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.issues().front().rule.find("reduce the time step to 0.4"), std::string::npos) << e.issues().front().rule;
  }
  options.integrator = Integrator::rk4;
  EXPECT_NO_THROW((void)RigidBodySimulator(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options));
}

TEST(RigidBody, ConvolutionAndStateSpaceGiveTheSameRadiationForce) {
  // K33(t) = c e^{-alpha t}: the convolution over the history and its order-1 realisation must
  // give the same decay (and both a damped one: the kernel is a damper at low frequency).
  auto options = decay_options(Integrator::abm4);
  auto kernels = std::make_shared<memory::RadiationKernels>();
  kernels->time_step = 0.5 * options.time_step;
  kernels->infinite.added_mass = heave_only(500.0);
  const double c = 600.0, alpha = 1.5;
  for (int n = 0; n * kernels->time_step < 25.0; ++n) kernels->velocity.push_back(heave_only(c * std::exp(-alpha * n * kernels->time_step)));
  const auto realisation = std::make_shared<memory::ShipStateSpace>(*kernels, memory::StateSpaceOptions{1e-4, 8});
  ASSERT_EQ(realisation->total_order(), 1);
  const RigidBodySimulator convolution(Matrix6::Identity() * mass,
                                       {spring(stiffness, 0.0), std::make_shared<RadiationConvolution>(kernels)}, options);
  const RigidBodySimulator state_space(Matrix6::Identity() * mass,
                                       {spring(stiffness, 0.0), std::make_shared<RadiationStateSpace>(realisation)}, options);
  const auto a = convolution.run(), b = state_space.run();
  // The two engines differ by the realisation's fit and the convolution's interpolation of x' over a step.
  double worst = 0.0, last = 0.0;
  for (std::size_t i = 0; i < a.motions.size(); ++i) worst = std::max(worst, std::abs(a.motions[i](2) - b.motions[i](2)));
  for (std::size_t i = a.motions.size() - 60; i < a.motions.size(); ++i) last = std::max(last, std::abs(a.motions[i](2)));
  EXPECT_LT(worst, 1e-3 * 0.5);
  // The kernel's A(omega) = A_inf - c / (alpha^2 + omega^2) and B(omega) = c alpha / (alpha^2 + omega^2)
  // give omega_n = 1.824 rad/s and zeta = 0.0184: after 30 s the amplitude is exp(-zeta omega_n t) = 0.365 of x0.
  const double added = 500.0 - c / (alpha * alpha + 1.824 * 1.824), b33 = c * alpha / (alpha * alpha + 1.824 * 1.824);
  const double decay_rate = b33 / (2.0 * (mass + added));
  EXPECT_NEAR(last / 0.5, std::exp(-decay_rate * 30.0), 0.05 * std::exp(-decay_rate * 30.0));
  // From an initial velocity instead: the convolution's history starts with it (no memory
  // before t = 0, as the state space's zero states), so the two still agree.
  auto moving = options;
  moving.initial_motions.setZero();
  moving.initial_velocities(2) = 0.5 * omega_n;
  const auto c_moving = RigidBodySimulator(Matrix6::Identity() * mass, {spring(stiffness, 0.0), std::make_shared<RadiationConvolution>(kernels)},
                                           moving).run();
  const auto s_moving = RigidBodySimulator(Matrix6::Identity() * mass, {spring(stiffness, 0.0), std::make_shared<RadiationStateSpace>(realisation)},
                                           moving).run();
  double worst_moving = 0.0;
  for (std::size_t i = 0; i < c_moving.motions.size(); ++i) {
    worst_moving = std::max(worst_moving, std::abs(c_moving.motions[i](2) - s_moving.motions[i](2)));
  }
  EXPECT_LT(worst_moving, 1e-3 * 0.5);
  IssueList issues;
  auto wrong = options;
  wrong.time_step *= 2.0;
  RadiationConvolution(kernels).check(wrong, issues);
  EXPECT_FALSE(issues.empty());  // sampled at another step
}

// A force model of the section's three degrees of freedom: a heave spring and damper.
class SectionHeaveSpring final : public SectionForceModel {
 public:
  class Run final : public SectionForceModel::Run {
   public:
    void add_force(const SectionEvaluation& e, Vector3& force) override { force(1) -= stiffness * e.x(1) + damping * e.v(1); }
  };
  [[nodiscard]] std::string name() const override { return "heave spring"; }
  [[nodiscard]] std::unique_ptr<SectionForceModel::Run> start(const Vector3&, const Vector3&, double, std::size_t) const override {
    return std::make_unique<Run>();
  }
  [[nodiscard]] Matrix3 linear_stiffness() const override { return Matrix3::Identity() * stiffness; }
  [[nodiscard]] Matrix3 linear_damping() const override { return Matrix3::Identity() * damping; }
};

class AllSteppers : public ::testing::TestWithParam<Integrator> {};

TEST_P(AllSteppers, AThreeDegreeOfFreedomSectionMeetsTheClosedForm) {
  // The section's core (Dofs = 3, heave at index 1) against the same free decay: every stepper
  // within 1e-5 of the amplitude at h = T/100 (the adaptive one at its tolerance 1e-9).
  SectionBodyOptions options;
  options.time_step = 2.0 * pi / omega_n / 100.0;
  options.duration = 30.0;
  options.integrator = GetParam();
  options.relative_tolerance = 1e-9;
  options.initial_motions(1) = 0.5;
  const SectionBodySimulator sim(Matrix3::Identity() * mass, {std::make_shared<SectionHeaveSpring>()}, options);
  const auto record = sim.run();
  ASSERT_EQ(record.time.size(), 1 + static_cast<std::size_t>(std::ceil(30.0 / options.time_step - 1e-9)));
  double worst = 0.0;
  for (std::size_t i = 0; i < record.time.size(); ++i) {
    worst = std::max(worst, std::abs(record.motions[i](1) - decay(0.5, record.time[i])));
    EXPECT_EQ(record.motions[i](0), 0.0);
    EXPECT_EQ(record.motions[i](2), 0.0);
  }
  EXPECT_LT(worst, 1e-5 * 0.5) << to_string(GetParam());
  EXPECT_GT(record.steps, 0);
}

TEST_P(AllSteppers, AnInitialVelocityStartsTheClosedFormsOtherHalf) {
  // From x = 0 with x' = v0: x(t) = v0 / omega_d e^{-zeta omega_n t} sin(omega_d t).
  auto options = decay_options(GetParam());
  options.relative_tolerance = 1e-9;
  options.initial_motions.setZero();
  options.initial_velocities(2) = 1.0;
  const RigidBodySimulator sim(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options);
  const auto record = sim.run();
  const double omega_d = omega_n * std::sqrt(1.0 - zeta * zeta);
  double worst = 0.0;
  for (std::size_t i = 0; i < record.time.size(); ++i) {
    const double t = record.time[i];
    worst = std::max(worst, std::abs(record.motions[i](2) - std::exp(-zeta * omega_n * t) * std::sin(omega_d * t) / omega_d));
  }
  EXPECT_LT(worst, 1e-5 / omega_d) << to_string(GetParam());
}

INSTANTIATE_TEST_SUITE_P(RigidBody, AllSteppers, ::testing::Values(Integrator::rk4, Integrator::abm4, Integrator::adaptive),
                         [](const ::testing::TestParamInfo<Integrator>& stepper) { return std::string(to_string(stepper.param)); });

TEST(RigidBody, TheAdaptiveStepperFollowsItsTolerance) {
  // Free decay with a loose and a tight tolerance: the tight one is at least 100 times closer to
  // the closed form and takes more steps; the records are on the time-step grid either way.
  std::array<double, 2> worst{};
  std::array<long, 2> steps{};
  for (int tight = 0; tight < 2; ++tight) {
    auto options = decay_options(Integrator::adaptive);
    options.relative_tolerance = tight ? 1e-10 : 1e-5;
    options.record_every = 4;
    const RigidBodySimulator sim(Matrix6::Identity() * mass, {spring(stiffness, damping)}, options);
    const auto record = sim.run();
    for (std::size_t i = 0; i < record.time.size(); ++i) {
      EXPECT_NEAR(record.time[i], static_cast<double>(4 * i) * options.time_step, 1e-12);
      worst[tight] = std::max(worst[tight], std::abs(record.motions[i](2) - decay(0.5, record.time[i])));
    }
    steps[tight] = record.steps;
  }
  EXPECT_GT(worst[0] / worst[1], 100.0);
  EXPECT_GT(steps[1], steps[0]);
}

TEST(RigidBody, TheAdaptiveStepperRefusesTheConvolutionAndABadTolerance) {
  auto options = decay_options(Integrator::adaptive);
  auto kernels = std::make_shared<memory::RadiationKernels>();
  kernels->time_step = 0.5 * options.time_step;
  for (int n = 0; n < 10; ++n) kernels->velocity.push_back(heave_only(1.0));
  options.relative_tolerance = 0.5;
  try {
    (void)RigidBodySimulator(Matrix6::Identity() * mass, {spring(stiffness, damping), std::make_shared<RadiationConvolution>(kernels)},
                             options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u);  // both at once
    EXPECT_EQ(e.issues()[0].field, "relative_tolerance");
    EXPECT_EQ(e.issues()[1].field, "integrator");
  }
}

TEST(RigidBody, TheSectionsCapsizeIsItsRollAtIndexTwo) {
  // A section rolling past 90 deg (a negative roll spring) is stopped with the time; a large
  // heave (index 1) is not a capsize.
  class RollSpring final : public SectionForceModel {
   public:
    class Run final : public SectionForceModel::Run {
     public:
      void add_force(const SectionEvaluation& e, Vector3& force) override { force(2) += stiffness * e.x(2); }
    };
    [[nodiscard]] std::string name() const override { return "negative roll spring"; }
    [[nodiscard]] std::unique_ptr<SectionForceModel::Run> start(const Vector3&, const Vector3&, double, std::size_t) const override {
      return std::make_unique<Run>();
    }
  };
  SectionBodyOptions options;
  options.time_step = 0.01;
  options.duration = 20.0;
  options.integrator = Integrator::rk4;
  options.initial_motions(2) = 0.01;
  const SectionBodySimulator sim(Matrix3::Identity() * mass, {std::make_shared<RollSpring>()}, options);
  try {
    (void)sim.run();
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("the section capsized"), std::string::npos) << e.what();
  }
  options.initial_motions << 0.0, 3.0, 0.0;  // 3 m of heave, no roll
  options.duration = 1.0;
  EXPECT_NO_THROW((void)SectionBodySimulator(Matrix3::Identity() * mass, {std::make_shared<SectionHeaveSpring>()}, options).run());
}

}  // namespace
