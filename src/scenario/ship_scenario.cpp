// The rules of a ship scenario (scenario/ship.hpp) and its conversions to the strip module's
// types: every value checked once, here, for the case files, the command line and the library.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>

#include <Eigen/Eigenvalues>

#include "seastrip/core/limits.hpp"
#include "seastrip/scenario/ship.hpp"

namespace seastrip::scenario {
namespace {

bool plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  });
}

std::string entry(const char* table, std::size_t index) { return fmt::format("{}[{}]", table, index + 1); }

}  // namespace

double ship_bytes_per_step(const ShipScenario& s) {
  // The record (time, wave, six motions), the history of the motions and velocities (12) and the
  // loads (shear and moment per cut).
  const double cuts = s.loads ? static_cast<double>(s.loads->cuts.size()) : 0.0;
  return (20.0 + 2.0 * cuts) * sizeof(double);
}

namespace {

class ShipRules {
 public:
  ShipRules(const ShipScenario& s, IssueList& issues) : s_(s), issues_(issues) {}

  void add(const std::string& field, const std::string& value, const std::string& rule) {
    issues_.add({s_.source, 0, field, value, rule});
  }
  void check(const std::string& field, double value, bool ok, const char* rule) {
    if (!ok || !std::isfinite(value)) add(field, fmt::format("{}", value), std::isfinite(value) ? rule : "must be a finite number");
  }
  void positive(const std::string& field, const std::optional<double>& value) {
    if (value) check(field, *value, *value > 0.0, "must be > 0");
  }
  void non_negative(const std::string& field, const std::optional<double>& value) {
    if (value) check(field, *value, *value >= 0.0, "must be >= 0");
  }

  void hull_and_loading() {
    if (s_.hydrodynamics && !s_.has_hull()) return;  // a database with [body] (database())
    const auto& l = s_.loading;
    if (s_.hull.deck_height) check("hull.deck_height", *s_.hull.deck_height, *s_.hull.deck_height > 0.0, "must be > 0 m above base");
    if (l.kg && l.gm) add("loading.gm", "", "give kg or gm, not both");
    if (!l.kg && !l.gm) add("loading.kg", "", "give the centre of gravity as kg [m above base] or gm [m]");
    non_negative("loading.kg", l.kg);
    if (l.gm) check("loading.gm", *l.gm, true, "");
    if (l.lcg) check("loading.lcg", *l.lcg, true, "");
    positive("loading.mass", l.mass);
    positive("loading.roll_gyradius", l.roll_gyradius);
    positive("loading.pitch_gyradius", l.pitch_gyradius);
    positive("loading.yaw_gyradius", l.yaw_gyradius);
    if (s_.hull.offsets.stations.empty()) {
      add("hull", "", "the hull has no stations: give hull.file (offsets) or hull.generator (\"wigley\" or \"box\")");
      return;
    }
    collect_prefixed(issues_, "", [&] {
      const geometry::Hull hull = s_.built_hull();
      hull.check_loading({l.draft, l.trim}, s_.source);
      const double deepest = hull.deepest_draught({l.draft, l.trim});
      if (s_.environment.finite_depth() && !(s_.environment.water_depth > deepest)) {
        add("environment.water_depth", fmt::format("{:g}", s_.environment.water_depth),
            fmt::format("the water depth must exceed the hull's deepest draught {:g} m (its keel)", deepest));
      }
    }, {{"draft", "loading.draft"}, {"trim", "loading.trim"}});
  }

  // [hydrodynamics] and [body]: what a database case needs instead of (or besides) the hull.
  void database() {
    if (!s_.hydrodynamics) {
      if (s_.body) add("body", "", "[body] goes with a [hydrodynamics] database; a hull's mass comes from [loading]");
      return;
    }
    const auto& h = *s_.hydrodynamics;
    check("hydrodynamics.ulen", h.wamit_ulen, h.wamit_ulen > 0.0, "must be > 0 m");
    const auto* d = s_.database();
    if (d == nullptr) {
      add("hydrodynamics.database", h.database, "the database was not read (io::read_hydrodynamic_database fills it)");
      return;
    }
    for (double u : s_.speeds()) {
      if (u != 0.0) {
        add(s_.conditions.speeds.empty() ? "conditions.froude_numbers" : "conditions.speeds", fmt::format("{:g} m/s", u),
            "a hydrodynamic database is for zero forward speed (strip theory, without [hydrodynamics], takes any speed)");
        break;
      }
    }
    if (s_.loads) add("loads", "", "the wave loads need the strips' sectional forces; they are not available from a database");
    if (!s_.pressure_points.empty()) {
      add("pressure_points", "", "the hull pressures need the strips' sections; they are not available from a database");
    }
    if (s_.has_hull()) {
      if (s_.body) add("body", "", "give [body] or a hull with [loading], not both (the hull's mass comes from [loading])");
      return;
    }
    if (!s_.body && !d->inertia_matrix) {
      add("body", "", "a database without a hull needs [body] (mass, centre_of_gravity, radii_of_gyration or inertia)");
    }
    if (!d->hydrostatic_stiffness) {
      add("hydrodynamics.database", h.database,
          "the database has no hydrostatic stiffness (WAMIT .hst, netCDF hydrostatic_stiffness) and the case no hull to compute it");
    }
    if (s_.body) body(*s_.body);
  }

  void body(const ShipBody& b) {
    check("body.mass", b.mass, b.mass > 0.0, "the mass [kg] must be > 0");
    if (!b.centre_of_gravity.allFinite()) add("body.centre_of_gravity", "", "x, y and z must be finite");
    if (b.radii_of_gyration.has_value() == b.inertia.has_value()) {
      add("body.radii_of_gyration", "", "give radii_of_gyration [m] or inertia (3x3 about G [kg m^2]), one of them");
    }
    if (b.radii_of_gyration) {
      for (int i = 0; i < 3; ++i) check("body.radii_of_gyration", (*b.radii_of_gyration)(i), (*b.radii_of_gyration)(i) > 0.0, "must be > 0");
    }
    if (b.inertia) {
      const Eigen::Matrix3d& i = *b.inertia;
      if (!i.allFinite() || (i - i.transpose()).cwiseAbs().maxCoeff() > 1e-9 * i.cwiseAbs().maxCoeff()) {
        add("body.inertia", "", "must be finite and symmetric");
      } else if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues().minCoeff() <= 0.0) {
        add("body.inertia", "", "must be positive definite (an inertia tensor about G)");
      }
    }
    positive("body.length", b.length);
  }

  void conditions() {
    const auto& c = s_.conditions;
    if (!c.froude_numbers.empty() && !c.speeds.empty()) add("conditions.speeds", "", "give froude_numbers or speeds, not both");
    for (double fn : c.froude_numbers) check("conditions.froude_numbers", fn, fn >= 0.0, "must be >= 0");
    for (double u : c.speeds) check("conditions.speeds", u, u >= 0.0, "must be >= 0");
    for (double h : c.headings_deg) check("conditions.headings_deg", h, true, "");
    if (!c.omegas.empty() && !c.wave_length_ratios.empty()) {
      add("conditions.wave_length_ratio", "", "give omega or wave_length_ratio, not both");
    }
    for (double w : c.omegas) check("conditions.omega", w, w > 0.0, "must be > 0");
    for (double r : c.wave_length_ratios) check("conditions.wave_length_ratio", r, r > 0.0, "must be > 0");
    const auto at_most = [&](const char* key, std::size_t count, std::size_t limit) {
      if (count > limit) add(key, std::to_string(count), fmt::format("at most {} values", limit));
    };
    at_most("conditions.speeds", c.froude_numbers.size() + c.speeds.size(), limits::speeds);
    at_most("conditions.headings_deg", c.headings_deg.size(), limits::headings);
    at_most("conditions.omega", c.omegas.size() + c.wave_length_ratios.size(), limits::frequencies);
    const std::size_t conditions = std::max<std::size_t>(1, c.froude_numbers.size() + c.speeds.size()) *
                                   std::max<std::size_t>(1, c.headings_deg.size()) *
                                   std::max<std::size_t>(1, c.omegas.size() + c.wave_length_ratios.size());
    if (conditions > limits::conditions) {
      add("conditions", std::to_string(conditions), fmt::format("speeds x headings x frequencies must be at most {}", limits::conditions));
    }
    // The results a run holds: per condition its motions and coefficients (~1 kB) and each
    // station's section coefficients and forces (~300 B), against the stated memory budget.
    const double bytes = static_cast<double>(conditions) * (1024.0 + 300.0 * static_cast<double>(s_.hull.offsets.stations.size()));
    if (bytes > limits::record_bytes) {
      add("conditions", std::to_string(conditions),
          fmt::format("the results would take about {:.3g} GB (at most {:.3g} GB): fewer speeds, headings or frequencies", bytes * 1e-9,
                      limits::record_bytes * 1e-9));
    }
  }

  // The names of a [[table]] become CSV column names: plain and unique.
  void column_names(const char* table, const std::vector<std::string>& names) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!plain_name(names[i])) {
        add(entry(table, i) + ".name", names[i], "use letters, digits, '_' or '-' only (the name becomes CSV column names)");
      } else if (!seen.insert(names[i]).second) {
        add(entry(table, i) + ".name", names[i], fmt::format("another [[{}]] entry has this name", table));
      }
    }
  }

  void strip_numerics_and_roll_damping() {
    const auto& r = s_.roll_damping;
    check("roll_damping.roll_amplitude_deg", r.roll_amplitude_deg, r.roll_amplitude_deg > 0.0 && r.roll_amplitude_deg < 90.0,
          "must be in (0, 90)");
    check("roll_damping.wave_amplitude", r.wave_amplitude, r.wave_amplitude >= 0.0, "must be >= 0");
    collect_prefixed(issues_, "roll_damping.", [&] { s_.roll_damping_model().validate(s_.source); });
    collect_prefixed(issues_, "numerics.", [&] { s_.strip_options().validate(s_.source); },
                     {{"rho", "environment.rho"}, {"g", "environment.g"}, {"water_depth", "environment.water_depth"}});
    std::vector<std::string> names;
    for (std::size_t i = 0; i < s_.points.size(); ++i) {
      const auto& p = s_.points[i];
      names.push_back(p.name);
      if (!p.position.allFinite() || p.position.cwiseAbs().maxCoeff() > limits::coordinate) {
        add(entry("points", i), p.name, fmt::format("x, y and z must be finite and within +/-{:g} m", limits::coordinate));
      }
    }
    column_names("points", names);
    names.clear();
    for (std::size_t i = 0; i < s_.pressure_points.size(); ++i) {
      const auto& p = s_.pressure_points[i];
      names.push_back(p.name);
      for (const auto& value : {std::optional<double>(p.x), p.girth, p.y, p.z}) {
        if (value && !(std::abs(*value) <= limits::coordinate)) {
          add(entry("pressure_points", i), p.name, fmt::format("x, girth, y and z must be finite and within +/-{:g} m", limits::coordinate));
          break;
        }
      }
    }
    column_names("pressure_points", names);
    if (s_.pressure_points.size() > limits::points) {
      add("pressure_points", std::to_string(s_.pressure_points.size()), fmt::format("at most {}", limits::points));
    }
    if (!s_.external.damping.allFinite()) add("external.damping", "", "must be finite");
    if (!s_.external.stiffness.allFinite()) add("external.stiffness", "", "must be finite");
  }

  void sea_states() {
    if (s_.sea_states.size() > limits::sea_states) add("sea_states", std::to_string(s_.sea_states.size()), fmt::format("at most {}", limits::sea_states));
    if (s_.points.size() > limits::points) add("points", std::to_string(s_.points.size()), fmt::format("at most {}", limits::points));
    std::set<std::string> names;
    for (std::size_t i = 0; i < s_.sea_states.size(); ++i) {
      const auto& sea = s_.sea_states[i];
      const std::string at = entry("sea_states", i) + ".";
      if (!names.insert(sea.name).second) add(at + "name", sea.name, "another [[sea_states]] entry has this name");
      check(at + "hs", sea.hs, sea.hs > 0.0, "the significant wave height hs [m] must be > 0");
      if (sea.tp && sea.tz) add(at + "tz", "", "give tp or tz, not both");
      if (!sea.tp && !sea.tz) add(at + "tp", "", "give the peak period tp or the zero-crossing period tz [s]");
      positive(at + "tp", sea.tp);
      positive(at + "tz", sea.tz);
      positive(at + "gamma", sea.gamma);
      check(at + "heading_deg", sea.heading_deg, true, "");
      check(at + "spreading", sea.spreading, sea.spreading >= 0.0, "must be >= 0 (0 = long-crested)");
      if (sea.directions < 1 || sea.directions > limits::directions) {
        add(at + "directions", fmt::format("{}", sea.directions), fmt::format("must be in [1, {}]", limits::directions));
      }
      check(at + "duration_h", sea.duration_h, sea.duration_h > 0.0, "must be > 0");
      if (sea.froude_number && sea.speed) add(at + "speed", "", "give froude_number or speed, not both");
      non_negative(at + "froude_number", sea.froude_number);
      non_negative(at + "speed", sea.speed);
    }
  }

  void loads() {
    if (!s_.loads) return;
    const auto& l = *s_.loads;
    if (l.cuts.empty()) add("loads.cuts", "", "give the cuts as an array of tables, e.g. cuts = [{ name = \"midship\", x = 0.0 }]");
    std::set<std::string> names;
    for (std::size_t i = 0; i < l.cuts.size(); ++i) {
      const auto& cut = l.cuts[i];
      const std::string at = entry("loads.cuts", i);
      if (!plain_name(cut.name)) {
        add(at + ".name", cut.name, "use letters, digits, '_' or '-' only (it names CSV columns)");
      } else if (!names.insert(cut.name).second) {
        add(at + ".name", cut.name, "another cut has this name");
      }
      check(at + ".x", cut.x, std::abs(cut.x) <= limits::coordinate, "must lie within the coordinate limit (1e4 m)");
    }
    if (l.distribution) {
      collect_prefixed(issues_, "loads.", [&] { l.distribution->validate(s_.source); });
    }
  }

  // In finite depth a database-based simulation is refused (the database has its own depth), and
  // so is speed (STF's low-frequency speed terms are unstable in the time domain there).
  void finite_depth_simulation(const ShipSimulation& m) {
    const std::string depth = fmt::format("{:g}", s_.environment.water_depth);
    if (s_.hydrodynamics) {
      add("environment.water_depth", depth, "a simulation from a hydrodynamic database is deep water only (the database has its own depth)");
    }
    const double speed = m.froude_number ? *m.froude_number : m.speed.value_or(s_.speeds().empty() ? 0.0 : s_.speeds().front());
    if (speed > 0.0) {
      add(m.froude_number ? "simulation.froude_number" : "simulation.speed", fmt::format("{:g}", speed),
          "in water " + depth + " m deep the time domain runs at zero speed only (with speed STF's U^2/omega_e^2 B33 "
          "pitch damping is a moment U^2 b33(0) int eta5 dt that grows without bound: docs/theory/timedomain.md, "
          "\"Finite depth\"); use rao / sea at speed");
    }
  }

  void simulation() {
    if (!s_.simulation) {
      add("simulation", "", "the case has no [simulation] table (see docs/user-guide.md)");
      return;
    }
    const auto& m = *s_.simulation;
    const std::string at = "simulation.";
    if (s_.environment.finite_depth()) finite_depth_simulation(m);
    if (m.froude_number && m.speed) add(at + "speed", "", "give froude_number or speed, not both");
    non_negative(at + "froude_number", m.froude_number);
    non_negative(at + "speed", m.speed);
    check(at + "duration", m.duration, m.duration > 0.0, "the duration [s] must be > 0");
    positive(at + "time_step", m.time_step);
    non_negative(at + "ramp_time", m.ramp_time);
    check(at + "initial_roll_deg", m.initial_roll_deg, std::abs(m.initial_roll_deg) < 90.0, "must be in (-90, 90)");
    // Before the memory is built (the simulator checks the same): the adaptive integrator leaves
    // the step grid that the convolutions' histories live on.
    if (m.integrator == timedomain::Integrator::adaptive && m.engine == timedomain::RadiationEngine::convolution) {
      add(at + "integrator", "adaptive", "needs engine = \"state-space\" (the convolution's history lives on the time-step grid)");
    }
    if (m.integrator == timedomain::Integrator::adaptive && s_.loads) {
      add(at + "integrator", "adaptive", "the [loads]' radiation memory is a convolution over the history on the time-step grid: "
                                         "use rk4 or abm4 with loads");
    }
    if (m.memory_frequencies < 20 || m.memory_frequencies > limits::memory_frequencies) {
      add(at + "memory_frequencies", fmt::format("{}", m.memory_frequencies), fmt::format("must be in [20, {}]", limits::memory_frequencies));
    }
    positive(at + "memory_window", m.memory_window);
    if (m.time_step && m.memory_window && *m.memory_window / (0.5 * *m.time_step) > limits::kernel_samples) {
      add(at + "memory_window", fmt::format("{}", *m.memory_window),
          fmt::format("gives {:.3g} kernel samples of half the time step; at most {:.0e}", *m.memory_window / (0.5 * *m.time_step),
                      limits::kernel_samples));
    }
    if (m.time_step) limits::check_run_size(issues_, s_.source, at, m.duration, *m.time_step, ship_bytes_per_step(s_));
    if (m.wave == WaveKind::regular) {
      check(at + "wave_amplitude", m.wave_amplitude, m.wave_amplitude >= 0.0, "must be >= 0");
      check(at + "heading_deg", m.heading_deg, true, "");
      if (m.wave_omega.has_value() == m.wave_length_ratio.has_value()) {
        add(at + "wave_omega", "", "a regular wave needs one of wave_omega [rad/s] or wave_length_ratio (lambda/Lpp)");
      }
      positive(at + "wave_omega", m.wave_omega);
      positive(at + "wave_length_ratio", m.wave_length_ratio);
    } else {
      const bool found = std::any_of(s_.sea_states.begin(), s_.sea_states.end(), [&](const auto& sea) { return sea.name == m.sea_state; });
      if (!found) add(at + "sea_state", m.sea_state, "must name one of the [[sea_states]]");
      if (m.components < 10 || m.components > limits::components) {
        add(at + "components", std::to_string(m.components), fmt::format("must be in [10, {}]", limits::components));
      }
    }
  }

 private:
  const ShipScenario& s_;
  IssueList& issues_;
};

}  // namespace

void ShipScenario::validate(std::optional<ShipAnalysis> analysis) const {
  IssueList issues;
  ShipRules rules(*this, issues);
  rules.hull_and_loading();
  rules.database();
  if (hydrodynamics && !has_hull() && analysis == ShipAnalysis::hydrostatics) {
    issues.add({source, 0, "hull", "", "hydrostatics need a hull"});
  }
  if (hydrodynamics && analysis == ShipAnalysis::sea_statistics) {
    issues.add({source, 0, "hydrodynamics", "", "sea-state statistics from a database are not available yet; use the strips "
                                               "(no [hydrodynamics]) or the database's RAOs (seastrip rao)"});
  }
  rules.strip_numerics_and_roll_damping();
  rules.conditions();
  rules.sea_states();
  rules.loads();
  if (analysis == ShipAnalysis::sea_statistics && sea_states.empty()) {
    issues.add({source, 0, "sea_states", "", "the case has no [[sea_states]]"});
  }
  if (simulation || analysis == ShipAnalysis::simulation) rules.simulation();
  issues.throw_if_any();
}

geometry::Hull ShipScenario::built_hull() const {
  geometry::HullInput offsets = hull.offsets;
  if (hull.deck_height) geometry::extend_to_deck(offsets, *hull.deck_height);
  return geometry::Hull(std::move(offsets));
}

strip::StripOptions ShipScenario::strip_options() const {
  strip::StripOptions o;
  o.panels = numerics.panels;
  o.remove_irregular_frequencies = numerics.lid;
  o.transom_terms = numerics.transom_terms;
  o.excitation = numerics.excitation;
  o.include_surge = numerics.surge;
  o.surge_added_mass_fraction = numerics.surge_added_mass_fraction;
  o.frequency_grid_count = numerics.frequency_grid;
  o.water_density = environment.water_density;
  o.gravity = environment.gravity;
  o.water_depth = environment.water_depth;
  return o;
}

strip::ShipRollDampingModel ShipScenario::roll_damping_model() const {
  strip::ShipRollDampingModel m;
  m.kind = roll_damping.model;
  m.friction = roll_damping.friction;
  m.eddy = roll_damping.eddy;
  m.lift = roll_damping.lift;
  m.wave_speed_correction = roll_damping.wave_speed_correction;
  m.bilge_keels = {roll_damping.bilge_keel_breadth, roll_damping.bilge_keel_x_aft, roll_damping.bilge_keel_x_fore};
  m.kinematic_viscosity = roll_damping.kinematic_viscosity;
  m.user_linear = roll_damping.linear;
  return m;
}

strip::RollLinearisation ShipScenario::roll_linearisation() const {
  strip::RollLinearisation l;
  l.roll_amplitude = roll_damping.roll_amplitude_deg * pi / 180.0;
  l.wave_amplitude = roll_damping.wave_amplitude;
  return l;
}

strip::Matrix6 ShipBody::mass_matrix() const {
  Eigen::Matrix3d inertia_about_g = Eigen::Matrix3d::Zero();
  if (inertia) {
    inertia_about_g = *inertia;
  } else if (radii_of_gyration) {
    inertia_about_g.diagonal() = mass * radii_of_gyration->cwiseProduct(*radii_of_gyration);
  }
  const strip::Vector3& r = centre_of_gravity;
  Eigen::Matrix3d skew;  // S(r_G): S(r) a = r x a
  skew << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  strip::Matrix6 m = strip::Matrix6::Zero();
  m.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass * skew;
  m.bottomLeftCorner<3, 3>() = mass * skew;
  // I_O = I_G - m S(r_G)^2 (parallel axes).
  m.bottomRightCorner<3, 3>() = inertia_about_g - mass * skew * skew;
  return m;
}

double ShipScenario::reference_length() const {
  if (has_hull()) return hull.offsets.length_between_perpendiculars;
  if (body && body->length) return *body->length;
  if (const auto* d = database(); d != nullptr && d->reference_length > 0.0) return d->reference_length;
  return 1.0;
}

namespace {
double froude_to_speed(const ShipScenario& s, double froude) {
  return froude * std::sqrt(s.environment.gravity * std::max(s.reference_length(), 0.0));
}
}  // namespace

std::vector<double> ShipScenario::speeds() const {
  std::vector<double> u;
  for (double fn : conditions.froude_numbers) u.push_back(froude_to_speed(*this, fn));
  u.insert(u.end(), conditions.speeds.begin(), conditions.speeds.end());
  if (u.empty()) u = {0.0};
  return u;
}

std::vector<double> ShipScenario::headings_deg() const {
  if (!conditions.headings_deg.empty()) return conditions.headings_deg;
  if (const auto* d = database()) return d->headings_deg;
  return {180.0};
}

std::vector<double> ShipScenario::wave_frequencies() const {
  const double g = environment.gravity;
  const double length = reference_length();
  std::vector<double> omegas = conditions.omegas;
  std::vector<double> ratios = conditions.wave_length_ratios;
  if (omegas.empty() && ratios.empty() && database() != nullptr) return database()->omegas;
  if (omegas.empty() && ratios.empty()) {
    for (int i = 0; i < 40; ++i) ratios.push_back(0.3 * std::pow(10.0, i / 39.0));  // 0.3 L to 3 L
  }
  // lambda = r L: k = 2 pi / lambda, omega = sqrt(g k tanh(k h)) (deep water: sqrt(g k)).
  for (double r : ratios) omegas.push_back(waves::wave_frequency(2.0 * pi / (r * length), environment.water_depth, g));
  std::sort(omegas.begin(), omegas.end());
  return omegas;
}

std::vector<strip::SeaState> ShipScenario::strip_sea_states() const {
  const double default_speed = speeds().front();
  std::vector<strip::SeaState> seas;
  for (const auto& in : sea_states) {
    strip::SeaState sea;
    sea.name = in.name;
    auto& s = sea.spectrum;
    s.kind = in.spectrum;
    s.significant_height = in.hs;
    s.gamma = in.gamma.value_or(s.kind == waves::SeaSpectrum::Kind::jonswap ? 3.3 : 1.0);
    if (in.tp) {
      s.peak_period = *in.tp;
    } else if (in.tz) {
      s.peak_period = s.kind == waves::SeaSpectrum::Kind::jonswap ? *in.tz / waves::jonswap_zero_crossing_over_peak(s.gamma)
                                                                   : *in.tz * waves::pierson_moskowitz_peak_to_zero_crossing();
    }
    s.mean_direction_deg = in.heading_deg;
    s.spreading_exponent = in.spreading;
    s.direction_count = in.directions;
    sea.duration = 3600.0 * in.duration_h;
    sea.speed = in.froude_number ? froude_to_speed(*this, *in.froude_number) : in.speed.value_or(default_speed);
    seas.push_back(sea);
  }
  return seas;
}

}  // namespace seastrip::scenario
