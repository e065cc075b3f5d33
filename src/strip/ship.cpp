#include "seastrip/strip/ship.hpp"

#include <fmt/format.h>

#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/core/quadrature.hpp"

namespace seastrip::strip {
namespace {

Eigen::Matrix3d skew(const Vector3& r) {
  Eigen::Matrix3d s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

}  // namespace

Matrix6 MassProperties::mass_matrix() const {
  const Vector3& r = centre_of_gravity;
  Eigen::Matrix3d inertia_g = Eigen::Matrix3d::Zero();
  inertia_g(0, 0) = mass * roll_gyradius * roll_gyradius;
  inertia_g(1, 1) = mass * pitch_gyradius * pitch_gyradius;
  inertia_g(2, 2) = mass * yaw_gyradius * yaw_gyradius;
  // Parallel axes: I_O = I_G + m (r.r 1 - r r^T).
  const Eigen::Matrix3d inertia_o = inertia_g + mass * (r.dot(r) * Eigen::Matrix3d::Identity() - r * r.transpose());
  Matrix6 m = Matrix6::Zero();
  m.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass * skew(r);
  m.bottomLeftCorner<3, 3>() = mass * skew(r);
  m.bottomRightCorner<3, 3>() = inertia_o;
  return m;
}

void MassProperties::validate(const std::string& source) const {
  IssueList issues;
  const auto positive = [&](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) issues.add({source, 0, field, fmt::format("{}", v), "must be > 0"});
  };
  positive("mass", mass);
  positive("roll_gyradius", roll_gyradius);
  positive("pitch_gyradius", pitch_gyradius);
  positive("yaw_gyradius", yaw_gyradius);
  if (!centre_of_gravity.allFinite()) issues.add({source, 0, "centre_of_gravity", "", "must be finite"});
  issues.throw_if_any();
}

void StripOptions::validate(const std::string& source) const {
  IssueList issues;
  if (panels < 8 || panels > 400) issues.add({source, 0, "panels", std::to_string(panels), "must be in 8 ... 400"});
  if (!(surge_added_mass_fraction >= 0.0 && surge_added_mass_fraction < 1.0)) {
    issues.add({source, 0, "surge_added_mass_fraction", fmt::format("{}", surge_added_mass_fraction), "must be in [0, 1)"});
  }
  if (frequency_grid_count < 8) {
    issues.add({source, 0, "frequency_grid", std::to_string(frequency_grid_count), "must be >= 8"});
  }
  if (!(min_encounter_fraction > 0.0 && min_encounter_fraction < 1.0)) {
    issues.add({source, 0, "min_encounter_fraction", fmt::format("{}", min_encounter_fraction), "must be in (0, 1)"});
  }
  if (!(water_density > 0.0)) issues.add({source, 0, "rho", fmt::format("{}", water_density), "must be > 0"});
  if (!(gravity > 0.0)) issues.add({source, 0, "g", fmt::format("{}", gravity), "must be > 0"});
  if (!(water_depth > 0.0)) {
    issues.add({source, 0, "water_depth", fmt::format("{}", water_depth), "water depth must be > 0 (infinite for deep water)"});
  }
  issues.throw_if_any();
}

Matrix36 section_motion_map(double x) {
  Matrix36 p = Matrix36::Zero();
  p(0, 1) = 1.0;
  p(0, 5) = x;
  p(1, 2) = 1.0;
  p(1, 4) = -x;
  p(2, 3) = 1.0;
  return p;
}

Matrix36 section_motion_slope() {
  Matrix36 p = Matrix36::Zero();
  p(0, 5) = 1.0;
  p(1, 4) = -1.0;
  return p;
}

double encounter_frequency(double omega, double speed, double heading_deg, double gravity, double depth) {
  return omega - waves::wave_number(omega, depth, gravity) * speed * std::cos(heading_deg * pi / 180.0);
}

MassProperties ShipModel::default_mass_properties(const geometry::Hull& hull, const geometry::LoadingCondition& loading,
                                                  double kg, double water_density) {
  const auto h = geometry::compute_hydrostatics(hull, loading, kg, water_density);
  MassProperties m;
  m.mass = h.displacement;
  m.centre_of_gravity = Vector3(h.lcb, 0.0, kg - loading.draft);
  m.roll_gyradius = 0.35 * h.beam;
  m.pitch_gyradius = 0.25 * hull.length();
  m.yaw_gyradius = 0.25 * hull.length();
  return m;
}

ShipModel::ShipModel(geometry::Hull hull, geometry::LoadingCondition loading, MassProperties mass, StripOptions options)
    : hull_(std::move(hull)), loading_(loading), mass_(mass), options_(options) {
  IssueList issues;
  issues.collect([&] { options_.validate(); });
  issues.collect([&] { mass_.validate(); });
  issues.collect([&] { hull_.check_loading(loading_, hull_.source()); });
  issues.throw_if_any();
  const double draft = loading_.draft;
  if (options_.water_depth < waves::deep_water) {
    const double deepest = hull_.deepest_draught(loading_);
    if (!(options_.water_depth > deepest)) {
      throw InputError({{hull_.source(), 0, "water_depth", fmt::format("{:g}", options_.water_depth),
                         fmt::format("the water depth must exceed the hull's deepest draught {:g} m (its keel)", deepest)}});
    }
  }
  const double kg = mass_.centre_of_gravity.z() + draft;
  hydrostatics_ = geometry::compute_hydrostatics(hull_, loading_, kg, options_.water_density);
  const double rho_g = options_.water_density * options_.gravity;

  std::vector<double> x_all;
  for (const auto& s : hull_.stations()) x_all.push_back(s.x);
  const auto weights = longitudinal_weights(x_all);
  bem2d::SolverOptions solver_options;
  solver_options.panelling.panel_count = options_.panels;
  solver_options.remove_irregular_frequencies = options_.remove_irregular_frequencies;
  solver_options.water_density = options_.water_density;
  solver_options.gravity = options_.gravity;
  solver_options.water_depth = options_.water_depth;
  for (std::size_t i = 0; i < hull_.stations().size(); ++i) {
    const double height = loading_.waterline_height(x_all[i], hull_.length());
    auto section = hull_.immersed_section(i, height, 2e-3 * draft);
    if (!section) continue;
    StripStation station{i, x_all[i] - hull_.midship_x(), height - draft, weights[i], *section, nullptr, 0.0, {}, {}, {}};
    station.full_contour = section->full_contour();
    // G in section coordinates (z = 0 on the local waterline).
    station.roll_particulars = roll::SectionParticulars::from_section(
        *section, {0.0, mass_.centre_of_gravity.z() - station.waterline_z});
    try {
      station.eddy_coefficient = roll::eddy_coefficient(station.roll_particulars).coefficient;
    } catch (const InputError&) {
      // Outside Ikeda's range (bulbous sections, sigma > 1, or no Lewis form): no eddy part.
    }
    // Roll and moments about the ship's x axis (z = 0 at the midship waterline).
    solver_options.reference_point = {0.0, -station.waterline_z};
    station.solver = std::make_shared<const bem2d::SectionSolver>(*section, solver_options);
    station.froude_krylov_area_scale = section->properties().area;
    stations_.push_back(std::move(station));
  }
  if (stations_.size() < 3) {
    throw InputError({{hull_.source(), 0, "stations", std::to_string(stations_.size()),
                       "fewer than 3 stations are immersed; give more stations or check the draft"}});
  }

  // Hydrostatic restoring about O (linear; e.g. WAMIT user manual, section 3.1).
  const auto& h = hydrostatics_;
  const double zb = h.vcb;
  const double zg = mass_.centre_of_gravity.z();
  const double xg = mass_.centre_of_gravity.x();
  const double weight = mass_.mass * options_.gravity;
  const double waterplane_moment = h.waterplane_area * h.lcf;
  const double inertia_longitudinal_o = h.waterplane_inertia_longitudinal + h.waterplane_area * h.lcf * h.lcf;
  restoring_(2, 2) = rho_g * h.waterplane_area;
  restoring_(2, 4) = restoring_(4, 2) = -rho_g * waterplane_moment;
  restoring_(3, 3) = rho_g * (h.waterplane_inertia_transverse + h.volume * zb) - weight * zg;
  restoring_(4, 4) = rho_g * (inertia_longitudinal_o + h.volume * zb) - weight * zg;
  restoring_(3, 5) = -rho_g * h.volume * h.lcb + weight * xg;
  restoring_(4, 5) = 0.0;
  mass_matrix_ = mass_.mass_matrix();

  const double gm = h.km_transverse - kg;
  if (!(gm > 0.0)) {
    IssueList stability;
    stability.add({hull_.source(), 0, "KG", fmt::format("{:g}", kg),
                   fmt::format("GM_T = {:.4g} m <= 0: the ship is not stable upright; lower KG", gm)});
    stability.throw_if_any();
  }
  if (std::abs(mass_.mass - h.displacement) > 0.01 * h.displacement) {
    warnings_.push_back(fmt::format("mass {:.6g} kg differs from the displacement {:.6g} kg by {:.1f} %: the ship is "
                                    "not in vertical equilibrium at this draft",
                                    mass_.mass, h.displacement, 100.0 * (mass_.mass / h.displacement - 1.0)));
  }
  if (std::abs(xg - h.lcb) > 0.005 * hull_.length()) {
    warnings_.push_back(fmt::format("LCG {:.4g} m and LCB {:.4g} m differ by more than 0.5 % of Lpp: the ship is not "
                                    "in trim equilibrium in this loading",
                                    xg, h.lcb));
  }
}

}  // namespace seastrip::strip
