#include "seastrip/geometry/hydrostatics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/core/quadrature.hpp"

namespace seastrip::geometry {
namespace {

double girth(const Section& section) {
  const auto contour = section.full_contour();
  double length = 0.0;
  for (std::size_t i = 1; i < contour.size(); ++i) length += norm(contour[i] - contour[i - 1]);
  return length;
}

std::vector<double> station_positions(const Hull& hull) {
  std::vector<double> x;
  for (const auto& s : hull.stations()) x.push_back(s.x);
  return x;
}

}  // namespace

Hydrostatics compute_hydrostatics(const Hull& hull, const LoadingCondition& loading, double kg, double water_density) {
  hull.check_loading(loading, hull.source());
  const auto& stations = hull.stations();
  const std::size_t n = stations.size();
  const double lpp = hull.length();
  const double x_mid = hull.midship_x();
  const auto weights = longitudinal_weights(station_positions(hull));
  std::vector<double> area(n, 0.0), half_breadth(n, 0.0), centroid(n, 0.0), wetted(n, 0.0);
  Hydrostatics h;
  for (std::size_t i = 0; i < n; ++i) {
    const double wl = loading.waterline_height(stations[i].x, lpp);
    const auto section = hull.immersed_section(i, wl, 1e-6 * loading.draft);
    if (!section) continue;
    const auto p = section->properties();
    area[i] = p.area;
    half_breadth[i] = 0.5 * p.waterline_beam;
    centroid[i] = p.centroid_z + (wl - loading.draft);  // from the midship waterline
    wetted[i] = girth(*section);
    h.beam = std::max(h.beam, p.waterline_beam);
    ++h.immersed_stations;
  }
  double moment_x = 0.0, moment_z = 0.0, waterplane_moment = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = stations[i].x - x_mid;
    h.volume += weights[i] * area[i];
    moment_x += weights[i] * area[i] * x;
    moment_z += weights[i] * area[i] * centroid[i];
    h.waterplane_area += weights[i] * 2.0 * half_breadth[i];
    waterplane_moment += weights[i] * 2.0 * half_breadth[i] * x;
    h.waterplane_inertia_transverse += weights[i] * (2.0 / 3.0) * std::pow(half_breadth[i], 3);
    h.wetted_surface += weights[i] * wetted[i];
  }
  if (!(h.volume > 0.0)) {
    throw InputError({{hull.source(), 0, "draft", fmt::format("{:g}", loading.draft), "the hull displaces no volume at this draft"}});
  }
  h.lcb = moment_x / h.volume;
  h.vcb = moment_z / h.volume;
  h.lcf = waterplane_moment / h.waterplane_area;
  for (std::size_t i = 0; i < n; ++i) {
    const double arm = stations[i].x - x_mid - h.lcf;
    h.waterplane_inertia_longitudinal += weights[i] * 2.0 * half_breadth[i] * arm * arm;
  }
  h.displacement = water_density * h.volume;
  h.draft = loading.draft;
  h.length = lpp;
  h.kb = h.vcb + loading.draft;
  h.bm_transverse = h.waterplane_inertia_transverse / h.volume;
  h.bm_longitudinal = h.waterplane_inertia_longitudinal / h.volume;
  h.km_transverse = h.kb + h.bm_transverse;
  h.km_longitudinal = h.kb + h.bm_longitudinal;
  h.kg = kg;
  h.gm_transverse = h.km_transverse - kg;
  h.gm_longitudinal = h.km_longitudinal - kg;
  // Midship area: linear interpolation between the stations either side of Lpp/2.
  for (std::size_t i = 1; i < n; ++i) {
    if (stations[i].x >= x_mid) {
      const double t = (x_mid - stations[i - 1].x) / (stations[i].x - stations[i - 1].x);
      h.midship_area = area[i - 1] + t * (area[i] - area[i - 1]);
      break;
    }
  }
  h.block_coefficient = h.volume / (lpp * h.beam * loading.draft);
  h.midship_coefficient = h.midship_area / (h.beam * loading.draft);
  h.waterplane_coefficient = h.waterplane_area / (lpp * h.beam);
  h.prismatic_coefficient = h.block_coefficient / h.midship_coefficient;
  return h;
}

std::string format_hydrostatics(const Hydrostatics& h) {
  std::string out;
  const auto row = [&](const char* name, double value, const char* unit) {
    out += fmt::format("  {:<34} {:>14.6g} {}\n", name, value, unit);
  };
  row("length between perpendiculars Lpp", h.length, "m");
  row("waterline beam B", h.beam, "m");
  row("draft at midship T", h.draft, "m");
  row("volume", h.volume, "m^3");
  row("displacement", h.displacement, "kg");
  row("LCB (from midship, + forward)", h.lcb, "m");
  row("KB", h.kb, "m");
  row("waterplane area", h.waterplane_area, "m^2");
  row("LCF (from midship, + forward)", h.lcf, "m");
  row("BM_T", h.bm_transverse, "m");
  row("BM_L", h.bm_longitudinal, "m");
  row("KM_T", h.km_transverse, "m");
  row("KG", h.kg, "m");
  row("GM_T", h.gm_transverse, "m");
  row("GM_L", h.gm_longitudinal, "m");
  row("block coefficient Cb", h.block_coefficient, "");
  row("midship coefficient Cm", h.midship_coefficient, "");
  row("waterplane coefficient Cwp", h.waterplane_coefficient, "");
  row("prismatic coefficient Cp", h.prismatic_coefficient, "");
  row("wetted surface (strip girths)", h.wetted_surface, "m^2");
  return out;
}

namespace {

struct InclinedState {
  double volume = 0.0;
  std::array<double, 3> centre{};  // centre of buoyancy, body frame relative to (x_mid, 0, T)
  bool deck_immersed = false;
};

// Immersed volume and centre of the hull rolled by phi, then pitched by theta, and lowered so
// that the midship waterline point is at earth height `heave` (Z = 0 is the free surface).
InclinedState inclined_state(const Hull& hull, const std::vector<std::vector<Point2>>& contours,
                             const std::vector<double>& weights, double draft, double phi, double theta,
                             double heave) {
  const double a = std::cos(theta) * std::sin(phi);
  const double b = std::cos(theta) * std::cos(phi);
  InclinedState state;
  double mx = 0.0, my = 0.0, mz = 0.0;
  const auto& stations = hull.stations();
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double rx = stations[i].x - hull.midship_x();
    const double c = -std::sin(theta) * rx - b * draft + heave;
    const auto m = clipped_polygon_moments(contours[i], a, b, c);
    state.volume += weights[i] * m.area;
    mx += weights[i] * m.area * rx;
    my += weights[i] * m.first_moment_y;
    mz += weights[i] * (m.first_moment_z - draft * m.area);
    const Point2 deck_port = contours[i].back();
    const Point2 deck_starboard = contours[i].front();
    if (a * deck_port.y + b * deck_port.z + c < 0.0 || a * deck_starboard.y + b * deck_starboard.z + c < 0.0) {
      state.deck_immersed = true;
    }
  }
  if (state.volume > 0.0) state.centre = {mx / state.volume, my / state.volume, mz / state.volume};
  return state;
}

}  // namespace

std::vector<RightingArm> righting_arm_curve(const Hull& hull, const LoadingCondition& loading, double kg, double lcg,
                                            const std::vector<double>& heel_deg) {
  const Hydrostatics upright = compute_hydrostatics(hull, loading, kg);
  std::vector<std::vector<Point2>> contours;
  for (std::size_t i = 0; i < hull.stations().size(); ++i) contours.push_back(hull.closed_contour(i));
  const auto weights = longitudinal_weights(station_positions(hull));
  const double draft = loading.draft;
  // The loading's trim is the starting attitude: the trimmed waterline in body coordinates.
  const double trim_angle = std::atan2(loading.trim, hull.length());  // stern down = bow up = theta < 0
  const std::array<double, 3> g_body{lcg, 0.0, kg - draft};
  std::vector<RightingArm> curve;
  double heave = 0.0;
  double theta = -trim_angle;
  for (double heel : heel_deg) {
    const double phi = heel * pi / 180.0;
    const auto residual = [&](double h, double t, InclinedState* out = nullptr) {
      const InclinedState s = inclined_state(hull, contours, weights, draft, phi, t, h);
      if (out != nullptr) *out = s;
      const auto& r = s.centre;
      const double xb = std::cos(t) * r[0] + std::sin(t) * (std::sin(phi) * r[1] + std::cos(phi) * r[2]);
      const double xg = std::cos(t) * g_body[0] + std::sin(t) * (std::sin(phi) * g_body[1] + std::cos(phi) * g_body[2]);
      return std::array<double, 2>{s.volume / upright.volume - 1.0, (xb - xg) / hull.length()};
    };
    InclinedState state;
    bool converged = false;
    for (int iteration = 0; iteration < 50; ++iteration) {
      const auto r0 = residual(heave, theta, &state);
      if (std::abs(r0[0]) < 1e-10 && std::abs(r0[1]) < 1e-10) {
        converged = true;
        break;
      }
      const double dh = 1e-5 * draft;
      const double dt = 1e-6;
      const auto rh = residual(heave + dh, theta);
      const auto rt = residual(heave, theta + dt);
      const double j11 = (rh[0] - r0[0]) / dh, j21 = (rh[1] - r0[1]) / dh;
      const double j12 = (rt[0] - r0[0]) / dt, j22 = (rt[1] - r0[1]) / dt;
      const double det = j11 * j22 - j12 * j21;
      if (!(std::abs(det) > 0.0) || !std::isfinite(det)) break;
      double step_h = (r0[0] * j22 - r0[1] * j12) / det;
      double step_t = (j11 * r0[1] - j21 * r0[0]) / det;
      // Limit the step so that a bad Jacobian cannot throw the hull out of the water.
      const double scale = std::max({1.0, std::abs(step_h) / (0.2 * draft), std::abs(step_t) / 0.05});
      heave -= step_h / scale;
      theta -= step_t / scale;
    }
    const auto final_residual = residual(heave, theta, &state);
    if (!converged && !(std::abs(final_residual[0]) < 1e-6 && std::abs(final_residual[1]) < 1e-6)) {
      throw NumericalError(fmt::format(
          "GZ curve: no equilibrium of sinkage and trim found at heel {:g} deg (volume error {:.2e}); the hull "
          "may be submerged or out of the water at this angle - check the deck offsets and the draft",
          heel, final_residual[0]));
    }
    const auto& r = state.centre;
    const double yb = std::cos(phi) * r[1] - std::sin(phi) * r[2];
    const double yg = std::cos(phi) * g_body[1] - std::sin(phi) * g_body[2];
    RightingArm arm;
    arm.heel_deg = heel;
    arm.gz = yg - yb;
    arm.sinkage = -heave;
    arm.trim_deg = theta * 180.0 / pi;
    arm.displacement_error = final_residual[0];
    arm.deck_immersed = state.deck_immersed;
    curve.push_back(arm);
  }
  return curve;
}

}  // namespace seastrip::geometry
