#include "seastrip/timedomain/forces/wetted_hull.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "seastrip/timedomain/physics_checks.hpp"
#include "../heading.hpp"
#include "../phasor_clock.hpp"
#include "seastrip/timedomain/forces/linear_excitation.hpp"

namespace seastrip::timedomain {
namespace {

std::vector<double> omegas_of(const std::vector<HullWave>& waves) {
  std::vector<double> out;
  for (const auto& w : waves) out.push_back(w.omega);
  return out;
}
std::vector<double> phases_of(const std::vector<HullWave>& waves) {
  std::vector<double> out;
  for (const auto& w : waves) out.push_back(w.phase);
  return out;
}

class HullRun final : public WettedHullRun {
 public:
  HullRun(const WettedHull& model, double time_step)
      : model_(model), clock_(omegas_of(model.waves()), phases_of(model.waves()), time_step), incident_(model.waves().size()) {
    for (const auto& w : model.waves()) direction_.push_back(detail::heading_direction(w.heading_deg));
  }

  void step_starting(std::size_t, bool half_steps) override { multistep_ = !half_steps; }

  void add_force(const Evaluation& e, Vector6& force) override {
    const double ramp = ramp_factor(e.time, model_.ramp_time());
    const auto& phasor = clock_.at(e.time);
    const auto& waves = model_.waves();
    for (std::size_t c = 0; c < waves.size(); ++c) {
      incident_[c] = {waves[c].amplitude * ramp, waves[c].wave_number, direction_[c].first, direction_[c].second,
                      waves[c].omega * e.time + waves[c].phase, phasor[c]};
    }
    // ABM4: the corrector's evaluation (the next step's first) takes the predictor's surge for
    // the wave phases, so the hull reuses the predictor's depth profiles (the surge only shifts
    // the phases; the two differ by the corrector's change, O(h^5)).
    Vector6 motion = e.x;
    if (e.fraction == 0.0 && e.time == frozen_time_) motion(0) = frozen_surge_;
    if (e.fraction == 1.0 && multistep_) {
      frozen_time_ = e.time;
      frozen_surge_ = e.x(0);
    }
    const bool keep = model_.keeps_station_forces() && e.fraction == 0.0;
    const auto f = model_.hull().forces(motion, incident_, model_.froude_krylov(), keep ? &station_forces_ : nullptr);
    force += f.hydrostatic + f.froude_krylov;
    if (f.deck_wet && deck_wet_evaluations_++ == 0) first_deck_wet_ = e.time;
    if (f.profile_fallbacks > 0 && fallback_stations_ == 0) first_fallback_ = e.time;
    fallback_stations_ += f.profile_fallbacks;
  }

  [[nodiscard]] const std::vector<double>& station_forces() const override { return station_forces_; }

  void report(Diagnostics& diagnostics) const override {
    report_deck_immersion(first_deck_wet_, deck_wet_evaluations_, true, diagnostics);
    report_exact_station_fallbacks(first_fallback_, fallback_stations_, diagnostics);
  }

 private:
  const WettedHull& model_;
  detail::PhasorClock clock_;
  std::vector<IncidentComponent> incident_;
  std::vector<std::pair<double, double>> direction_;
  bool multistep_ = false;
  double frozen_time_ = std::numeric_limits<double>::quiet_NaN(), frozen_surge_ = 0.0;
  long deck_wet_evaluations_ = 0;
  double first_deck_wet_ = 0.0;
  long fallback_stations_ = 0;
  double first_fallback_ = 0.0;
  std::vector<double> station_forces_;
};

}  // namespace

WettedHull::WettedHull(std::shared_ptr<const ShipWettedHull> hull, std::vector<HullWave> waves, double ramp_time, bool froude_krylov,
                       Matrix6 linear_restoring, bool keep_station_forces)
    : hull_(std::move(hull)), waves_(std::move(waves)), ramp_time_(ramp_time), froude_krylov_(froude_krylov),
      linear_restoring_(std::move(linear_restoring)), keep_station_forces_(keep_station_forces) {}

std::string WettedHull::name() const {
  return froude_krylov_ ? "exact wetted hull (hydrostatics and Froude-Krylov)" : "exact wetted hull (hydrostatics)";
}

std::unique_ptr<ForceModel::Run> WettedHull::start(const Vector6&, const Vector6&, double time_step, std::size_t) const {
  return std::make_unique<HullRun>(*this, time_step);
}

}  // namespace seastrip::timedomain
