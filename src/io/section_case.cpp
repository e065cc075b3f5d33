// TOML section cases (io/section_case.hpp) to scenario::SectionScenario: hydro2d, motions2d and
// simulate2d read the same tables; each flavour allows its own keys.
#include "seastrip/io/section_case.hpp"

#include "toml_case_reader.hpp"

namespace seastrip::io {
namespace {

using detail::CaseReader;
using scenario::SectionScenario;

enum class Flavour { hydro2d, motions2d, simulate2d };

void read_body(CaseReader& reader, const toml::table& body, SectionScenario& s) {
  reader.check_keys(body, "body.", {"length", "mass", "z_g", "kg", "roll_inertia", "roll_radius_of_gyration"});
  auto& b = s.body.emplace();
  if (const auto length = reader.number(body, "body.", "length")) b.length = *length;
  b.mass = reader.number(body, "body.", "mass");
  b.z_g = reader.number(body, "body.", "z_g");
  b.kg = reader.number(body, "body.", "kg");
  b.roll_inertia = reader.number(body, "body.", "roll_inertia");
  b.roll_radius_of_gyration = reader.number(body, "body.", "roll_radius_of_gyration");
}

void read_waves(CaseReader& reader, const toml::table& waves, Flavour flavour, SectionScenario& s) {
  auto& w = s.waves;
  const std::string p = "waves.";
  if (const auto heading = reader.number(waves, p, "heading_deg")) w.heading_deg = *heading;
  if (flavour == Flavour::hydro2d) {
    reader.check_keys(waves, p, {"heading_deg"});
    return;
  }
  if (flavour == Flavour::motions2d) {
    reader.check_keys(waves, p, {"amplitude", "heading_deg"});
    w.amplitudes = reader.number_or_numbers(waves, p, "amplitude");
    if (waves.get("amplitude") != nullptr && w.amplitudes.empty()) {
      reader.issue(waves.get("amplitude"), "waves.amplitude", "", "give at least one amplitude");
    }
    return;
  }
  reader.check_keys(waves, p, {"type", "amplitude", "omega", "spectrum", "hs", "tp", "gamma", "components", "omega_min",
                               "omega_max", "seed", "heading_deg"});
  if (const auto type = reader.choice<scenario::WaveKind>(waves, p, "type")) w.type = *type;
  if (const auto a = reader.number(waves, p, "amplitude")) w.amplitudes = {*a};
  w.omega = reader.number(waves, p, "omega");
  if (const auto spectrum = reader.choice<scenario::SectionSpectrum>(waves, p, "spectrum")) w.spectrum = *spectrum;
  w.hs = reader.number(waves, p, "hs");
  w.tp = reader.number(waves, p, "tp");
  if (const auto gamma = reader.number(waves, p, "gamma")) w.gamma = *gamma;
  if (const auto n = reader.count(waves, p, "components")) w.components = *n;
  // 0 = the default band (documented): read as not given.
  if (const auto v = reader.number(waves, p, "omega_min"); v && *v != 0.0) w.omega_min = v;
  if (const auto v = reader.number(waves, p, "omega_max"); v && *v != 0.0) w.omega_max = v;
  if (const auto seed = reader.integer(waves, p, "seed")) w.seed = static_cast<std::uint64_t>(*seed);
}

void read_roll_damping(CaseReader& reader, const toml::table& damping, Flavour flavour, SectionScenario& s) {
  const std::string p = "roll_damping.";
  reader.check_keys(damping, p, {"model", "bilge_radius", "bilge_keel_breadth", "bilge_keel_length", "friction", "eddy",
                                 "kinematic_viscosity", "linear", "quadratic"});
  auto& r = s.roll_damping;
  if (const auto model = reader.choice<scenario::SectionRollDampingModel>(damping, p, "model")) {
    if (*model == scenario::SectionRollDampingModel::ikeda_quadratic && flavour != Flavour::simulate2d) {
      reader.issue(damping.get("model"), "roll_damping.model", "ikeda-quadratic",
                   "must be \"ikeda\", \"linear-quadratic\" or \"none\" (\"ikeda-quadratic\" is for simulate2d)");
    } else {
      r.model = *model;
    }
  }
  r.bilge_radius = reader.number(damping, p, "bilge_radius");
  if (const auto v = reader.number(damping, p, "bilge_keel_breadth")) r.bilge_keel_breadth = *v;
  r.bilge_keel_length = reader.number(damping, p, "bilge_keel_length");
  if (const auto v = reader.boolean(damping, p, "friction")) r.friction = *v;
  if (const auto v = reader.boolean(damping, p, "eddy")) r.eddy = *v;
  if (const auto v = reader.number(damping, p, "kinematic_viscosity")) r.kinematic_viscosity = *v;
  if (const auto v = reader.number(damping, p, "linear")) r.linear = *v;
  if (const auto v = reader.number(damping, p, "quadratic")) r.quadratic = *v;
}

void read_numerics(CaseReader& reader, const toml::table& numerics, Flavour flavour, SectionScenario& s) {
  const std::string p = "numerics.";
  if (flavour == Flavour::hydro2d) {
    reader.check_keys(numerics, p, {"panels", "lid", "lid_panels", "richardson"});
  } else {
    reader.check_keys(numerics, p, {"panels", "lid", "lid_panels", "richardson", "max_iterations", "tolerance"});
  }
  auto& n = s.numerics;
  if (const auto v = reader.count(numerics, p, "panels")) n.panels = *v;
  if (const auto v = reader.boolean(numerics, p, "lid")) n.lid = *v;
  if (const auto v = reader.count(numerics, p, "lid_panels")) n.lid_panels = *v;
  if (const auto v = reader.boolean(numerics, p, "richardson")) n.richardson = *v;
  if (const auto v = reader.count(numerics, p, "max_iterations")) n.max_iterations = *v;
  if (const auto v = reader.number(numerics, p, "tolerance")) n.tolerance = *v;
}

void read_environment(CaseReader& reader, const toml::table& environment, SectionScenario& s) {
  reader.check_keys(environment, "environment.", {"rho", "g", "water_depth", "reference_point"});
  if (const auto rho = reader.number(environment, "environment.", "rho")) s.environment.water_density = *rho;
  if (const auto h = reader.water_depth(environment, "environment.")) s.environment.water_depth = *h;
  if (const auto g = reader.number(environment, "environment.", "g")) s.environment.gravity = *g;
  const auto reference = reader.numbers(environment, "environment.", "reference_point");
  if (reference.size() == 2) {
    s.reference_point = {reference[0], reference[1]};
  } else if (environment.get("reference_point") != nullptr) {
    reader.issue(environment.get("reference_point"), "environment.reference_point", "", "must be [y, z] in metres");
  }
}

void read_simulation(CaseReader& reader, const toml::table& simulation, SectionScenario& s) {
  const std::string p = "simulation.";
  reader.check_keys(simulation, p, {"duration", "time_step", "output_interval", "engine", "integrator", "restoring",
                                    "free_surface", "froude_krylov", "start", "ramp_time", "freeboard", "summary_periods"});
  auto& m = *s.simulation;
  // A key left out takes its documented default; a value given is checked by the scenario (as
  // every command checks it: duration and time_step > 0, ramp_time >= 0).
  m.duration = reader.number(simulation, p, "duration");
  m.time_step = reader.number(simulation, p, "time_step");
  m.output_interval = reader.number(simulation, p, "output_interval");
  m.freeboard = reader.number(simulation, p, "freeboard");
  m.ramp_time = reader.number(simulation, p, "ramp_time");
  if (const auto v = reader.count(simulation, p, "summary_periods")) m.summary_periods = *v;
  if (const auto v = reader.choice<timedomain::RadiationEngine>(simulation, p, "engine")) m.engine = *v;
  if (const auto v = reader.choice<timedomain::Integrator>(simulation, p, "integrator")) m.integrator = *v;
  if (const auto v = reader.choice<timedomain::RestoringModel>(simulation, p, "restoring")) m.restoring = *v;
  if (const auto v = reader.choice<timedomain::FreeSurfaceModel>(simulation, p, "free_surface")) m.free_surface = *v;
  if (const auto v = reader.choice<timedomain::RestoringModel>(simulation, p, "froude_krylov")) {
    m.nonlinear_froude_krylov = *v == timedomain::RestoringModel::nonlinear;  // "linear" or "nonlinear"
  }
  if (const auto v = reader.choice<timedomain::Start>(simulation, p, "start")) m.start = *v;
}

SectionCase parse(const toml::table& root, const std::string& source, const std::filesystem::path& base, Flavour flavour) {
  IssueList issues;
  CaseReader reader(source, issues);
  SectionCase result;
  SectionScenario& s = result.scenario;
  s.source = source;
  if (flavour == Flavour::hydro2d) {
    reader.check_keys(root, "", {"section", "frequencies", "waves", "numerics", "environment", "output"});
  } else {
    std::set<std::string> tables{"section", "body", "waves", "frequencies", "roll_damping", "mooring", "numerics",
                                 "environment", "output"};
    if (flavour == Flavour::simulate2d) tables.insert("simulation");
    reader.check_keys(root, "", tables);
  }
  if (const toml::table* section = reader.subtable(root, "section")) {
    reader.read_part("section", [&] { detail::read_section_table(reader, issues, *section, base, s.section); });
  } else if (root.get("section") == nullptr) {
    issues.add({source, 0, "section", "", "a [section] table is required"});
  }
  if (const auto* t = reader.subtable(root, "frequencies")) s.omegas = detail::read_frequencies_table(reader, *t);
  if (const auto* t = reader.subtable(root, "waves")) read_waves(reader, *t, flavour, s);
  if (const auto* t = reader.subtable(root, "numerics")) read_numerics(reader, *t, flavour, s);
  if (const auto* t = reader.subtable(root, "environment")) read_environment(reader, *t, s);
  if (flavour != Flavour::hydro2d) {
    if (const auto* t = reader.subtable(root, "body")) read_body(reader, *t, s);
    if (const auto* t = reader.subtable(root, "roll_damping")) read_roll_damping(reader, *t, flavour, s);
    if (const auto* t = reader.subtable(root, "mooring")) {
      reader.check_keys(*t, "mooring.", {"sway_stiffness"});
      if (const auto v = reader.number(*t, "mooring.", "sway_stiffness")) s.sway_stiffness = *v;
    }
  }
  if (flavour == Flavour::simulate2d) {
    s.simulation.emplace();  // every key of [simulation] has a default
    if (const auto* t = reader.subtable(root, "simulation")) read_simulation(reader, *t, s);
  }
  if (const toml::table* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", flavour == Flavour::hydro2d ? std::set<std::string>{"files", "elevation_points"}
                                                                      : std::set<std::string>{"files"});
    result.output_files = detail::read_output_files(reader, *output);
    s.elevation_points_y = reader.numbers(*output, "output.", "elevation_points");
  }
  reader.finish([&] { s.validate(); });
  return result;
}

std::filesystem::path directory_of(const std::filesystem::path& path) {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

}  // namespace

SectionCase read_hydro2d_case(const std::filesystem::path& path) {
  return parse(detail::parse_toml_file(path), path.string(), directory_of(path), Flavour::hydro2d);
}

SectionCase parse_hydro2d_case(const std::string& text, const std::string& source,
                               const std::filesystem::path& base_directory) {
  return parse(detail::parse_toml(text, source), source, base_directory, Flavour::hydro2d);
}

SectionCase read_motions2d_case(const std::filesystem::path& path) {
  return parse(detail::parse_toml_file(path), path.string(), directory_of(path), Flavour::motions2d);
}

SectionCase parse_motions2d_case(const std::string& text, const std::string& source,
                                 const std::filesystem::path& base_directory) {
  return parse(detail::parse_toml(text, source), source, base_directory, Flavour::motions2d);
}

SectionCase read_simulate2d_case(const std::filesystem::path& path) {
  return parse(detail::parse_toml_file(path), path.string(), directory_of(path), Flavour::simulate2d);
}

SectionCase parse_simulate2d_case(const std::string& text, const std::string& source,
                                  const std::filesystem::path& base_directory) {
  return parse(detail::parse_toml(text, source), source, base_directory, Flavour::simulate2d);
}

}  // namespace seastrip::io
