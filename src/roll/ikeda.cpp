#include "seastrip/roll/ikeda.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::roll {
namespace {

double square(double x) { return x * x; }

// Lewis mapping radius r(psi) / M (Ikeda 1978; numerics brief 3.1).
double lewis_radius_over_scale(double a1, double a3, double psi) {
  return std::hypot((1.0 + a1) * std::sin(psi) - a3 * std::sin(3.0 * psi),
                    (1.0 - a1) * std::cos(psi) + a3 * std::cos(3.0 * psi));
}

}  // namespace

double estimated_bilge_radius(double beam, double draft, double area_coefficient) {
  const double h0 = beam / (2.0 * draft);
  // Two quarter-circle bilges of radius R remove (4 - pi) R^2 / 2 of the B d rectangle.
  const double radius = 2.0 * draft * std::sqrt(std::max(0.0, h0 * (area_coefficient - 1.0) / (pi - 4.0)));
  return h0 >= 1.0 ? std::min(radius, draft) : std::min(radius, 0.5 * beam);
}

SectionParticulars SectionParticulars::from_section(const geometry::Section& section, Point2 roll_axis,
                                                    std::optional<double> bilge_radius) {
  const auto properties = section.properties();
  SectionParticulars particulars;
  particulars.beam = properties.waterline_beam;
  particulars.draft = properties.draft;
  particulars.area_coefficient = properties.area_coefficient;
  particulars.bilge_radius = bilge_radius;
  particulars.roll_axis_below_waterline = -roll_axis.z;
  // Girth and mean distance from the axis along the wetted contour (3-point Gauss per segment:
  // |P - O| is smooth on each straight segment unless the axis lies on it).
  const std::vector<Point2> contour = section.full_contour();
  constexpr std::array<double, 3> nodes{0.1127016653792583, 0.5, 0.8872983346207417};
  constexpr std::array<double, 3> weights{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  double girth = 0.0;
  double radius_integral = 0.0;
  for (std::size_t i = 0; i + 1 < contour.size(); ++i) {
    const Point2 a = contour[i];
    const Point2 b = contour[i + 1];
    const double length = std::hypot(b.y - a.y, b.z - a.z);
    girth += length;
    for (std::size_t q = 0; q < nodes.size(); ++q) {
      const double y = a.y + nodes[q] * (b.y - a.y);
      const double z = a.z + nodes[q] * (b.z - a.z);
      radius_integral += weights[q] * length * std::hypot(y - roll_axis.y, z - roll_axis.z);
    }
  }
  particulars.wetted_girth = girth;
  particulars.mean_roll_radius = girth > 0.0 ? radius_integral / girth : 0.0;
  return particulars;
}

void SectionParticulars::validate(const std::string& source) const {
  IssueList issues;
  auto positive = [&](const char* field, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      issues.add({source, 0, field, fmt::format("{}", value), "must be a finite number > 0"});
    }
  };
  positive("beam", beam);
  positive("draft", draft);
  positive("wetted_girth", wetted_girth);
  positive("mean_roll_radius", mean_roll_radius);
  if (!(area_coefficient > 0.0 && area_coefficient <= 1.0)) {
    issues.add({source, 0, "area_coefficient", fmt::format("{}", area_coefficient), "must be in (0, 1]"});
  }
  if (!std::isfinite(roll_axis_below_waterline)) {
    issues.add({source, 0, "roll_axis_below_waterline", fmt::format("{}", roll_axis_below_waterline),
                "must be finite"});
  } else if (!(roll_axis_below_waterline < draft)) {
    issues.add({source, 0, "roll_axis_below_waterline", fmt::format("{}", roll_axis_below_waterline),
                "the roll axis must lie above the keel (OG < d); Ikeda's eddy formula divides by 1 - OG/d"});
  }
  if (bilge_radius && (!(*bilge_radius >= 0.0) || *bilge_radius > std::min(draft, 0.5 * beam))) {
    issues.add({source, 0, "bilge_radius", fmt::format("{}", *bilge_radius),
                fmt::format("must be in [0, min(d, B/2)] = [0, {:g}] m", std::min(draft, 0.5 * beam))});
  }
  issues.throw_if_any();
}

double SectionParticulars::effective_bilge_radius() const {
  return bilge_radius ? *bilge_radius : estimated_bilge_radius(beam, draft, area_coefficient);
}

double friction_damping(const SectionParticulars& section, double roll_amplitude, double omega,
                        double water_density, double kinematic_viscosity) {
  // Kato (1958) via Ikeda, Himeno & Tanaka (1978), eq. for B_F0; S_f per unit length = girth.
  const double r = section.mean_roll_radius;
  const double turbulent_correction =
      1.0 + 0.00814 * std::pow(r * r * roll_amplitude * roll_amplitude * omega / kinematic_viscosity, 0.386);
  return 0.787 * water_density * section.wetted_girth * r * r * std::sqrt(omega * kinematic_viscosity) *
         turbulent_correction;
}

double pressure_coefficient(double velocity_ratio) {
  // Ikeda (1978) fitted curve of C_P against gamma = V_max / V_mean.
  return 0.5 * (0.87 * std::exp(-velocity_ratio) - 4.0 * std::exp(-0.187 * velocity_ratio) + 3.0);
}

EddyCoefficient eddy_coefficient(const SectionParticulars& section) {
  EddyCoefficient result;
  const double d = section.draft;
  const double sigma = section.area_coefficient;
  const double h0 = section.beam / (2.0 * d);
  const double og = section.roll_axis_below_waterline / d;  // OG/d
  double a1 = 0.0;
  double a3 = 0.0;
  // Ikeda fitted the formula to sections with sigma <= 1; a bulbous section (area above B d)
  // gives nonsense (C_R ~ 1e7 at the S-175's bulb), so it is refused.
  if (!(sigma > 0.0 && sigma <= 1.0 + 1e-9)) {
    throw InputError({{"Ikeda eddy damping", 0, "area_coefficient", fmt::format("{:g}", sigma),
                       "Ikeda's eddy formula holds for area coefficients <= 1 (not for bulbous sections)"}});
  }
  // The algebraic Lewis coefficients are used even where the form is re-entrant (sigma -> 1):
  // Ikeda's formula only needs the velocity ratio of the mapped cylinder.
  if (!geometry::lewis_coefficients_from_ratios(h0, sigma, a1, a3)) {
    throw InputError({{"Ikeda eddy damping", 0, "area_coefficient", fmt::format("{:g}", sigma),
                       fmt::format("no Lewis coefficients exist for H0 = {:g} with this area coefficient", h0)}});
  }
  result.lewis_a1 = a1;
  result.lewis_a3 = a3;
  const double scale = section.beam / (2.0 * (1.0 + a1 + a3));
  result.lewis_scale = scale;

  // psi of the maximum radius: the keel (psi1 = 0) or the bilge (psi2) when it exists.
  double psi = 0.0;
  double r_max = scale * lewis_radius_over_scale(a1, a3, 0.0);
  if (a3 != 0.0) {
    const double c = a1 * (1.0 + a3) / (4.0 * a3);
    if (std::abs(c) <= 1.0) {
      const double psi2 = 0.5 * std::acos(c);
      const double r2 = scale * lewis_radius_over_scale(a1, a3, psi2);
      if (r2 > r_max) {
        psi = psi2;
        r_max = r2;
      }
    }
  }
  result.bilge_angle = psi;
  result.max_radius = r_max;

  const double big_a = -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
                       ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * std::cos(psi);
  const double big_b = -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
                       ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(psi);
  const double big_h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                       6.0 * a3 * std::cos(4.0 * psi);
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * square(1.0 - sigma));
  const double h0_axis = h0 / (1.0 - og);                // H0'
  const double sigma_axis = (sigma - og) / (1.0 - og);  // sigma'
  const double gamma = std::sqrt(pi) * f3 * (r_max + 2.0 * scale * std::hypot(big_a, big_b) / big_h) /
                       (2.0 * d * (1.0 - og) * std::sqrt(h0_axis * sigma_axis));
  result.velocity_ratio = gamma;
  result.pressure_coefficient = pressure_coefficient(gamma);

  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));
  const double f2 = 0.5 * (1.0 - std::cos(pi * sigma)) -
                    1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * square(std::sin(pi * sigma));
  const double radius = section.effective_bilge_radius();
  result.bilge_radius = radius;
  const double f1r = f1 * radius / d;
  const double coefficient = square(r_max / d) * result.pressure_coefficient *
                             ((1.0 - f1r) * (1.0 - og - f1r) + f2 * square(h0 - f1r));
  // Negative values (C_P < 0 for gamma < 1, or f2 < 0 for V-sections about a low axis) mean
  // "no eddy damping predicted", never negative damping; callers warn when it happens.
  result.formula_coefficient = coefficient;
  result.coefficient = std::max(0.0, coefficient);
  return result;
}

double eddy_damping_with_coefficient(double eddy_coefficient, double draft, double roll_amplitude, double omega, double water_density) {
  const double d = draft;
  return 4.0 / (3.0 * pi) * water_density * d * d * d * d * omega * roll_amplitude * eddy_coefficient;
}

double eddy_damping(const SectionParticulars& section, double roll_amplitude, double omega, double water_density) {
  return eddy_damping_with_coefficient(eddy_coefficient(section).coefficient, section.draft, roll_amplitude, omega, water_density);
}

BilgeKeelDamping bilge_keel_damping(const SectionParticulars& section, const BilgeKeels& keels,
                                    double roll_amplitude, double omega, double water_density) {
  BilgeKeelDamping result;
  if (keels.breadth <= 0.0 || keels.length_fraction <= 0.0 || roll_amplitude <= 0.0) return result;
  const double d = section.draft;
  const double sigma = section.area_coefficient;
  const double h0 = section.beam / (2.0 * d);
  const double radius = section.effective_bilge_radius();
  const double m1 = radius / d;
  const double m2 = section.roll_axis_below_waterline / d;
  const double b = keels.breadth;
  const double phi = roll_amplitude;
  const double f = 1.0 + 0.3 * std::exp(-160.0 * (1.0 - sigma));
  const double r_b = d * std::hypot(h0 - 0.293 * m1, 1.0 - m2 - 0.293 * m1);

  // Normal force on the keels (Ikeda, Himeno & Tanaka 1978).
  const double drag_coefficient = 22.5 * b / (pi * r_b * phi * f) + 2.4;
  result.normal_force = 8.0 / (3.0 * pi) * water_density * r_b * r_b * r_b * omega * phi * keels.length_fraction *
                        b * f * f * drag_coefficient;

  // Pressure on the hull created by the keels' vortices.
  const double cp_plus = 1.2;
  const double cp_minus = -22.5 * b / (pi * r_b * phi * f) - 1.2;
  const double s0 = 0.3 * pi * f * r_b * phi + 1.95 * b;
  const double m3 = 1.0 - m1 - m2;
  const double m4 = h0 - m1;
  const double denominator = (h0 - 0.215 * m1) * (1.0 - 0.215 * m1);
  const double m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / denominator;
  const double m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / denominator;
  double m7 = 0.0;
  double m8 = 0.0;
  if (s0 > 0.25 * pi * radius) {
    m7 = s0 / d - 0.25 * pi * m1;
    m8 = m7 + 0.414 * m1;
  } else {
    m8 = radius > 0.0 ? 1.414 * m1 * (1.0 - std::cos(s0 / radius)) : 0.0;
  }
  const double big_a = (m3 + m4) * m8 - m7 * m7;
  const double big_b = m4 * m4 * m4 / (3.0 * (h0 - 0.215 * m1)) +
                       square(1.0 - m1) * (2.0 * m3 - m2) / (6.0 * (1.0 - 0.215 * m1)) + m1 * (m3 * m5 + m4 * m6);
  result.hull_pressure = 4.0 / (3.0 * pi) * water_density * r_b * r_b * omega * phi * d * d * f * f *
                         keels.length_fraction * (-big_a * cp_minus + big_b * cp_plus);
  return result;
}

double equivalent_linear_damping(double linear, double quadratic, double omega, double roll_amplitude) {
  return linear + 8.0 / (3.0 * pi) * omega * roll_amplitude * quadratic;
}

void RollDampingModel::validate(const std::string& source) const {
  IssueList issues;
  if (bilge_radius && !(*bilge_radius >= 0.0)) {
    issues.add({source, 0, "bilge_radius", fmt::format("{}", *bilge_radius), "must be >= 0 m"});
  }
  if (!(bilge_keels.breadth >= 0.0) || !std::isfinite(bilge_keels.breadth)) {
    issues.add({source, 0, "bilge_keel_breadth", fmt::format("{}", bilge_keels.breadth), "must be >= 0 m"});
  }
  if (!(bilge_keels.length_fraction >= 0.0 && bilge_keels.length_fraction <= 1.0)) {
    issues.add({source, 0, "bilge_keel_length_fraction", fmt::format("{}", bilge_keels.length_fraction),
                "must be in [0, 1] (keel length per metre of section)"});
  }
  if (!(kinematic_viscosity > 0.0) || !std::isfinite(kinematic_viscosity)) {
    issues.add({source, 0, "kinematic_viscosity", fmt::format("{}", kinematic_viscosity), "must be > 0 m^2/s"});
  }
  if (!(linear >= 0.0) || !std::isfinite(linear)) {
    issues.add({source, 0, "linear", fmt::format("{}", linear), "must be >= 0 (damping cannot add energy)"});
  }
  if (!(quadratic >= 0.0) || !std::isfinite(quadratic)) {
    issues.add({source, 0, "quadratic", fmt::format("{}", quadratic), "must be >= 0 (damping cannot add energy)"});
  }
  issues.throw_if_any();
}

RollDampingComponents RollDampingModel::evaluate(const SectionParticulars& section, double roll_amplitude,
                                                 double omega, double water_density) const {
  RollDampingComponents components;
  switch (kind) {
    case Kind::none:
      break;
    case Kind::linear_quadratic:
      components.user = equivalent_linear_damping(linear, quadratic, omega, roll_amplitude);
      break;
    case Kind::ikeda: {
      SectionParticulars with_radius = section;
      if (bilge_radius) with_radius.bilge_radius = bilge_radius;
      if (friction) {
        components.friction = friction_damping(with_radius, roll_amplitude, omega, water_density, kinematic_viscosity);
      }
      if (eddy) components.eddy = eddy_damping(with_radius, roll_amplitude, omega, water_density);
      const auto keels = bilge_keel_damping(with_radius, bilge_keels, roll_amplitude, omega, water_density);
      components.bilge_keel_normal = keels.normal_force;
      components.bilge_keel_hull_pressure = keels.hull_pressure;
      break;
    }
  }
  return components;
}

}  // namespace seastrip::roll
