#include "seastrip/timedomain/forces/linear_excitation.hpp"

#include <cmath>

#include "../phasor_clock.hpp"
#include "seastrip/core/constants.hpp"

namespace seastrip::timedomain {
namespace {

template <int Dofs>
class ExcitationRun final : public BodyForceModel<Dofs>::Run {
 public:
  ExcitationRun(const LinearWaveExcitation<Dofs>& model, double time_step)
      : model_(model), clock_(omegas(model), phases(model), time_step) {}

  void add_force(const BodyEvaluation<Dofs>& e, BodyVector<Dofs>& force) override {
    const double ramp = ramp_factor(e.time, model_.ramp_time());
    const auto& phasor = clock_.at(e.time);
    const auto& components = model_.components();
    for (std::size_t c = 0; c < components.size(); ++c) {
      const double a = components[c].amplitude * ramp;
      const std::complex<double> p = phasor[c];
      for (int k = 0; k < Dofs; ++k) {
        const std::complex<double> x = components[c].force(k);
        force(k) += a * (x.real() * p.real() - x.imag() * p.imag());
      }
    }
  }

 private:
  static std::vector<double> omegas(const LinearWaveExcitation<Dofs>& m) {
    std::vector<double> out;
    for (const auto& c : m.components()) out.push_back(c.omega);
    return out;
  }
  static std::vector<double> phases(const LinearWaveExcitation<Dofs>& m) {
    std::vector<double> out;
    for (const auto& c : m.components()) out.push_back(c.phase);
    return out;
  }
  const LinearWaveExcitation<Dofs>& model_;
  detail::PhasorClock clock_;
};

}  // namespace

double ramp_factor(double t, double ramp_time) {
  return ramp_time > 0.0 && t < ramp_time ? 0.5 * (1.0 - std::cos(pi * t / ramp_time)) : 1.0;
}

template <int Dofs>
LinearWaveExcitation<Dofs>::LinearWaveExcitation(std::vector<Component> components, double ramp_time)
    : components_(std::move(components)), ramp_time_(ramp_time) {}

template <int Dofs>
std::unique_ptr<typename LinearWaveExcitation<Dofs>::Run> LinearWaveExcitation<Dofs>::start(const Vector&, const Vector&, double time_step,
                                                                                      std::size_t) const {
  return std::make_unique<ExcitationRun<Dofs>>(*this, time_step);
}

template <int Dofs>
double LinearWaveExcitation<Dofs>::elevation(double t) const {
  double zeta = 0.0;
  for (const auto& c : components_) zeta += c.amplitude * std::cos(c.omega * t + c.phase);
  return ramp_factor(t, ramp_time_) * zeta;
}

template class LinearWaveExcitation<3>;
template class LinearWaveExcitation<6>;

}  // namespace seastrip::timedomain
