// The rules of a section scenario (scenario/section.hpp): every value checked once, here, for
// the case files, the command line and the library alike.
#include <fmt/format.h>

#include <cmath>

#include "seastrip/core/limits.hpp"
#include "seastrip/scenario/section.hpp"

namespace seastrip::scenario {
namespace {

class SectionRules {
 public:
  SectionRules(const SectionScenario& s, IssueList& issues) : s_(s), issues_(issues) {}

  void add(const std::string& field, const std::string& value, const std::string& rule) {
    issues_.add({s_.source, 0, field, value, rule});
  }
  void positive(const std::string& field, const std::optional<double>& value, bool allow_zero = false) {
    if (value && !(allow_zero ? *value >= 0.0 : *value > 0.0) ) {
      add(field, fmt::format("{}", *value), allow_zero ? "must be >= 0" : "must be > 0");
    } else if (value && !std::isfinite(*value)) {
      add(field, fmt::format("{}", *value), "must be a finite number");
    }
  }

  void section() {
    collect_prefixed(issues_, "", [&] { (void)geometry::Section(s_.section); });
    collect_prefixed(issues_, "", [&] { s_.solver_options().validate(s_.source); },
                     {{"panels", "numerics.panels"},
                      {"lid_panels", "numerics.lid_panels"},
                      {"rho", "environment.rho"},
                      {"g", "environment.g"},
                      {"water_depth", "environment.water_depth"},
                      {"reference_point", "environment.reference_point"}});
    depth_below_keel();
    if (s_.omegas.size() > limits::frequencies) {
      add("frequencies.omega", std::to_string(s_.omegas.size()), fmt::format("at most {} frequencies", limits::frequencies));
    }
    for (double w : s_.omegas) {
      if (!(w > 0.0) || !std::isfinite(w)) add("frequencies.omega", fmt::format("{}", w), "frequencies must be > 0 rad/s");
    }
    if (!std::isfinite(s_.waves.heading_deg)) add("waves.heading_deg", fmt::format("{}", s_.waves.heading_deg), "must be finite");
    if (s_.elevation_points_y.size() > limits::points) {
      add("output.elevation_points", std::to_string(s_.elevation_points_y.size()), fmt::format("at most {} points", limits::points));
    }
    for (double y : s_.elevation_points_y) {
      if (!std::isfinite(y) || std::abs(y) > limits::coordinate) {
        add("output.elevation_points", fmt::format("{}", y), fmt::format("must be finite and within +/-{:g} m", limits::coordinate));
      }
    }
  }

  // A depth not below the section's keel (the solver would refuse it later, without the key).
  void depth_below_keel() {
    if (!s_.environment.finite_depth() || !(s_.environment.water_depth > 0.0)) return;
    try {
      const double draft = geometry::Section(s_.section).properties().draft;
      if (!(s_.environment.water_depth > draft)) {
        add("environment.water_depth", fmt::format("{:g}", s_.environment.water_depth),
            fmt::format("the water depth must exceed the section's draught T = {:g} m (its keel)", draft));
      }
    } catch (const InputError&) {
      // the section's own issues are reported above
    }
  }

  void body() {
    if (!s_.body) {
      add("body", "", "a [body] table is required (z_g or kg, roll_inertia or roll_radius_of_gyration)");
      return;
    }
    const SectionBody& b = *s_.body;
    positive("body.length", b.length);
    positive("body.mass", b.mass);
    positive("body.roll_inertia", b.roll_inertia);
    positive("body.roll_radius_of_gyration", b.roll_radius_of_gyration);
    if (b.z_g && b.kg) add("body.kg", "", "give either body.z_g or body.kg, not both");
    if (!b.z_g && !b.kg) {
      add("body.z_g", "", "the centre of gravity is required: give body.z_g (up from the waterline) or body.kg (above the keel)");
    }
    if (b.roll_inertia && b.roll_radius_of_gyration) {
      add("body.roll_radius_of_gyration", "", "give either body.roll_inertia or body.roll_radius_of_gyration, not both");
    }
    if (!b.roll_inertia && !b.roll_radius_of_gyration) {
      add("body.roll_inertia", "", "the roll inertia is required: give body.roll_inertia (about G) or body.roll_radius_of_gyration");
    }
    positive("mooring.sway_stiffness", s_.sway_stiffness, true);
  }

  void roll_damping(std::optional<SectionAnalysis> analysis) {
    const SectionRollDamping& r = s_.roll_damping;
    positive("roll_damping.bilge_radius", r.bilge_radius, true);
    positive("roll_damping.bilge_keel_breadth", r.bilge_keel_breadth, true);
    positive("roll_damping.bilge_keel_length", r.bilge_keel_length, true);
    positive("roll_damping.kinematic_viscosity", r.kinematic_viscosity);
    positive("roll_damping.linear", r.linear, true);
    positive("roll_damping.quadratic", r.quadratic, true);
    if ((r.linear != 0.0 || r.quadratic != 0.0) && r.model != SectionRollDampingModel::linear_quadratic) {
      add(r.linear != 0.0 ? "roll_damping.linear" : "roll_damping.quadratic", "",
          "linear and quadratic are used only with model = \"linear-quadratic\"");
    }
    const double length = s_.body ? s_.body->length : 1.0;
    if (r.bilge_keel_breadth > 0.0 && r.bilge_keel_length && *r.bilge_keel_length > length) {
      add("roll_damping.bilge_keel_length", fmt::format("{}", *r.bilge_keel_length),
          fmt::format("must not exceed body.length = {:g} m", length));
    }
    if (analysis == SectionAnalysis::motions && r.model == SectionRollDampingModel::ikeda_quadratic) {
      add("roll_damping.model", "ikeda-quadratic",
          "is a time-domain fit: the frequency domain linearises Ikeda's damping at the computed amplitude (use \"ikeda\")");
    }
  }

  void motions() {
    const auto& n = s_.numerics;
    if (n.max_iterations < 1 || n.max_iterations > 10000) {
      add("numerics.max_iterations", fmt::format("{}", n.max_iterations), "must be in [1, 10000]");
    }
    if (!(n.tolerance > 0.0 && n.tolerance < 0.1)) add("numerics.tolerance", fmt::format("{}", n.tolerance), "must be in (0, 0.1)");
    for (double a : s_.waves.amplitudes) {
      if (!(a > 0.0) || !std::isfinite(a)) add("waves.amplitude", fmt::format("{}", a), "wave amplitudes must be > 0 m");
    }
  }

  void simulation() {
    if (!s_.simulation) {
      add("simulation", "", "a [simulation] table is required (duration, time step, force models)");
      return;
    }
    waves();
    const SectionSimulation& m = *s_.simulation;
    if (m.summary_periods < 1) add("simulation.summary_periods", fmt::format("{}", m.summary_periods), "must be >= 1");
    positive("simulation.duration", m.duration);
    positive("simulation.time_step", m.time_step);
    positive("simulation.output_interval", m.output_interval);
    positive("simulation.ramp_time", m.ramp_time, true);
    positive("simulation.freeboard", m.freeboard);
    if (m.duration && m.time_step) {
      limits::check_run_size(issues_, s_.source, "simulation.", *m.duration, *m.time_step, 11.0 * sizeof(double));
    }
    if (m.output_interval && m.time_step && *m.output_interval < *m.time_step) {
      add("simulation.output_interval", fmt::format("{}", *m.output_interval), fmt::format("must be >= the time step ({:g} s)", *m.time_step));
    }
    const bool irregular = s_.waves.type == WaveKind::irregular;
    if (irregular && s_.roll_damping.model == SectionRollDampingModel::ikeda) {
      add("roll_damping.model", "ikeda",
          "the amplitude-dependent Ikeda damping needs regular waves; use \"ikeda-quadratic\" in irregular seas");
    }
    if (irregular && m.start == timedomain::Start::frequency_domain) {
      add("simulation.start", "frequency-domain", "needs regular waves; use \"rest\" (with the ramp)");
    }
    if (s_.body) {  // the simulator's rules on the combination of choices (roll damping checked above)
      auto options = simulation_options(s_);
      options.roll_damping = {};
      collect_prefixed(issues_, "simulation.", [&] { options.validate(s_.source); },
                       {{"viscous_roll", "roll_damping.model"}, {"sway_stiffness", "mooring.sway_stiffness"}});
    }
  }

 private:
  void waves() {
    const SectionWaves& w = s_.waves;
    const char* kind = to_string(w.type);
    const auto required = [&](const char* key, const std::optional<double>& value) {
      if (!value) add(std::string("waves.") + key, "", fmt::format("required for {} waves", kind));
      positive(std::string("waves.") + key, value);
    };
    if (w.type == WaveKind::regular) {
      if (w.amplitudes.size() != 1) {
        add("waves.amplitude", "", fmt::format("required for {} waves (one amplitude [m])", kind));
      }
      for (double a : w.amplitudes) positive("waves.amplitude", a);
      required("omega", w.omega);
    } else {
      required("hs", w.hs);
      required("tp", w.tp);
      positive("waves.gamma", w.gamma);
      if (w.components < 1 || w.components > 100000) {
        add("waves.components", fmt::format("{}", w.components), "must be in [1, 100000]");
      }
      positive("waves.omega_min", w.omega_min);
      positive("waves.omega_max", w.omega_max);
      if (w.omega_min && w.omega_max && !(*w.omega_max > *w.omega_min)) {
        add("waves.omega_max", fmt::format("{}", *w.omega_max), "must be > waves.omega_min");
      }
    }
  }

  const SectionScenario& s_;
  IssueList& issues_;
};

}  // namespace

void SectionScenario::validate(std::optional<SectionAnalysis> analysis) const {
  IssueList issues;
  SectionRules rules(*this, issues);
  rules.section();
  const bool motions = analysis == SectionAnalysis::motions;
  const bool simulating = analysis == SectionAnalysis::simulation;
  if (body || motions || simulating) rules.body();
  rules.roll_damping(analysis);
  rules.motions();
  if (simulation || simulating) rules.simulation();
  issues.throw_if_any();
}

bem2d::SolverOptions SectionScenario::solver_options() const {
  bem2d::SolverOptions options;
  options.panelling.panel_count = numerics.panels;
  options.remove_irregular_frequencies = numerics.lid;
  options.lid_panel_count = numerics.lid_panels;
  options.richardson_extrapolation = numerics.richardson;
  options.water_density = environment.water_density;
  options.gravity = environment.gravity;
  options.water_depth = environment.water_depth;
  options.reference_point = reference_point;
  return options;
}

motions2d::SectionBody section_body(const SectionScenario& scenario, const geometry::Section& section,
                                    std::vector<std::string>& warnings) {
  const SectionBody& input = scenario.body.value();
  const double rho = scenario.environment.water_density;
  const double length = input.length;
  const auto properties = section.properties();
  motions2d::SectionBody body;
  const double displaced = rho * properties.area;
  body.mass = input.mass ? *input.mass / length : displaced;
  if (std::abs(body.mass / displaced - 1.0) > 0.01) {
    warnings.push_back(fmt::format(
        "body.mass = {:g} kg is {:+.1f} % off the displaced mass {:g} kg at this draught: the section is not in "
        "equilibrium; the linear equations assume it is (adjust the draught or the mass)",
        body.mass * length, 100.0 * (body.mass / displaced - 1.0), displaced * length));
  }
  const double z_g = input.z_g ? *input.z_g : *input.kg - properties.draft;
  body.centre_of_gravity = {properties.centroid_y, z_g};
  body.roll_inertia_about_g = input.roll_inertia ? *input.roll_inertia / length
                                                 : body.mass * std::pow(*input.roll_radius_of_gyration, 2);
  const double gm = motions2d::metacentric_height(properties, z_g);
  if (!(gm > 0.0)) {
    throw InputError({{scenario.source, 0, input.z_g ? "body.z_g" : "body.kg",
                       fmt::format("{:g}", input.z_g ? *input.z_g : *input.kg),
                       fmt::format("GM = {:.4g} m <= 0: the section is unstable in roll (lower the centre of gravity)", gm)}});
  }
  return body;
}

roll::RollDampingModel section_roll_damping(const SectionScenario& scenario) {
  const SectionRollDamping& r = scenario.roll_damping;
  const double length = scenario.body ? scenario.body->length : 1.0;
  roll::RollDampingModel model;
  switch (r.model) {
    case SectionRollDampingModel::ikeda:
    case SectionRollDampingModel::ikeda_quadratic:
      model.kind = roll::RollDampingModel::Kind::ikeda;
      break;
    case SectionRollDampingModel::linear_quadratic:
      model.kind = roll::RollDampingModel::Kind::linear_quadratic;
      break;
    case SectionRollDampingModel::none:
      model.kind = roll::RollDampingModel::Kind::none;
      break;
  }
  model.bilge_radius = r.bilge_radius;
  model.bilge_keels.breadth = r.bilge_keel_breadth;
  model.friction = r.friction;
  model.eddy = r.eddy;
  model.kinematic_viscosity = r.kinematic_viscosity;
  // Whole-body values to per metre.
  model.linear = r.linear / length;
  model.quadratic = r.quadratic / length;
  if (r.bilge_keel_breadth > 0.0) model.bilge_keels.length_fraction = r.bilge_keel_length.value_or(length) / length;
  return model;
}

}  // namespace seastrip::scenario
