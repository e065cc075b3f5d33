#include "seastrip/motions2d/beam_sea_motions.hpp"

#include "seastrip/bem2d/drift.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

#include "seastrip/core/error.hpp"

namespace seastrip::motions2d {
namespace {

Eigen::Vector3d roll_transform(Point2 reference, Point2 axis) {
  // Unit roll about `axis` moves the reference point by (-(z_r - z_a), y_r - y_a).
  return {-(reference.z - axis.z), reference.y - axis.y, 1.0};
}

}  // namespace

void MotionOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(wave_amplitude > 0.0) || !std::isfinite(wave_amplitude)) {
    issues.add({source, 0, "wave_amplitude", fmt::format("{}", wave_amplitude), "must be > 0 m"});
  }
  if (max_iterations < 1) {
    issues.add({source, 0, "max_iterations", fmt::format("{}", max_iterations), "must be >= 1"});
  }
  if (!(tolerance > 0.0 && tolerance < 0.1)) {
    issues.add({source, 0, "tolerance", fmt::format("{}", tolerance), "must be in (0, 0.1)"});
  }
  if (!external_restoring.allFinite() || !external_damping.allFinite()) {
    issues.add({source, 0, "external matrices", "", "must be finite"});
  }
  issues.collect([&] { roll_damping.validate(source); });
  issues.throw_if_any();
}

SectionMotionModel SectionMotionModel::build(const geometry::Section& section, const SectionBody& body,
                                             double water_density, double gravity, Point2 reference,
                                             std::optional<double> bilge_radius) {
  SectionMotionModel model;
  const auto properties = section.properties();
  model.mass = mass_matrix(body, reference);
  model.restoring = hydrostatic_restoring(properties, body, water_density, gravity, reference);
  model.reference_point = reference;
  model.water_density = water_density;
  model.gravity = gravity;
  model.roll_axis = body.centre_of_gravity;
  model.roll_section = roll::SectionParticulars::from_section(section, model.roll_axis, bilge_radius);
  return model;
}

Eigen::Vector3cd motion_of_point(const Eigen::Vector3cd& motion, Point2 reference, Point2 point) {
  return {motion(0) - (point.z - reference.z) * motion(2), motion(1) + (point.y - reference.y) * motion(2), motion(2)};
}

double roll_damping_about(const Eigen::Matrix3d& damping, Point2 reference, Point2 axis) {
  const Eigen::Vector3d t = roll_transform(reference, axis);
  return t.dot(damping * t);
}

MotionResult solve_motions(const bem2d::FrequencyResult& hydrodynamics, std::size_t heading_index,
                           const SectionMotionModel& model, const MotionOptions& options) {
  const double omega = hydrodynamics.omega;
  const std::complex<double> i_omega(0.0, omega);
  const Eigen::Matrix3cd base =
      (-omega * omega * (model.mass + hydrodynamics.added_mass)).cast<std::complex<double>>() +
      i_omega * (hydrodynamics.damping + options.external_damping).cast<std::complex<double>>() +
      (model.restoring + options.external_restoring).cast<std::complex<double>>();
  const Eigen::Vector3cd& excitation = hydrodynamics.excitation.at(heading_index).total;

  MotionResult result;
  result.omega = omega;
  result.wave_number = hydrodynamics.propagating_wave_number;  // of the waves, in deep water or depth h
  int evaluations = 0;
  auto respond = [&](double viscous_damping) -> Eigen::Vector3cd {
    ++evaluations;
    Eigen::Matrix3cd system = base;
    system(2, 2) += i_omega * viscous_damping;
    const Eigen::PartialPivLU<Eigen::Matrix3cd> lu(system);
    Eigen::Vector3cd motion = lu.solve(excitation);
    if (!motion.allFinite()) {
      throw NumericalError(fmt::format(
          "motions2d: singular equations of motion at omega = {:g} rad/s (a mode without restoring or "
          "damping); add mooring stiffness (sway) or damping",
          omega));
    }
    return motion;
  };
  const double water_density = model.water_density;
  auto viscous = [&](double amplitude) {
    return options.roll_damping.evaluate(model.roll_section, amplitude, omega, water_density);
  };
  // F(phi) = zeta_a |X_4(B_visc(phi))|; the equivalent-linear amplitude is its fixed point.
  auto amplitude_after = [&](double amplitude) {
    return options.wave_amplitude * std::abs(respond(viscous(amplitude).viscous())(2));
  };

  double amplitude = 0.0;
  if (options.roll_damping.kind == roll::RollDampingModel::Kind::none) {
    amplitude = amplitude_after(0.0);
  } else {
    const double undamped_amplitude = amplitude_after(0.0);  // F(0): no amplitude-dependent damping
    if (undamped_amplitude > 0.0) {
      auto residual = [&](double phi) { return phi - amplitude_after(phi); };
      const double r_high = residual(undamped_amplitude);
      if (r_high == 0.0) {
        amplitude = undamped_amplitude;  // the damping does not grow with the amplitude
      } else if (r_high < 0.0) {
        // More damping did not reduce the roll (no bracket): damped successive substitution.
        amplitude = undamped_amplitude;
        bool converged = false;
        for (int i = 0; i < options.max_iterations && !converged; ++i) {
          const double next = amplitude_after(amplitude);
          converged = std::abs(next - amplitude) <= options.tolerance * std::max(next, 1e-12);
          amplitude = 0.5 * (amplitude + next);
        }
        if (!converged) {
          throw NumericalError(fmt::format(
              "motions2d: the equivalent linearisation of the roll damping did not converge at omega = {:g} "
              "rad/s after {} iterations (roll amplitude {:g} rad); check the roll damping inputs",
              omega, options.max_iterations, amplitude));
        }
      } else {
        std::uintmax_t max_iterations = static_cast<std::uintmax_t>(options.max_iterations);
        const double tolerance = options.tolerance;
        auto close_enough = [tolerance](double a, double b) {
          return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
        };
        const auto bracket = boost::math::tools::toms748_solve(residual, 0.0, undamped_amplitude,
                                                               -undamped_amplitude, r_high, close_enough,
                                                               max_iterations);
        if (!close_enough(bracket.first, bracket.second)) {
          throw NumericalError(fmt::format(
              "motions2d: the equivalent linearisation of the roll damping did not converge at omega = {:g} "
              "rad/s after {} iterations (roll amplitude between {:g} and {:g} rad); raise max_iterations "
              "or the tolerance",
              omega, options.max_iterations, bracket.first, bracket.second));
        }
        amplitude = 0.5 * (bracket.first + bracket.second);
      }
    }
  }
  const roll::RollDampingComponents components = viscous(amplitude);
  result.rao = respond(components.viscous());
  result.roll_amplitude = options.wave_amplitude * std::abs(result.rao(2));
  result.roll_damping = components;
  result.roll_damping.wave = roll_damping_about(hydrodynamics.damping, model.reference_point, model.roll_axis);
  result.iterations = evaluations;
  if (bem2d::is_beam_sea_heading(hydrodynamics.excitation[heading_index].heading_deg)) {
    const auto waves = bem2d::floating_section_waves(hydrodynamics, heading_index, result.rao);
    result.reflection = std::abs(waves.reflected);
    result.transmission = std::abs(waves.transmitted);
    result.mean_drift_force = waves.direction * bem2d::far_field_drift_force(waves, model.water_density, model.gravity);
  }
  return result;
}

NaturalFrequencies natural_frequencies(const bem2d::SectionSolver& solver, const SectionMotionModel& model,
                                       const Eigen::Matrix3d& external_restoring) {
  const Eigen::Matrix3d restoring = 0.5 * ((model.restoring + external_restoring) +
                                           (model.restoring + external_restoring).transpose());
  // omega^2 of the mode dominated (by kinetic energy) by `mode`, for the added mass `added`.
  auto mode_eigenvalue = [&](const Eigen::Matrix3d& added, int mode) {
    const Eigen::Matrix3d inertia = model.mass + 0.5 * (added + added.transpose());
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> eigen(restoring, inertia);
    double best_fraction = -1.0;
    double best = 0.0;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d v = eigen.eigenvectors().col(j);
      double total = 0.0;
      for (int k = 0; k < 3; ++k) total += v(k) * v(k) * inertia(k, k);
      const double fraction = v(mode) * v(mode) * inertia(mode, mode) / total;
      if (fraction > best_fraction) {
        best_fraction = fraction;
        best = eigen.eigenvalues()(j);
      }
    }
    return best;
  };
  auto eigenvalue = [&](double omega, int mode) {
    return mode_eigenvalue(solver.solve({omega, {90.0}, {}, {}}).added_mass, mode);
  };
  const Eigen::Matrix3d infinite_frequency = solver.infinite_frequency_added_mass();
  auto solve_mode = [&](int mode, int& iterations) {
    // Start from the infinite-frequency added mass, then iterate omega = sqrt(lambda(omega)).
    double omega = std::sqrt(std::max(mode_eigenvalue(infinite_frequency, mode), 1e-12));
    // Secant on h(omega) = omega^2 - lambda(omega), started from two fixed-point steps.
    double previous = omega;
    const double first = eigenvalue(previous, mode);
    double h_previous = previous * previous - first;
    omega = std::sqrt(std::max(first, 1e-12));
    iterations = 1;
    for (; iterations < 60; ++iterations) {
      const double h = omega * omega - eigenvalue(omega, mode);
      if (std::abs(h) <= 1e-10 * omega * omega) return omega;
      double next = omega - h * (omega - previous) / (h - h_previous);
      if (!std::isfinite(next) || next <= 0.0) next = std::sqrt(std::max(eigenvalue(omega, mode), 1e-12));
      previous = omega;
      h_previous = h;
      omega = next;
    }
    throw NumericalError(fmt::format(
        "motions2d: the natural frequency of mode {} did not converge (last omega = {:g} rad/s); is the mode "
        "restored (GM > 0)?",
        mode == bem2d::heave ? "heave" : "roll", omega));
  };
  NaturalFrequencies result;
  result.heave = solve_mode(bem2d::heave, result.heave_iterations);
  result.roll = solve_mode(bem2d::roll, result.roll_iterations);
  return result;
}

}  // namespace seastrip::motions2d
