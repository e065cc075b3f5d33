#include "seastrip/timedomain/forces/linear_excitation.hpp"

#include <cmath>

#include "../phasor_clock.hpp"

namespace seastrip::timedomain {
namespace {

class ExcitationRun final : public ForceModel::Run {
 public:
  ExcitationRun(const LinearExcitation& model, double time_step) : model_(model), clock_(omegas(model), phases(model), time_step) {}

  void add_force(const Evaluation& e, Vector6& force) override {
    const double ramp = ramp_factor(e.time, model_.ramp_time());
    const auto& phasor = clock_.at(e.time);
    const auto& components = model_.components();
    for (std::size_t c = 0; c < components.size(); ++c) {
      const double a = components[c].amplitude * ramp;
      const std::complex<double> p = phasor[c];
      for (int k = 0; k < 6; ++k) {
        const std::complex<double> x = components[c].force(k);
        force(k) += a * (x.real() * p.real() - x.imag() * p.imag());
      }
    }
  }

 private:
  static std::vector<double> omegas(const LinearExcitation& m) {
    std::vector<double> out;
    for (const auto& c : m.components()) out.push_back(c.omega);
    return out;
  }
  static std::vector<double> phases(const LinearExcitation& m) {
    std::vector<double> out;
    for (const auto& c : m.components()) out.push_back(c.phase);
    return out;
  }
  const LinearExcitation& model_;
  detail::PhasorClock clock_;
};

}  // namespace

double ramp_factor(double t, double ramp_time) {
  return ramp_time > 0.0 && t < ramp_time ? 0.5 * (1.0 - std::cos(pi * t / ramp_time)) : 1.0;
}

LinearExcitation::LinearExcitation(std::vector<ExcitationComponent> components, double ramp_time)
    : components_(std::move(components)), ramp_time_(ramp_time) {}

std::unique_ptr<ForceModel::Run> LinearExcitation::start(const Vector6&, double time_step, std::size_t) const {
  return std::make_unique<ExcitationRun>(*this, time_step);
}

double LinearExcitation::elevation(double t) const {
  double zeta = 0.0;
  for (const auto& c : components_) zeta += c.amplitude * std::cos(c.omega * t + c.phase);
  return ramp_factor(t, ramp_time_) * zeta;
}

}  // namespace seastrip::timedomain
