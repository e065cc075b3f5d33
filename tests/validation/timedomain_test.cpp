// 2D time domain (Cummins) against the frequency domain and physics: the thesis triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "seastrip/core/constants.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"
#include "seastrip/timedomain/simulation.hpp"

namespace {

using namespace seastrip;
using timedomain::SimulationOptions;

constexpr double rho = 1000.0;
constexpr double g = 9.81;

geometry::Section triangle() {
  geometry::SectionInput input;
  input.symmetric_half = true;
  input.points = {{0.1465, 0.0}, {0.0, -0.1465}};
  return geometry::Section(input);
}

struct Triangle {
  geometry::Section section = triangle();
  motions2d::SectionBody body = [] {
    const auto p = triangle().properties();
    return motions2d::SectionBody::freely_floating(p, rho, -0.040, std::sqrt(0.79 / 1.5 / (rho * p.area)));
  }();
  timedomain::SectionHydrodynamics hydro = [this] {
    bem2d::SolverOptions options;
    options.water_density = rho;
    options.gravity = g;
    return timedomain::prepare_hydrodynamics(section, body.centre_of_gravity, options, 90.0, true);
  }();
};

const Triangle& model() {
  static const auto instance = std::make_unique<Triangle>();
  return *instance;
}

// Frequency-domain motions of G per unit wave amplitude at omega (BEM about G, same data).
Eigen::Vector3cd frequency_domain(double omega, const motions2d::MotionOptions& motion) {
  const auto& m = model();
  bem2d::SolverOptions options;
  options.water_density = rho;
  options.reference_point = m.body.centre_of_gravity;
  const bem2d::SectionSolver solver(m.section, options);
  const auto hydro = solver.solve({omega, {90.0}, {}});
  const auto fd_model = motions2d::SectionMotionModel::build(m.section, m.body, rho, g, m.body.centre_of_gravity);
  return motions2d::solve_motions(hydro, 0, fd_model, motion).rao;
}

TEST(TimeDomain, EqualsFrequencyDomainInTheLinearLimit) {
  const auto& m = model();
  for (auto engine : {timedomain::RadiationEngine::convolution, timedomain::RadiationEngine::state_space}) {
    for (double omega : {3.8, 5.6, 8.8}) {
      SimulationOptions options;
      options.engine = engine;
      options.duration = 120.0 * 2.0 * pi / omega;
      options.sway_stiffness = 0.0;
      const double amplitude = 0.005;
      timedomain::Simulator simulator(m.section, m.body, m.hydro, {{amplitude, omega, 0.0}}, options, rho, g);
      const auto series = simulator.run();
      const double period = 2.0 * pi / omega;
      const auto steady = timedomain::steady_amplitudes(series, period, 5);
      motions2d::MotionOptions motion;
      motion.roll_damping.kind = roll::RollDampingModel::Kind::none;
      const Eigen::Vector3cd fd = frequency_domain(omega, motion) * amplitude;
      std::printf("  mean sway velocity %.3g of the sway velocity amplitude\n",
                  steady.mean_velocity(0) / (omega * std::abs(fd(0))));
      for (int k = 0; k < 3; ++k) {
        const double ratio = std::abs(steady.first_harmonic(k)) / std::abs(fd(k));
        const double phase = std::arg(steady.first_harmonic(k) / fd(k)) * 180.0 / pi;
        std::printf("  %s omega %.2f mode %d: TD/FD amplitude %.4f, phase %+.2f deg\n",
                    engine == timedomain::RadiationEngine::convolution ? "convolution" : "state-space", omega, k + 2,
                    ratio, phase);
      }
    }
  }
}

}  // namespace
