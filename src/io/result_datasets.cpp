// The labelled layout of every result (io/dataset.hpp): Capytaine's names, dims and complex
// convention, plus seastrip's own variables. Complex values are converted here, at the I/O
// boundary, from seastrip's exp(+i omega t) to Capytaine's exp(-i omega t) (the conjugate).
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <limits>

#include "seastrip/bem2d/drift.hpp"
#include "seastrip/core/version.hpp"
#include "seastrip/io/dataset.hpp"

namespace seastrip::io {
namespace {

using Complex = std::complex<double>;

const std::vector<std::string> ship_dofs{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
const std::vector<std::string> section_dofs{"Sway", "Heave", "Roll"};
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Attributes described(const std::string& units, const std::string& long_name) {
  Attributes a;
  if (!units.empty()) a.emplace_back("units", units);
  a.emplace_back("long_name", long_name);
  return a;
}

Coordinate numbers(std::string name, std::vector<double> values, const std::string& units, const std::string& long_name) {
  return {std::move(name), std::move(values), {}, described(units, long_name)};
}

Coordinate labels(std::string name, std::vector<std::string> values, const std::string& long_name) {
  return {std::move(name), {}, std::move(values), described("", long_name)};
}

Variable real(std::string name, std::vector<std::string> dims, std::vector<double> values, const std::string& units,
              const std::string& long_name) {
  return {std::move(name), std::move(dims), std::move(values), {}, described(units, long_name), false};
}

// Complex values given in seastrip's convention, stored in Capytaine's (conjugated).
Variable complex(std::string name, std::vector<std::string> dims, const std::vector<Complex>& values, const std::string& units,
                 const std::string& long_name) {
  Variable v{std::move(name), std::move(dims), {}, {}, described(units, long_name), false};
  for (const auto& z : values) {
    v.real.push_back(z.real());
    v.imaginary.push_back(-z.imag());
  }
  return v;
}

Variable scalar(std::string name, double value, const std::string& units, const std::string& long_name) {
  return {std::move(name), {}, {value}, {}, described(units, long_name), true};
}

// Global attributes of every dataset: what it is, the provenance, the conventions.
Attributes global(const std::string& title, const std::string& made_of) {
  return {{"title", title},
          {"Conventions", std::string("CF-1.8")},
          {"source", version_string()},
          {"history", version_string() + ": " + made_of},
          {"time_convention", std::string("exp(-i omega t): complex amplitudes X with x(t) = Re(X exp(-i omega t)), the "
                                          "complex conjugates of seastrip's exp(+i omega t) values (CSV, C++); as Capytaine")},
          {"axes", std::string("x forward, y to port, z up; origin on the still waterline (ship: at midship on the "
                               "centreline); rotations right-handed (roll starboard down, pitch bow down, yaw bow to port)")},
          {"wave_convention", std::string("incident elevation Re(A exp(i k (x cos b + y sin b) - i omega t)), crest at the "
                                          "origin at t = 0, b = wave_direction the direction the waves travel towards "
                                          "(pi = head seas)")}};
}

// [radiating_dof j][influenced_dof k] from seastrip's matrix (force k, motion j).
template <class Matrix>
void append_transposed(std::vector<double>& out, const Matrix& m, int n) {
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < n; ++k) out.push_back(m(k, j));
  }
}

// [influenced][radiating] = M(force, motion).
void append_row_major(std::vector<double>& out, const strip::Matrix6& m) {
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) out.push_back(m(k, j));
  }
}

void add_environment(Dataset& d, double rho, double g, double depth) {
  d.variables.push_back(scalar("rho", rho, "kg/m^3", "water density"));
  d.variables.push_back(scalar("g", g, "m/s^2", "gravitational acceleration"));
  d.variables.push_back(scalar("water_depth", depth, "m", "water depth over a flat bottom (infinite: deep water)"));
}

}  // namespace

namespace {

// Beam seas: the fixed section's far-field waves and mean drift force, as the hydro2d CSV's
// reflection, transmission, drift_far_field, drift_near_field and drift_near_field_z columns.
void add_fixed_section_drift(Dataset& d, const scenario::SectionHydrodynamicsResult& run) {
  std::vector<double> reflection, transmission, far_field, near_field, near_field_z;
  for (const auto& r : run.results) {
    const auto waves = bem2d::fixed_section_waves(r, 0);
    reflection.push_back(std::abs(waves.reflected));
    transmission.push_back(std::abs(waves.transmitted));
    far_field.push_back(waves.direction * bem2d::far_field_drift_force(waves, run.water_density, run.gravity));
    near_field.push_back(r.excitation.front().mean_drift_fixed(0));
    near_field_z.push_back(r.excitation.front().mean_drift_fixed(1));
  }
  const std::string per = " of the fixed section, per unit length and squared wave amplitude (bem2d/drift.hpp)";
  d.variables.push_back(real("reflection_coefficient", {"omega"}, reflection, "1", "|R|, reflected wave amplitude of the fixed section"));
  d.variables.push_back(real("transmission_coefficient", {"omega"}, transmission, "1", "|T|, transmitted wave amplitude (incident included)"));
  d.variables.push_back(real("drift_force_far_field", {"omega"}, far_field, "N/m3", "mean sway drift force by Maruo's far field" + per));
  d.variables.push_back(real("drift_force_near_field", {"omega"}, near_field, "N/m3", "mean sway drift force by pressure integration" + per));
  d.variables.push_back(real("drift_force_near_field_z", {"omega"}, near_field_z, "N/m3", "mean heave force by pressure integration" + per));
}

}  // namespace

Dataset hydrodynamics_dataset(const scenario::SectionHydrodynamicsResult& run) {
  Dataset d;
  d.attributes = global("seastrip hydro2d: 2D section hydrodynamics (Frank close-fit), per unit length",
                        "hydro2d of " + run.section_source);
  d.attributes.emplace_back("section", run.section_source);
  d.attributes.emplace_back("reference_point_yz", std::vector<double>{run.reference_point.y, run.reference_point.z});
  d.attributes.emplace_back("dofs", std::string("Sway, Heave of the reference point, Roll about it; per metre of section"));
  d.attributes.emplace_back("hull_panels", static_cast<double>(run.hull_panels));
  d.attributes.emplace_back("lid_panels", static_cast<double>(run.lid_panels));
  d.attributes.emplace_back("irregular_frequency_lid", std::string(run.lid_panels > 0 ? "on" : "off"));
  if (!run.irregular_frequencies.empty()) d.attributes.emplace_back("estimated_irregular_frequencies", run.irregular_frequencies);
  std::vector<double> omegas;
  for (const auto& r : run.results) omegas.push_back(r.omega);
  d.coordinates = {numbers("omega", omegas, "rad/s", "wave frequency"),
                   numbers("wave_direction", {run.heading_deg * pi / 180.0}, "rad", "direction the waves travel towards"),
                   labels("radiating_dof", section_dofs, "mode of the motion"),
                   labels("influenced_dof", section_dofs, "mode of the force")};
  std::vector<double> a, b, k;
  std::vector<Complex> total, fk, diffraction, haskind, port, starboard;
  for (const auto& r : run.results) {
    append_transposed(a, r.added_mass, 3);
    append_transposed(b, r.damping, 3);
    k.push_back(r.propagating_wave_number);
    const auto& e = r.excitation.front();
    for (int m = 0; m < 3; ++m) {
      total.push_back(e.total(m));
      fk.push_back(e.froude_krylov(m));
      diffraction.push_back(e.diffraction(m));
      haskind.push_back(e.total_haskind(m));
      port.push_back(r.far_field_port(m));
      starboard.push_back(r.far_field_starboard(m));
    }
  }
  std::vector<double> a_inf;
  append_transposed(a_inf, run.infinite_frequency_added_mass, 3);
  const std::vector<std::string> matrix{"omega", "radiating_dof", "influenced_dof"};
  const std::vector<std::string> force{"omega", "wave_direction", "influenced_dof"};
  const std::string per_length = "per metre of section: kg/m (translations), kg m/m (coupling), kg m^2/m (roll)";
  d.variables = {real("added_mass", matrix, a, "", "added mass a[radiating, influenced], " + per_length),
                 real("radiation_damping", matrix, b, "", "radiation damping, " + per_length + " per s"),
                 real("infinite_frequency_added_mass", {"radiating_dof", "influenced_dof"}, a_inf, "", "added mass at infinite frequency"),
                 complex("excitation_force", force, total, "", "exciting force per unit wave amplitude: N/m per m (Sway, Heave), N m/m per m (Roll)"),
                 complex("Froude_Krylov_force", force, fk, "", "Froude-Krylov part of the exciting force"),
                 complex("diffraction_force", force, diffraction, "", "diffraction part of the exciting force (direct)"),
                 complex("excitation_force_haskind", force, haskind, "", "exciting force with the diffraction by the Haskind relation"),
                 complex("far_field_amplitude_port", {"omega", "radiating_dof"}, port, "", "radiated wave amplitude at y -> +inf per unit motion amplitude"),
                 complex("far_field_amplitude_starboard", {"omega", "radiating_dof"}, starboard, "", "radiated wave amplitude at y -> -inf per unit motion amplitude"),
                 real("wavenumber", {"omega"}, k, "rad/m", "wave number k of the waves: omega^2 = g k tanh(k h), omega^2 / g in deep water")};
  if (bem2d::is_beam_sea_heading(run.heading_deg)) add_fixed_section_drift(d, run);
  if (!run.elevation_points_y.empty()) {
    d.coordinates.push_back(numbers("elevation_point", run.elevation_points_y, "m", "y of the free-surface point"));
    std::vector<Complex> radiated, diffracted;
    for (const auto& r : run.results) {
      for (std::size_t q = 0; q < run.elevation_points_y.size(); ++q) {
        for (int m = 0; m < 3; ++m) radiated.push_back(r.radiated_elevation(static_cast<Eigen::Index>(q), m));
        diffracted.push_back(r.excitation.front().diffracted_elevation[q]);
      }
    }
    d.variables.push_back(complex("radiated_elevation", {"omega", "elevation_point", "radiating_dof"}, radiated, "",
                                  "radiated wave elevation per unit motion amplitude (m/m, m/rad)"));
    d.variables.push_back(complex("diffracted_elevation", {"omega", "elevation_point"}, diffracted, "1",
                                  "diffracted wave elevation per unit incident amplitude"));
  }
  add_environment(d, run.water_density, run.gravity, run.water_depth);
  return d;
}

Dataset section_motions_dataset(const scenario::SectionMotionsResult& run) {
  Dataset d;
  d.attributes = global("seastrip motions2d: sway, heave and roll of a 2D section in regular waves",
                        "motions2d of " + run.case_source);
  d.attributes.emplace_back("case", run.case_source);
  d.attributes.emplace_back("section", run.section_source);
  d.attributes.emplace_back("roll_damping_model", std::string(to_string(run.roll_damping_model)));
  d.attributes.emplace_back("wave_direction_deg", run.heading_deg);
  d.attributes.emplace_back("mass_per_length", run.body.mass);
  d.attributes.emplace_back("z_g", run.body.centre_of_gravity.z);
  d.attributes.emplace_back("roll_inertia_about_g_per_length", run.body.roll_inertia_about_g);
  d.attributes.emplace_back("metacentric_height", run.metacentric_height);
  d.attributes.emplace_back("heave_natural_frequency", run.natural.heave);
  d.attributes.emplace_back("roll_natural_frequency", run.natural.roll);
  d.coordinates = {numbers("wave_amplitude", run.wave_amplitudes, "m", "incident wave amplitude"),
                   numbers("omega", run.omegas, "rad/s", "wave frequency"),
                   labels("radiating_dof", section_dofs, "Sway, Heave of G, Roll about G")};
  std::vector<Complex> rao;
  std::vector<double> k, amplitude, wave, friction, eddy, keels, user, total, iterations, drift, reflection, transmission;
  bool any_drift = false;
  for (std::size_t a = 0; a < run.results.size(); ++a) {
    for (const auto& r : run.results[a]) {
      any_drift = any_drift || r.mean_drift_force.has_value();
      drift.push_back(r.mean_drift_force.value_or(nan));
      reflection.push_back(r.mean_drift_force ? r.reflection : nan);
      transmission.push_back(r.mean_drift_force ? r.transmission : nan);
      const Eigen::Vector3cd x = motions2d::motion_of_point(r.rao, run.reference_point, run.body.centre_of_gravity);
      for (int m = 0; m < 3; ++m) rao.push_back(x(m));
      if (a == 0) k.push_back(r.wave_number);
      const auto& c = r.roll_damping;
      amplitude.push_back(r.roll_amplitude);
      wave.push_back(c.wave);
      friction.push_back(c.friction);
      eddy.push_back(c.eddy);
      keels.push_back(c.bilge_keel_normal + c.bilge_keel_hull_pressure);
      user.push_back(c.user);
      total.push_back(c.total());
      iterations.push_back(r.iterations);
    }
  }
  const std::vector<std::string> grid{"wave_amplitude", "omega"};
  const std::string damping = "N m s/rad/m";
  d.variables = {complex("RAO", {"wave_amplitude", "omega", "radiating_dof"}, rao, "", "motions of G per unit wave amplitude (m/m, rad/m)"),
                 real("wavenumber", {"omega"}, k, "rad/m", "wave number k of the waves: omega^2 = g k tanh(k h), omega^2 / g in deep water"),
                 real("roll_amplitude", grid, amplitude, "rad", "roll amplitude at the wave amplitude"),
                 real("roll_damping_wave", grid, wave, damping, "wave (BEM) roll damping about G"),
                 real("roll_damping_friction", grid, friction, damping, "Kato skin-friction roll damping"),
                 real("roll_damping_eddy", grid, eddy, damping, "Ikeda eddy-making roll damping"),
                 real("roll_damping_bilge_keels", grid, keels, damping, "bilge-keel roll damping (normal force + hull pressure)"),
                 real("roll_damping_user", grid, user, damping, "user linear + quadratic roll damping, equivalent linear"),
                 real("roll_damping_total", grid, total, damping, "total equivalent linear roll damping about G"),
                 real("iterations", grid, iterations, "1", "solutions of the equations in the equivalent linearisation")};
  if (any_drift) {
    d.variables.push_back(real("mean_drift_force", grid, drift, "N/m3",
                               "mean sway drift force of the floating section in beam seas, per unit length and squared wave "
                               "amplitude (Maruo's far field; NaN where not defined)"));
    d.variables.push_back(real("reflection_coefficient", grid, reflection, "1", "|R| of the floating section (scattered + radiated)"));
    d.variables.push_back(real("transmission_coefficient", grid, transmission, "1", "|T| of the floating section (incident included)"));
  }
  add_environment(d, run.water_density, run.gravity, run.water_depth);
  return d;
}

Dataset section_simulation_dataset(const scenario::SectionSimulationResult& run) {
  const auto& s = run.series;
  Dataset d;
  d.attributes = global("seastrip simulate2d: time-domain motions of a 2D section", "simulate2d of " + run.case_source);
  d.attributes.emplace_back("case", run.case_source);
  d.attributes.emplace_back("water_depth", run.water_depth);  // inf: deep water
  for (const auto& row : run.summary) {
    d.attributes.emplace_back(row.quantity + "_positive_amplitude", row.positive);
    d.attributes.emplace_back(row.quantity + "_negative_amplitude", row.negative);
  }
  d.coordinates = {numbers("time", s.time, "s", "time")};
  const auto series = [&](std::string name, const char* units, const std::string& long_name, auto value) {
    std::vector<double> v;
    for (std::size_t i = 0; i < s.time.size(); ++i) v.push_back(value(i));
    d.variables.push_back(real(std::move(name), {"time"}, v, units, long_name));
  };
  series("zeta", "m", "incident wave elevation at the origin", [&](std::size_t i) { return s.wave_elevation[i]; });
  const char* names[] = {"sway", "heave", "roll"};
  const char* units[] = {"m", "m", "rad"};
  const char* rates[] = {"m/s", "m/s", "rad/s"};
  for (int m = 0; m < 3; ++m) {
    series(names[m], units[m], fmt::format("{} of G{}", names[m], m == 2 ? " (about G)" : ""), [&](std::size_t i) { return s.motion[i](m); });
  }
  for (int m = 0; m < 3; ++m) {
    series(std::string(names[m]) + "_velocity", rates[m], fmt::format("{} velocity", names[m]),
           [&](std::size_t i) { return s.velocity[i](m); });
  }
  return d;
}

namespace {

// The condition axes of the `rao` outputs (forward_speed, wave_direction [rad], omega) with the
// encounter frequency and the valid flag of each condition, and the attributes naming the run.
Dataset rao_condition_frame(const scenario::ShipRaoResult& run, const std::string& title) {
  Dataset d;
  d.attributes = global(title, "rao of " + run.case_source);
  d.attributes.emplace_back("case", run.case_source);
  d.attributes.emplace_back("hull", run.hull_title);
  d.attributes.emplace_back("options", run.options_summary);
  d.attributes.emplace_back("frequencies", std::string("omega is the wave frequency; the coefficients and forces are at the "
                                                       "encounter frequency encounter_frequency (signed; < 0 when following "
                                                       "waves overtake the ship), and exp(-i omega_e t) uses the signed value"));
  std::vector<double> directions;
  for (double h : run.headings_deg) directions.push_back(h * pi / 180.0);
  d.coordinates = {numbers("forward_speed", run.speeds, "m/s", "ship speed"),
                   numbers("wave_direction", directions, "rad", "direction the waves travel towards (pi = head seas)"),
                   numbers("omega", run.omegas, "rad/s", "wave frequency (earth frame)")};
  std::vector<double> we, valid;
  for (const auto& r : run.results) {
    we.push_back(r.encounter_frequency);
    valid.push_back(r.valid ? 1.0 : 0.0);
  }
  const std::vector<std::string> condition{"forward_speed", "wave_direction", "omega"};
  d.variables = {real("encounter_frequency", condition, we, "rad/s", "encounter frequency (signed)"),
                 real("valid", condition, valid, "1", "1 computed, 0 rejected (|omega_e| too small; values NaN)")};
  return d;
}


// The parts of the pressure transfer functions over the condition dimensions and `at` (the last).
void add_pressure_parts(Dataset& d, const std::vector<std::string>& dims, const std::vector<strip::PressureComponents>& values) {
  std::vector<Complex> total, incident, diffraction, radiation, hydrostatic;
  for (const auto& p : values) {
    total.push_back(p.total());
    incident.push_back(p.incident);
    diffraction.push_back(p.diffraction);
    radiation.push_back(p.radiation);
    hydrostatic.push_back(p.hydrostatic);
  }
  const std::string per = " per unit wave amplitude (strip/hull_pressure.hpp)";
  d.variables.push_back(complex("pressure", dims, total, "Pa/m", "first-order hull pressure" + per));
  d.variables.push_back(complex("pressure_incident", dims, incident, "Pa/m", "incident-wave (Froude-Krylov) part" + per));
  d.variables.push_back(complex("pressure_diffraction", dims, diffraction, "Pa/m", "diffracted-wave part" + per));
  d.variables.push_back(complex("pressure_radiation", dims, radiation, "Pa/m", "radiated-wave part (the motions')" + per));
  d.variables.push_back(complex("pressure_hydrostatic", dims, hydrostatic, "Pa/m", "hydrostatic change of the moving hull point" + per));
}

const strip::PressureComponents& missing_pressure() {
  static const strip::PressureComponents value{Complex(nan, nan), Complex(nan, nan), Complex(nan, nan), Complex(nan, nan)};
  return value;
}


// Strip theory: the added resistance and the reflection's drift loads per condition, as the CSV.
void add_mean_wave_loads(Dataset& d, const scenario::ShipRaoResult& run) {
  if (run.added_resistance.size() != run.results.size()) return;
  const auto valid_only = [&](const std::vector<double>& values) {
    std::vector<double> out;
    for (std::size_t i = 0; i < values.size(); ++i) out.push_back(run.results[i].valid ? values[i] : nan);
    return out;
  };
  const std::vector<std::string> condition{"forward_speed", "wave_direction", "omega"};
  const std::string per = " per unit squared wave amplitude (strip/added_resistance.hpp)";
  d.variables.push_back(real("added_resistance", condition, valid_only(run.added_resistance), "N/m2",
                             "added resistance R_aw: radiated energy (Gerritsma-Beukelman) + short-wave reflection" + per));
  d.variables.push_back(real("added_resistance_coefficient", condition, valid_only(run.added_resistance_coefficient), "1",
                             "sigma_aw = R_aw / (rho g B^2 / L)"));
  d.variables.push_back(real("added_resistance_reflection", condition, valid_only(run.added_resistance_reflection), "N/m2",
                             "short-wave reflection part of R_aw (Faltinsen et al. 1980)" + per));
  d.variables.push_back(real("drift_force_y_reflection", condition, valid_only(run.drift_sway_reflection), "N/m2",
                             "transverse drift force of the short-wave reflection" + per));
  d.variables.push_back(real("drift_moment_z_reflection", condition, valid_only(run.drift_yaw_reflection), "N/m",
                             "yaw drift moment about O of the short-wave reflection (N m/m^2)" + per));
  d.variables.push_back(real("drift_force_y_beam_sea", condition, valid_only(run.drift_sway_beam_sea), "N/m2",
                             "zero speed, beam seas: the sections' 2D far-field drift force with the motions (NaN elsewhere)" + per));
  d.variables.push_back(real("drift_moment_z_beam_sea", condition, valid_only(run.drift_yaw_beam_sea), "N/m",
                             "zero speed, beam seas: its yaw moment about O (N m/m^2; NaN elsewhere)" + per));
}

void add_pressure_points(Dataset& d, const scenario::ShipRaoResult& run) {
  if (run.pressure_points.empty()) return;
  std::vector<std::string> names;
  std::vector<double> x, y, z;
  for (std::size_t i = 0; i < run.pressure_points.size(); ++i) {
    names.push_back(run.pressure_points[i].name);
    x.push_back(run.pressure_locations[i].station_x);
    y.push_back(run.pressure_locations[i].y);
    z.push_back(run.pressure_locations[i].z);
  }
  d.coordinates.push_back(labels("pressure_point", names, "hull point of a pressure transfer function ([[pressure_points]])"));
  d.variables.push_back(real("pressure_point_x", {"pressure_point"}, x, "m", "x of the station the point lies on (ship frame)"));
  d.variables.push_back(real("pressure_point_y", {"pressure_point"}, y, "m", "y of the point on the paneled hull (ship frame)"));
  d.variables.push_back(real("pressure_point_z", {"pressure_point"}, z, "m", "z of the point on the paneled hull (ship frame)"));
  std::vector<strip::PressureComponents> values;
  for (std::size_t c = 0; c < run.results.size(); ++c) {
    for (std::size_t i = 0; i < run.pressure_points.size(); ++i) {
      values.push_back(run.results[c].valid ? run.pressures[c].points[i] : missing_pressure());
    }
  }
  add_pressure_parts(d, {"forward_speed", "wave_direction", "omega", "pressure_point"}, values);
}

}  // namespace

Dataset rao_dataset(const scenario::ShipRaoResult& run) {
  Dataset d = rao_condition_frame(run, "seastrip rao: strip-theory (Salvesen-Tuck-Faltinsen) coefficients, exciting forces and RAOs");
  d.attributes.emplace_back("dofs", std::string("about the origin O (waterline, midship, centreline); RAO: motions of G, "
                                                "translations per unit wave amplitude, rotations in rad per m"));
  d.attributes.emplace_back("length_between_perpendiculars", run.length);
  d.attributes.emplace_back("mass", run.mass.mass);
  d.attributes.emplace_back("centre_of_gravity", std::vector<double>{run.mass.centre_of_gravity.x(), run.mass.centre_of_gravity.y(),
                                                                     run.mass.centre_of_gravity.z()});
  if (run.ship.model) d.attributes.emplace_back("gm_transverse", run.ship.hydrostatics.gm_transverse);
  d.attributes.emplace_back("hydrodynamics", run.hydrodynamics_source);
  d.coordinates.push_back(labels("radiating_dof", ship_dofs, "mode of the motion"));
  d.coordinates.push_back(labels("influenced_dof", ship_dofs, "mode of the force"));
  std::vector<double> a, b;
  std::vector<Complex> excitation, fk, diffraction, haskind, rao;
  for (const auto& r : run.results) {
    for (int j = 0; j < 6; ++j) {
      for (int k = 0; k < 6; ++k) {
        a.push_back(r.valid ? r.added_mass(k, j) : nan);
        b.push_back(r.valid ? r.damping(k, j) : nan);
      }
    }
    for (int k = 0; k < 6; ++k) {
      const auto value = [&](const Complex& z) { return r.valid ? z : Complex(nan, nan); };
      excitation.push_back(value(r.excitation(k)));
      fk.push_back(value(r.froude_krylov(k)));
      diffraction.push_back(value(r.diffraction(k)));
      haskind.push_back(value(r.diffraction_haskind(k)));
      rao.push_back(value(r.motions_at_g(k)));
    }
  }
  const std::vector<std::string> matrix{"forward_speed", "wave_direction", "omega", "radiating_dof", "influenced_dof"};
  const std::vector<std::string> force{"forward_speed", "wave_direction", "omega", "influenced_dof"};
  const std::string si = "kg, kg m or kg m^2 (translation, coupling, rotation)";
  d.variables.insert(d.variables.end(), {
                 real("added_mass", matrix, a, "", "added mass A[radiating, influenced](omega_e; U) about O: " + si),
                 real("radiation_damping", matrix, b, "", "radiation damping B(omega_e; U) about O (potential): " + si + " per s"),
                 complex("excitation_force", force, excitation, "", "exciting force per unit wave amplitude (N/m, N m/m)"),
                 complex("Froude_Krylov_force", force, fk, "", "Froude-Krylov part of the exciting force"),
                 complex("diffraction_force", force, diffraction, "", "diffraction part (direct 2D diffraction, STF speed terms)"),
                 complex("diffraction_force_haskind", force, haskind, "", "diffraction part by the Haskind relation"),
                 complex("RAO", {"forward_speed", "wave_direction", "omega", "radiating_dof"}, rao, "",
                         "motions of G per unit wave amplitude (m/m, rad/m)")});
  std::vector<double> c, m, a_inf;
  // Capytaine writes hydrostatic_stiffness and inertia_matrix as [influenced_dof, radiating_dof].
  append_row_major(c, run.restoring);
  append_row_major(m, run.mass_matrix);
  d.variables.push_back(real("hydrostatic_stiffness", {"influenced_dof", "radiating_dof"}, c, "", "linear hydrostatic restoring about O (N/m, N, N m/rad)"));
  d.variables.push_back(real("inertia_matrix", {"influenced_dof", "radiating_dof"}, m, "", "rigid-body mass matrix about O: " + si));
  if (run.infinite_added_mass) {
    append_transposed(a_inf, *run.infinite_added_mass, 6);
    d.variables.push_back(real("infinite_frequency_added_mass", {"radiating_dof", "influenced_dof"}, a_inf, "", "added mass at infinite frequency about O: " + si));
  }
  if (!run.points.empty()) {
    std::vector<std::string> names;
    for (const auto& p : run.points) names.push_back(p.name);
    d.coordinates.push_back(labels("point", names, "point of the ship ([[points]])"));
    std::vector<Complex> vertical, acceleration, relative;
    for (const auto& r : run.results) {
      for (std::size_t p = 0; p < run.points.size(); ++p) {
        const bool ok = r.valid && p < r.point_vertical_motion.size();
        vertical.push_back(ok ? r.point_vertical_motion[p] : Complex(nan, nan));
        acceleration.push_back(ok ? r.point_vertical_acceleration[p] : Complex(nan, nan));
        relative.push_back(ok ? r.point_relative_motion[p] : Complex(nan, nan));
      }
    }
    const std::vector<std::string> at{"forward_speed", "wave_direction", "omega", "point"};
    d.variables.push_back(complex("point_vertical_motion", at, vertical, "1", "vertical motion per unit wave amplitude"));
    d.variables.push_back(complex("point_vertical_acceleration", at, acceleration, "s-2", "vertical acceleration per unit wave amplitude"));
    d.variables.push_back(complex("point_relative_motion", at, relative, "1", "incident elevation minus vertical motion per unit wave amplitude"));
  }
  if (!run.load_cuts.empty()) {
    std::vector<std::string> names;
    for (const auto& cut : run.load_cuts) names.push_back(cut.name);
    d.coordinates.push_back(labels("load_cut", names, "cut of the vertical loads ([loads])"));
    std::vector<Complex> shear, moment;
    for (std::size_t i = 0; i < run.results.size(); ++i) {
      for (std::size_t k = 0; k < run.load_cuts.size(); ++k) {
        shear.push_back(run.results[i].valid ? run.loads[i].shear[k] : Complex(nan, nan));
        moment.push_back(run.results[i].valid ? run.loads[i].moment[k] : Complex(nan, nan));
      }
    }
    const std::vector<std::string> at{"forward_speed", "wave_direction", "omega", "load_cut"};
    d.variables.push_back(complex("vertical_shear_force", at, shear, "N/m", "vertical shear force per unit wave amplitude"));
    d.variables.push_back(complex("vertical_bending_moment", at, moment, "N", "vertical bending moment per unit wave amplitude (N m/m; > 0 hogging)"));
  }
  add_mean_wave_loads(d, run);
  add_pressure_points(d, run);
  add_environment(d, run.water_density, run.gravity, run.water_depth);
  return d;
}


Dataset hull_pressure_dataset(const scenario::ShipRaoResult& run) {
  if (!run.ship.model || run.pressures.empty() || run.pressures.size() != run.results.size()) {
    throw std::logic_error("hull_pressure_dataset: the run has no panel pressures (scenario::RaoOptions::hull_panel_pressures)");
  }
  Dataset d = rao_condition_frame(run, "seastrip rao: first-order pressure on every hull panel of every station (strip theory)");
  const auto& stations = run.ship.model->stations();
  std::vector<double> index, x, y, z, ny, nz, length;
  for (const auto& station : stations) {
    for (const auto& panel : station.solver->full_hull_panels()) {
      index.push_back(static_cast<double>(index.size()));
      x.push_back(station.x);
      y.push_back(panel.midpoint.y);
      z.push_back(panel.midpoint.z + station.waterline_z);
      ny.push_back(panel.normal.y);
      nz.push_back(panel.normal.z);
      length.push_back(panel.length);
    }
  }
  d.coordinates.push_back(numbers("panel", index, "1", "hull panel: stations aft to fore, each from the starboard waterline round the keel to port"));
  d.variables.push_back(real("panel_x", {"panel"}, x, "m", "x of the panel's station (ship frame)"));
  d.variables.push_back(real("panel_y", {"panel"}, y, "m", "y of the panel's midpoint (ship frame)"));
  d.variables.push_back(real("panel_z", {"panel"}, z, "m", "z of the panel's midpoint (ship frame)"));
  d.variables.push_back(real("panel_normal_y", {"panel"}, ny, "1", "unit normal into the fluid, y"));
  d.variables.push_back(real("panel_normal_z", {"panel"}, nz, "1", "unit normal into the fluid, z"));
  d.variables.push_back(real("panel_length", {"panel"}, length, "m", "girth length of the panel (its strip is the station's weight long)"));
  std::vector<strip::PressureComponents> values;
  for (std::size_t c = 0; c < run.results.size(); ++c) {
    for (std::size_t s = 0; s < stations.size(); ++s) {
      for (std::size_t k = 0; k < stations[s].solver->full_hull_panels().size(); ++k) {
        values.push_back(run.results[c].valid ? run.pressures[c].panels[s][k] : missing_pressure());
      }
    }
  }
  add_pressure_parts(d, {"forward_speed", "wave_direction", "omega", "panel"}, values);
  add_environment(d, run.water_density, run.gravity, run.water_depth);
  return d;
}

Dataset sea_statistics_dataset(const scenario::SeaStatisticsResult& result) {
  Dataset d;
  d.attributes = global("seastrip sea: ship responses in irregular seas (spectral, narrow-band statistics)", "sea statistics");
  std::vector<std::string> seas, responses, units;
  for (const auto& r : result.results) seas.push_back(r.sea.name);
  if (!result.results.empty()) {
    for (const auto& q : result.results.front().responses) {
      responses.push_back(q.quantity);
      units.push_back(q.unit);
    }
  }
  std::string unit_list;
  for (std::size_t i = 0; i < responses.size(); ++i) unit_list += (i ? ", " : "") + responses[i] + " " + units[i];
  d.attributes.emplace_back("response_units", unit_list);
  d.coordinates = {labels("sea_state", seas, "[[sea_states]] entry"), labels("response", responses, "response (of G, or at a point)")};
  std::vector<double> hs, tp, direction, spreading, speed, duration, sig, tz, mpm, m0, m2, m4, resistance, drift_sway, drift_yaw, beam_sway,
      beam_yaw;
  for (const auto& r : result.results) {
    const auto& s = r.sea.spectrum;
    hs.push_back(s.significant_height);
    tp.push_back(s.peak_period);
    direction.push_back(s.mean_direction_deg * pi / 180.0);
    spreading.push_back(s.spreading_exponent);
    speed.push_back(r.sea.speed);
    duration.push_back(r.sea.duration);
    resistance.push_back(r.mean_added_resistance);
    drift_sway.push_back(r.mean_drift_sway_reflection);
    drift_yaw.push_back(r.mean_drift_yaw_reflection);
    beam_sway.push_back(r.mean_drift_sway_beam_sea.value_or(std::numeric_limits<double>::quiet_NaN()));
    beam_yaw.push_back(r.mean_drift_yaw_beam_sea.value_or(std::numeric_limits<double>::quiet_NaN()));
    for (const auto& q : r.responses) {
      sig.push_back(q.significant_amplitude());
      tz.push_back(q.zero_crossing_period());
      mpm.push_back(q.most_probable_maximum(r.sea.duration));
      m0.push_back(q.m0);
      m2.push_back(q.m2);
      m4.push_back(q.m4);
    }
  }
  const std::vector<std::string> sea{"sea_state"};
  const std::vector<std::string> both{"sea_state", "response"};
  d.variables = {real("significant_wave_height", sea, hs, "m", "Hs"),
                 real("peak_period", sea, tp, "s", "Tp"),
                 real("mean_wave_direction", sea, direction, "rad", "main direction the waves travel towards"),
                 real("spreading_exponent", sea, spreading, "1", "s of cos^2s spreading (0 long-crested)"),
                 real("forward_speed", sea, speed, "m/s", "ship speed"),
                 real("duration", sea, duration, "s", "exposure of the most probable maximum"),
                 real("significant_amplitude", both, sig, "", "2 sqrt(m0) (units: response_units)"),
                 real("zero_crossing_period", both, tz, "s", "2 pi sqrt(m0 / m2)"),
                 real("most_probable_maximum", both, mpm, "", "sqrt(2 m0 ln(duration / Tz))"),
                 real("m0", both, m0, "", "spectral moment of order 0 in encounter frequency"),
                 real("m2", both, m2, "", "spectral moment of order 2"),
                 real("m4", both, m4, "", "spectral moment of order 4"),
                 real("mean_added_resistance", sea, resistance, "N", "mean added resistance in the sea state"),
                 real("mean_drift_force_y_reflection", sea, drift_sway, "N", "mean transverse drift force of the short-wave reflection"),
                 real("mean_drift_moment_z_reflection", sea, drift_yaw, "N m", "mean yaw drift moment about O of the short-wave reflection"),
                 real("mean_drift_force_y_beam_sea", sea, beam_sway, "N",
                      "long-crested beam seas at zero speed (else NaN): mean sway drift with the motions, sections' far field"),
                 real("mean_drift_moment_z_beam_sea", sea, beam_yaw, "N m",
                      "long-crested beam seas at zero speed (else NaN): mean yaw drift moment about O, sections' far field")};
  return d;
}

Dataset hydrostatics_dataset(const scenario::ShipHydrostaticsResult& result) {
  const auto& h = result.ship.hydrostatics;
  Dataset d;
  d.attributes = global("seastrip hydrostatics: hydrostatic table and righting-arm curve", "hydrostatics");
  const std::pair<const char*, double> table[] = {
      {"volume", h.volume}, {"displacement", h.displacement}, {"lcb", h.lcb}, {"kb", h.kb}, {"waterplane_area", h.waterplane_area},
      {"lcf", h.lcf}, {"bm_transverse", h.bm_transverse}, {"bm_longitudinal", h.bm_longitudinal}, {"km_transverse", h.km_transverse},
      {"kg", h.kg}, {"gm_transverse", h.gm_transverse}, {"gm_longitudinal", h.gm_longitudinal},
      {"block_coefficient", h.block_coefficient}, {"midship_coefficient", h.midship_coefficient},
      {"waterplane_coefficient", h.waterplane_coefficient}, {"wetted_surface", h.wetted_surface}};
  for (const auto& [name, value] : table) d.attributes.emplace_back(name, value);
  std::vector<double> heel, gz, sinkage, trim, deck;
  for (const auto& p : result.righting_arms) {
    heel.push_back(p.heel_deg * pi / 180.0);
    gz.push_back(p.gz);
    sinkage.push_back(p.sinkage);
    trim.push_back(p.trim_deg * pi / 180.0);
    deck.push_back(p.deck_immersed ? 1.0 : 0.0);
  }
  d.coordinates = {numbers("heel", heel, "rad", "heel angle (starboard down)")};
  d.variables = {real("GZ", {"heel"}, gz, "m", "righting arm (free trim and sinkage, constant displacement)"),
                 real("sinkage", {"heel"}, sinkage, "m", "downward displacement of the midship waterline point"),
                 real("trim", {"heel"}, trim, "rad", "pitch angle, bow down"),
                 real("deck_immersed", {"heel"}, deck, "1", "1 when the waterline crosses the deck")};
  return d;
}

Dataset ship_simulation_dataset(const scenario::ShipSimulationResult& run) {
  const auto& s = run.series;
  Dataset d;
  d.attributes = global("seastrip simulate: time-domain strip theory of a ship at forward speed", "simulate of " + run.case_source);
  d.attributes.emplace_back("case", run.case_source);
  d.attributes.emplace_back("run", run.description);
  d.attributes.emplace_back("statistics_from", run.statistics_from);
  for (std::size_t k = 0; k < run.load_cuts.size(); ++k) {
    d.attributes.emplace_back(run.load_cuts[k].name + "_still_water_shear", s.still_water_shear[k]);
    d.attributes.emplace_back(run.load_cuts[k].name + "_still_water_moment", s.still_water_moment[k]);
  }
  for (const auto& row : run.summary) {
    const auto& p = row.statistics;
    d.attributes.emplace_back(row.quantity + "_positive_negative_mean", std::vector<double>{p.positive_mean, p.negative_mean});
    d.attributes.emplace_back(row.quantity + "_positive_negative_extreme", std::vector<double>{p.positive_extreme, p.negative_extreme});
  }
  d.coordinates = {numbers("time", s.time, "s", "time")};
  std::vector<double> zeta(s.wave.begin(), s.wave.end());
  d.variables.push_back(real("zeta", {"time"}, zeta, "m", "incident wave elevation at the origin of the moving frame"));
  const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int m = 0; m < 6; ++m) {
    std::vector<double> v;
    for (const auto& x : s.motions) v.push_back(x(m));
    d.variables.push_back(real(names[m], {"time"}, v, m < 3 ? "m" : "rad", fmt::format("{} of the origin O", names[m])));
  }
  for (std::size_t k = 0; k < run.load_cuts.size(); ++k) {
    const auto& cut = run.load_cuts[k];
    std::vector<double> shear, moment;
    for (std::size_t i = 0; i < s.shear.size(); ++i) {
      shear.push_back(s.shear[i][k]);
      moment.push_back(s.moment[i][k]);
    }
    d.variables.push_back(real(cut.name + "_shear", {"time"}, shear, "N", fmt::format("wave-induced vertical shear force at x = {:g} m", cut.x)));
    d.variables.push_back(real(cut.name + "_moment", {"time"}, moment, "N m",
                               fmt::format("wave-induced vertical bending moment at x = {:g} m (positive hogging)", cut.x)));
  }
  return d;
}

}  // namespace seastrip::io
