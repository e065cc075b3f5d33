#include "seastrip/strip/loads.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/core/quadrature.hpp"

namespace seastrip::strip {
namespace {

using complex = std::complex<double>;

// Station weights of int_{from}^{end} g dx (lever_power 0) or int (x - from) g dx (1) for values g
// at the stations x (increasing); the value at `from` is interpolated linearly between its two
// neighbours, and the forward part is integrated by the same uneven Simpson rule as the ship.
std::vector<double> partial_weights(const std::vector<double>& x, double from, int lever_power) {
  std::vector<double> weights(x.size(), 0.0);
  const double tolerance = 1e-9 * (x.back() - x.front());
  if (from >= x.back() - tolerance) return weights;
  std::vector<double> points{from};
  std::vector<std::size_t> index{x.size()};  // x.size(): the interpolated cut point
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] > from + tolerance) {
      points.push_back(x[i]);
      index.push_back(i);
    } else if (std::abs(x[i] - from) <= tolerance) {
      index.front() = i;  // the cut is on a station
    }
  }
  if (from < x.front() - tolerance) {  // aft of the hull: the whole ship (zero values aft)
    points.erase(points.begin());
    index.erase(index.begin());
  }
  const auto w = longitudinal_weights(points);
  for (std::size_t q = 0; q < points.size(); ++q) {
    const double factor = w[q] * (lever_power == 0 ? 1.0 : points[q] - from);
    if (index[q] < x.size()) {
      weights[index[q]] += factor;
    } else {
      const auto upper = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), from) - x.begin());
      const double t = (from - x[upper - 1]) / (x[upper] - x[upper - 1]);
      weights[upper - 1] += (1.0 - t) * factor;
      weights[upper] += t * factor;
    }
  }
  return weights;
}

std::vector<double> boundary_weights(const std::vector<double>& x, double at) {
  std::vector<double> weights(x.size(), 0.0);
  const double tolerance = 1e-9 * (x.back() - x.front());
  if (at <= x.front() + tolerance) {
    if (at >= x.front() - tolerance) weights.front() = 1.0;
    return weights;
  }
  if (at >= x.back() - tolerance) {
    if (at <= x.back() + tolerance) weights.back() = 1.0;
    return weights;
  }
  const auto upper = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double t = (at - x[upper - 1]) / (x[upper] - x[upper - 1]);
  weights[upper - 1] = 1.0 - t;
  weights[upper] = t;
  return weights;
}

std::vector<double> station_positions(const ShipModel& ship) {
  std::vector<double> x;
  for (const auto& s : ship.hull().stations()) x.push_back(s.x - ship.hull().midship_x());
  return x;
}

}  // namespace

void MassDistribution::validate(const std::string& source) const {
  IssueList issues;
  if (x.size() != mass_per_length.size()) {
    issues.add({source, 0, "mass distribution", fmt::format("{} x, {} mass_per_length", x.size(), mass_per_length.size()),
                "x and mass_per_length must have the same length"});
  }
  if (x.size() < 2) issues.add({source, 0, "mass distribution", std::to_string(x.size()), "needs at least 2 points"});
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) issues.add({source, 0, fmt::format("x[{}]", i), fmt::format("{}", x[i]), "must be finite"});
    if (i > 0 && !(x[i] > x[i - 1])) {
      issues.add({source, 0, fmt::format("x[{}]", i), fmt::format("{}", x[i]), "x must increase strictly"});
    }
  }
  for (std::size_t i = 0; i < mass_per_length.size(); ++i) {
    if (!(mass_per_length[i] >= 0.0) || !std::isfinite(mass_per_length[i])) {
      issues.add({source, 0, fmt::format("mass_per_length[{}]", i), fmt::format("{}", mass_per_length[i]),
                  "must be finite and >= 0 kg/m"});
    }
  }
  issues.throw_if_any();
}

double MassDistribution::integral(double from, int lever_power, int x_power) const {
  // Three-point Gauss-Legendre per piece: exact for the linear m times a cubic.
  constexpr double node = 0.7745966692414834;  // sqrt(3/5)
  constexpr double nodes[] = {-node, 0.0, node};
  constexpr double weights[] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = std::max(x[i], from), b = x[i + 1];
    if (!(b > a)) continue;
    const double half = 0.5 * (b - a), middle = 0.5 * (a + b);
    for (int q = 0; q < 3; ++q) {
      const double xq = middle + half * nodes[q];
      const double m = mass_per_length[i] + (mass_per_length[i + 1] - mass_per_length[i]) * (xq - x[i]) / (x[i + 1] - x[i]);
      sum += half * weights[q] * m * std::pow(xq - from, lever_power) * std::pow(xq, x_power);
    }
  }
  return sum;
}

double MassDistribution::mass() const { return integral(x.front(), 0, 0); }

double MassDistribution::centre() const { return integral(x.front(), 0, 1) / mass(); }

double MassDistribution::pitch_gyradius() const {
  const double xg = centre();
  return std::sqrt(std::max(0.0, integral(x.front(), 0, 2) / mass() - xg * xg));
}

MassDistribution MassDistribution::matching(const ShipModel& ship) {
  const auto x = station_positions(ship);
  std::vector<double> area(x.size(), 0.0);
  for (const auto& st : ship.stations()) area[st.hull_index] = st.section.properties().area;
  const auto w = longitudinal_weights(x);
  const double length = ship.length();
  const auto& m = ship.mass();
  const double xg = m.centre_of_gravity.x();
  const double second = m.pitch_gyradius * m.pitch_gyradius + xg * xg;  // int m x^2 / mass
  // Moments of A xi^n (n = 0..4) with the station rule; solve for c0..c2 (mass, first, second moment).
  double moments[5] = {0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int n = 0; n < 5; ++n) moments[n] += w[i] * area[i] * std::pow(x[i] / length, n);
  }
  Eigen::Matrix3d system;
  Eigen::Vector3d rhs{m.mass, m.mass * xg / length, m.mass * second / (length * length)};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) system(r, c) = moments[r + c];
  }
  const Eigen::Vector3d c = system.colPivHouseholderQr().solve(rhs);
  MassDistribution d;
  d.x = x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i] / length;
    d.mass_per_length.push_back(area[i] * (c(0) + c(1) * xi + c(2) * xi * xi));
  }
  IssueList issues;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (d.mass_per_length[i] < 0.0) {
      issues.add({ship.hull().source(), 0, "pitch_gyradius", fmt::format("{:g}", m.pitch_gyradius),
                  fmt::format("a mass distribution shaped like the displacement cannot have this gyradius (negative "
                              "mass {:.4g} kg/m at x = {:.4g} m); give the distribution explicitly",
                              d.mass_per_length[i], x[i])});
      break;
    }
  }
  issues.throw_if_any();
  // Its mass and moments are those of the piecewise-linear integral, close to the station rule's;
  // rescale the mass exactly.
  const double scale = m.mass / d.mass();
  for (auto& v : d.mass_per_length) v *= scale;
  return d;
}

VerticalLoadModel::VerticalLoadModel(const ShipModel& ship, MassDistribution distribution, std::vector<LoadCut> cuts)
    : distribution_(std::move(distribution)) {
  const std::string source = ship.hull().source();
  distribution_.validate(source);
  IssueList issues;
  const auto& m = ship.mass();
  const double mass = distribution_.mass();
  if (std::abs(mass - m.mass) > 0.01 * m.mass) {
    issues.add({source, 0, "mass distribution", fmt::format("{:.6g} kg", mass),
                fmt::format("its mass must be the ship's {:.6g} kg within 1 %", m.mass)});
  }
  if (std::abs(distribution_.centre() - m.centre_of_gravity.x()) > 0.005 * ship.length()) {
    issues.add({source, 0, "mass distribution", fmt::format("LCG {:.4g} m", distribution_.centre()),
                fmt::format("its centre must be the ship's LCG {:.4g} m within 0.5 % of Lpp", m.centre_of_gravity.x())});
  }
  if (std::abs(distribution_.pitch_gyradius() - m.pitch_gyradius) > 0.03 * m.pitch_gyradius) {
    issues.add({source, 0, "mass distribution", fmt::format("pitch gyradius {:.4g} m", distribution_.pitch_gyradius()),
                fmt::format("must be the ship's pitch_gyradius {:.4g} m within 3 %", m.pitch_gyradius)});
  }
  const auto x = station_positions(ship);
  for (const auto& c : cuts) {
    if (!(c.x >= x.front() && c.x <= x.back())) {
      issues.add({source, 0, fmt::format("load cut '{}'", c.name), fmt::format("x = {:g} m", c.x),
                  fmt::format("must lie on the hull, {:.4g} <= x <= {:.4g} m from midship", x.front(), x.back())});
    }
  }
  issues.throw_if_any();
  buoyancy_.assign(x.size(), 0.0);
  heave_stiffness_.assign(x.size(), 0.0);
  const double rho_g = ship.options().water_density * ship.options().gravity;
  for (const auto& st : ship.stations()) {
    const auto p = st.section.properties();
    buoyancy_[st.hull_index] = rho_g * p.area;
    heave_stiffness_[st.hull_index] = rho_g * p.waterline_beam;
  }
  for (auto& c : cuts) {
    Cut cut;
    cut.cut = c;
    cut.shear_weights = partial_weights(x, c.x, 0);
    cut.moment_weights = partial_weights(x, c.x, 1);
    cut.boundary_weights = boundary_weights(x, c.x);
    cut.mass = distribution_.integral(c.x, 0, 0);
    cut.mass_x = distribution_.integral(c.x, 0, 1);
    cut.mass_lever = distribution_.integral(c.x, 1, 0);
    cut.mass_lever_x = distribution_.integral(c.x, 1, 1);
    cuts_.push_back(std::move(cut));
  }
}

std::vector<VerticalLoadResponse> vertical_load_raos(const ShipModel& ship, const VerticalLoadModel& loads,
                                                     const std::vector<ConditionResult>& results) {
  const auto& stations = ship.stations();
  const Matrix36 slope = section_motion_slope();
  std::vector<VerticalLoadResponse> out;
  for (const auto& r : results) {
    VerticalLoadResponse response;
    response.shear.assign(loads.cuts().size(), 0.0);
    response.moment.assign(loads.cuts().size(), 0.0);
    if (!r.valid || r.section_added_mass.size() != stations.size()) {
      out.push_back(std::move(response));
      continue;
    }
    const double omega = r.encounter_frequency;  // signed: m = a - i b / omega_e also when overtaking
    const double speed = r.condition.speed;
    const complex i_omega(0.0, omega);
    const complex acceleration_heave = -omega * omega * r.motions(2);
    const complex acceleration_pitch = -omega * omega * r.motions(4);
    // Per station: fluid force density except the momentum-flux terms, the radiation momentum
    // and the diffraction force (for the speed terms).
    std::vector<complex> force(stations.size()), momentum(stations.size()), diffraction(stations.size());
    for (std::size_t s = 0; s < stations.size(); ++s) {
      const auto& st = stations[s];
      const Matrix36 p = section_motion_map(st.x);
      const Eigen::Vector3cd velocity = (i_omega * p.cast<complex>() - speed * slope.cast<complex>()) * r.motions;
      const Eigen::Matrix3cd m = r.section_added_mass[s].cast<complex>() - complex(0.0, 1.0 / omega) * r.section_damping[s].cast<complex>();
      momentum[s] = (m * velocity)(1);
      diffraction[s] = r.section_diffraction[s](1);
      const complex heave_here = (p.cast<complex>() * r.motions)(1);
      force[s] = -loads.station_heave_stiffness()[st.hull_index] * heave_here + r.section_froude_krylov[s](1) +
                 diffraction[s] - i_omega * momentum[s];
    }
    const complex speed_factor = speed / i_omega;
    for (std::size_t c = 0; c < loads.cuts().size(); ++c) {
      const auto& cut = loads.cuts()[c];
      complex shear_force = 0.0, moment_force = 0.0, boundary_momentum = 0.0, boundary_diffraction = 0.0,
              shear_momentum = 0.0, shear_diffraction = 0.0;
      for (std::size_t s = 0; s < stations.size(); ++s) {
        const std::size_t h = stations[s].hull_index;
        shear_force += cut.shear_weights[h] * force[s];
        moment_force += cut.moment_weights[h] * force[s];
        boundary_momentum += cut.boundary_weights[h] * momentum[s];
        boundary_diffraction += cut.boundary_weights[h] * diffraction[s];
        shear_momentum += cut.shear_weights[h] * momentum[s];
        shear_diffraction += cut.shear_weights[h] * diffraction[s];
      }
      // Momentum flux through the cut and the diffraction speed terms (header).
      shear_force += -speed * boundary_momentum + speed_factor * boundary_diffraction;
      moment_force += -speed * shear_momentum + speed_factor * shear_diffraction;
      response.shear[c] = cut.mass * acceleration_heave - cut.mass_x * acceleration_pitch - shear_force;
      response.moment[c] = cut.mass_lever * acceleration_heave - cut.mass_lever_x * acceleration_pitch - moment_force;
    }
    out.push_back(std::move(response));
  }
  return out;
}

}  // namespace seastrip::strip
