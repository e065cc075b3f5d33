#include "seastrip/strip/ship_roll_damping.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/strip/ship.hpp"

namespace seastrip::strip {

void ShipRollDampingModel::validate(const std::string& source) const {
  IssueList issues;
  if (!(bilge_keels.breadth >= 0.0)) {
    issues.add({source, 0, "bilge_keel_breadth", fmt::format("{}", bilge_keels.breadth), "must be >= 0"});
  }
  if (bilge_keels.breadth > 0.0 && !(bilge_keels.x_fore > bilge_keels.x_aft)) {
    issues.add({source, 0, "bilge_keel_x_fore", fmt::format("{}", bilge_keels.x_fore),
                fmt::format("the forward end must be forward of the aft end ({:g})", bilge_keels.x_aft)});
  }
  if (!(kinematic_viscosity > 0.0)) {
    issues.add({source, 0, "kinematic_viscosity", fmt::format("{}", kinematic_viscosity), "must be > 0"});
  }
  if (!(user_linear >= 0.0)) issues.add({source, 0, "linear", fmt::format("{}", user_linear), "must be >= 0"});
  issues.throw_if_any();
}

double lift_kappa(double cm) {
  if (cm <= 0.91) return 0.0;
  const double d = std::min(cm, 1.0) - 0.91;
  return 106.0 * d * d - 700.0 * d * d * d;
}

double wave_damping_speed_ratio(double omega, double speed, double draft, double gravity) {
  if (speed <= 0.0) return 1.0;
  // Ikeda, Himeno & Tanaka (1978); numerics brief 3.1.
  const double tau = speed * omega / gravity;
  const double xi = omega * omega * draft / gravity;
  const double a1 = 1.0 + std::pow(xi, -1.2) * std::exp(-2.0 * xi);
  const double a2 = 0.5 + std::exp(-2.0 * xi) / xi;
  return 0.5 * (a2 + 1.0 + (a2 - 1.0) * std::tanh(20.0 * (tau - 0.3)) +
                (2.0 * a1 - a2 - 1.0) * std::exp(-150.0 * (tau - 0.25) * (tau - 0.25)));
}

ShipRollDamping ship_roll_damping(const ShipModel& ship, const ShipRollDampingModel& model, double roll_amplitude,
                                  double omega, double speed, double wave_damping_about_g) {
  ShipRollDamping result;
  result.user_linear = model.user_linear;
  result.wave_zero_speed = wave_damping_about_g;
  if (model.kind == ShipRollDampingModel::Kind::none) return result;
  const double rho = ship.options().water_density;
  const double length = ship.length();
  const double z_g = ship.mass().centre_of_gravity.z();
  const double eddy_speed_factor = [&] {
    if (speed <= 0.0) return 1.0;
    const double k = 0.04 * omega * length / speed;  // 0.04 K, K = omega L / U
    return k * k / (1.0 + k * k);
  }();
  // Per-station bilge-keel damping, integrated piecewise-linearly over the keels' extent.
  std::vector<double> keel_x, keel_normal, keel_pressure;
  for (const auto& st : ship.stations()) {
    const roll::SectionParticulars& particulars = st.roll_particulars;  // about G
    if (model.friction) result.friction += st.weight * roll::friction_damping(particulars, roll_amplitude, omega, rho, model.kinematic_viscosity);
    if (model.eddy) {
      if (st.eddy_coefficient) {
        result.eddy += st.weight * eddy_speed_factor *
                       roll::eddy_damping_with_coefficient(*st.eddy_coefficient, particulars.draft, roll_amplitude, omega, rho);
      } else {
        ++result.sections_without_eddy;  // outside Ikeda's range (StripStation::eddy_coefficient)
      }
    }
    if (model.bilge_keels.breadth > 0.0) {
      const auto keels = roll::bilge_keel_damping(particulars, {model.bilge_keels.breadth, 1.0}, roll_amplitude, omega, rho);
      keel_x.push_back(st.x);
      keel_normal.push_back(keels.normal_force);
      keel_pressure.push_back(keels.hull_pressure);
    }
  }
  if (model.friction && speed > 0.0) result.friction *= 1.0 + 4.1 * speed / (omega * length);
  if (model.bilge_keels.breadth > 0.0) {
    const double xa = model.bilge_keels.x_aft;
    const double xf = model.bilge_keels.x_fore;
    for (std::size_t i = 1; i < keel_x.size(); ++i) {
      const double lo = std::max(keel_x[i - 1], xa);
      const double hi = std::min(keel_x[i], xf);
      if (!(hi > lo)) continue;
      const auto at = [&](const std::vector<double>& v, double x) {
        const double t = (x - keel_x[i - 1]) / (keel_x[i] - keel_x[i - 1]);
        return v[i - 1] + t * (v[i] - v[i - 1]);
      };
      result.bilge_keel_normal += 0.5 * (hi - lo) * (at(keel_normal, lo) + at(keel_normal, hi));
      result.bilge_keel_hull_pressure += 0.5 * (hi - lo) * (at(keel_pressure, lo) + at(keel_pressure, hi));
    }
  }
  const auto& h = ship.hydrostatics();
  if (model.lift && speed > 0.0) {
    // Ikeda, Himeno & Tanaka (1978): the hull as a low-aspect-ratio wing, OG down to G.
    const double d = h.draft;
    const double og = -z_g;
    const double l0 = 0.3 * d;
    const double lr = 0.5 * d;
    const double k_n = 2.0 * pi * d / length + lift_kappa(h.midship_coefficient) * (4.1 * h.beam / length - 0.045);
    result.lift = 0.5 * rho * length * d * speed * k_n * l0 * lr * (1.0 - 1.4 * og / lr + 0.7 * og * og / (l0 * lr));
  }
  if (model.wave_speed_correction) {
    result.wave_speed_correction =
        (wave_damping_speed_ratio(omega, speed, h.draft, ship.options().gravity) - 1.0) * wave_damping_about_g;
  }
  return result;
}

}  // namespace seastrip::strip
