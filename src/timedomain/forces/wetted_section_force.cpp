#include "seastrip/timedomain/forces/wetted_section_force.hpp"

#include <fmt/format.h>

#include <cmath>

#include "../section_history.hpp"
#include "seastrip/timedomain/forces/linear_excitation.hpp"
#include "seastrip/timedomain/physics_checks.hpp"

namespace seastrip::timedomain {
namespace {

class WettedSectionRun final : public SectionForceModel::Run {
 public:
  WettedSectionRun(const WettedSectionForce& model, const std::array<std::unique_ptr<detail::HatWeights>, 6>& weights,
                   std::size_t memory_length, std::size_t steps, double h, const std::function<Vector3(double)>& past,
                   const Vector3& v0)
      : model_(model), weights_(weights), history_(memory_length, steps, h, past), current_(v0) {
    history_.store(0, current_);
  }

  void step_starting(std::size_t n, bool half_steps) override {
    if (!model_.radiated_elevation()) return;
    for (int sm = 0; sm < 6; ++sm) sums_[sm] = history_.sums(*weights_[sm], sm % 3, n, half_steps);
  }

  void add_force(const SectionEvaluation& e, Vector3& force) override {
    const auto& o = model_.options();
    const double ramp = ramp_factor(e.time, o.ramp_time);
    FreeSurfaceLine line;
    line.y0 = o.side_y[0];
    line.y1 = o.side_y[1];
    std::array<double, 2> z_side = incident_and_diffracted(e.time, ramp);
    if (model_.radiated_elevation()) {
      for (int sm = 0; sm < 6; ++sm) {
        z_side[sm / 3] += detail::convolution_at(e.fraction, sums_[sm], *weights_[sm], e.v(sm % 3), current_(sm % 3));
      }
    }
    line.z0 = z_side[0];
    line.z1 = z_side[1];
    const auto pressure = model_.section().forces(e.x, line, o.water_density, o.gravity, components_);
    if (o.hydrostatics) {
      force += pressure.hydrostatic;
      force(1) -= o.weight;
      if (pressure.deck_wet && deck_wet_evaluations_++ == 0) deck_wet_time_ = e.time;
    }
    if (o.froude_krylov) force += pressure.froude_krylov;
  }

  void step_taken(std::size_t n, const Vector3&, const Vector3& v) override {
    if (!model_.radiated_elevation()) return;
    history_.store(n + 1, v);
    current_ = v;
  }

  void report(Diagnostics& diagnostics) const override {
    report_deck_immersion(deck_wet_time_, deck_wet_evaluations_, false, diagnostics);
  }

 private:
  // The incident (and diffracted) elevation at the two sides, and the Froude-Krylov pressure
  // components of the incident wave.
  std::array<double, 2> incident_and_diffracted(double t, double ramp) {
    const auto& o = model_.options();
    std::array<double, 2> z_side{0.0, 0.0};
    components_.clear();
    for (const auto& w : model_.waves()) {
      const double a = ramp * w.amplitude;
      const double phase = w.omega * t + w.phase;
      if (o.free_surface != FreeSurfaceModel::still_water) {
        for (int side = 0; side < 2; ++side) z_side[side] += a * std::cos(phase - w.wave_number * o.side_y[side] * o.sin_heading);
      }
      if (o.free_surface == FreeSurfaceModel::full) {
        const std::complex<double> phasor = a * std::exp(std::complex<double>(0.0, phase));
        for (int side = 0; side < 2; ++side) z_side[side] += (w.diffracted_side[side] * phasor).real();
      }
      if (o.froude_krylov) append_incident_pressure(components_, a, w.wave_number, phase, o.sin_heading, o.water_depth);
    }
    return z_side;
  }

  const WettedSectionForce& model_;
  const std::array<std::unique_ptr<detail::HatWeights>, 6>& weights_;
  detail::SectionVelocityHistory history_;
  std::array<std::array<double, 3>, 6> sums_{};
  Vector3 current_;  // v_n during step n
  std::vector<PressureComponent> components_;
  double deck_wet_time_ = 0.0;
  long deck_wet_evaluations_ = 0;
};

}  // namespace

WettedSectionForce::WettedSectionForce(std::shared_ptr<const WettedSection> section, std::vector<SectionWave> waves,
                                       WettedSectionOptions options, Matrix3 linear_restoring,
                                       std::shared_ptr<const memory::ElevationResponses> elevation, double time_step,
                                       std::size_t memory_length, std::function<Vector3(double)> past_velocity)
    : section_(std::move(section)), waves_(std::move(waves)), options_(options), linear_restoring_(std::move(linear_restoring)),
      time_step_(time_step), memory_length_(memory_length), past_velocity_(std::move(past_velocity)) {
  if (!radiated_elevation()) return;
  if (!elevation || !(time_step > 0.0)) {
    throw InputError({{"time domain", 0, "free_surface", "full",
                       "the radiated elevation needs the elevation responses and the time step"}});
  }
  const double dt_h = elevation->time_step();
  const double end_h = dt_h * static_cast<double>(elevation->samples() - 1);
  for (int sm = 0; sm < 6; ++sm) {
    // h_sm(t) linear between its samples, 0 beyond the last.
    const auto kernel = [&](double t) {
      const double position = t / dt_h;
      const auto n = static_cast<std::size_t>(position);
      if (n + 1 >= elevation->samples()) return 0.0;
      const double f = position - static_cast<double>(n);
      return (1.0 - f) * elevation->sample(sm / 3, sm % 3, n) + f * elevation->sample(sm / 3, sm % 3, n + 1);
    };
    elevation_weights_[sm] =
        std::make_unique<detail::HatWeights>(detail::hat_kernel_weights(kernel, end_h, dt_h, time_step_, memory_length_));
  }
}

WettedSectionForce::~WettedSectionForce() = default;

std::string WettedSectionForce::name() const {
  if (!options_.hydrostatics) return "exact wetted section (Froude-Krylov)";
  return options_.froude_krylov ? "exact wetted section (hydrostatics and Froude-Krylov)" : "exact wetted section (hydrostatics)";
}

std::unique_ptr<SectionForceModel::Run> WettedSectionForce::start(const Vector3&, const Vector3& v0, double time_step,
                                                                 std::size_t steps) const {
  return std::make_unique<WettedSectionRun>(*this, elevation_weights_, radiated_elevation() ? memory_length_ : 0,
                                            radiated_elevation() ? steps : 0, time_step, past_velocity_, v0);
}

void WettedSectionForce::check(const SectionBodyOptions& options, IssueList& issues) const {
  if (!radiated_elevation()) return;
  if (options.integrator == Integrator::adaptive) {
    issues.add({"time domain", 0, "free_surface", "full",
                "the radiated elevation at the body is a convolution over the velocity history: use rk4, or free_surface = "
                "incident"});
  }
  if (std::abs(options.time_step - time_step_) > 1e-12 * time_step_) {
    issues.add({"time domain", 0, "time_step", fmt::format("{:g}", options.time_step),
                fmt::format("the radiated elevation's weights were made for a step of {:g} s", time_step_)});
  }
}

}  // namespace seastrip::timedomain
