// A downstream program on the installed library: a section's coefficients and a ship's RAOs
// through the scenario API, each checked against a limit of the physics, so that the program
// fails (exit 1) if the installed library computes nonsense, not only if it fails to link.
#include <seastrip/core/version.hpp>
#include <seastrip/geometry/hull.hpp>
#include <seastrip/scenario/section.hpp>
#include <seastrip/scenario/ship.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

bool within(const char* what, double value, double expected, double tolerance) {
  const bool ok = std::abs(value / expected - 1.0) <= tolerance;
  std::printf("%-58s %12.6g (expected %.6g within %.1f %%) %s\n", what, value, expected, 100.0 * tolerance, ok ? "ok" : "FAILED");
  return ok;
}

// A semicircle of radius 1 m: A33(inf) = rho pi R^2 / 2 (the double body's half), and in long
// waves |F3| -> rho g B (the hydrostatic force of the wave).
bool section_coefficients() {
  seastrip::scenario::SectionScenario s;
  for (int i = 0; i <= 90; ++i) {
    const double angle = std::numbers::pi / 2.0 * i / 90.0;  // waterline -> keel on the centreline
    s.section.points.push_back({std::cos(angle), -std::sin(angle)});
  }
  s.section.source = "semicircle R = 1 m";
  s.section.symmetric_half = true;
  s.omegas = {0.05};
  const auto result = seastrip::scenario::hydrodynamics(s);
  const double rho = s.environment.water_density, g = s.environment.gravity;
  bool ok = within("semicircle A33(inf) [kg/m] against rho pi R^2 / 2", result.infinite_frequency_added_mass(1, 1),
                   rho * std::numbers::pi / 2.0, 0.01);
  ok &= within("semicircle |F3| at omega 0.05 rad/s [N/m] against rho g B", std::abs(result.results[0].excitation[0].total(1)),
               rho * g * 2.0, 0.02);
  return ok;
}

// Wigley III in head waves 5 ship lengths long: the ship follows the wave, heave RAO -> 1 and
// pitch per wave slope -> 1.
bool ship_raos() {
  seastrip::scenario::ShipScenario s;
  s.hull.offsets = seastrip::geometry::Hull::wigley_model("III", 21).input();
  s.loading.draft = 0.1875;
  s.loading.kg = 0.12;
  s.loading.pitch_gyradius = 0.75;
  s.environment.water_density = 1000.0;
  s.conditions.headings_deg = {180.0};
  s.conditions.wave_length_ratios = {5.0};
  const auto result = seastrip::scenario::raos(s);
  const auto& r = result.results.front();
  bool ok = within("Wigley III heave RAO, lambda/L = 5, head seas", std::abs(r.motions_at_g(2)), 1.0, 0.05);
  ok &= within("Wigley III pitch per wave slope, lambda/L = 5, head seas", std::abs(r.motions_at_g(4)) / r.wave_number, 1.0, 0.05);
  return ok;
}

}  // namespace

int main() {
  std::printf("%s\n", seastrip::version_string().c_str());
  const bool ok = section_coefficients() & ship_raos();
  return ok ? 0 : 1;
}
