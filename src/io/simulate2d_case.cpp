#include "seastrip/io/simulate2d_case.hpp"

#include "toml_case_reader.hpp"

namespace seastrip::io {
namespace {

using detail::CaseReader;

template <class Enum>
void choice(CaseReader& reader, const toml::table& table, const char* key,
            std::initializer_list<std::pair<const char*, Enum>> options, Enum& target) {
  const auto value = reader.string(table, "simulation.", key);
  if (!value) return;
  std::string list;
  for (const auto& [name, e] : options) {
    if (*value == name) {
      target = e;
      return;
    }
    list += (list.empty() ? "\"" : ", \"") + std::string(name) + "\"";
  }
  reader.issue(table.get(key), std::string("simulation.") + key, *value, "must be one of " + list);
}

Simulate2dCase parse(const toml::table& root, const std::string& source, const std::filesystem::path& base) {
  IssueList issues;
  CaseReader reader(source, issues);
  Simulate2dCase result;
  reader.check_keys(root, "", {"section", "body", "waves", "roll_damping", "mooring", "numerics", "environment",
                               "simulation", "output"});
  // The tables shared with motions2d, with the roll-damping model mapped to motions2d's names.
  toml::table common;
  for (const char* key : {"section", "body", "mooring", "numerics", "environment"}) {
    if (const toml::node* node = root.get(key)) common.insert(key, *node);
  }
  if (const toml::table* damping = root.get_as<toml::table>("roll_damping")) {
    toml::table copy = *damping;
    if (const auto model = damping->get_as<std::string>("model")) {
      if (model->get() == "ikeda-quadratic") {
        result.ikeda_quadratic = true;
        copy.insert_or_assign("model", "ikeda");
      }
    }
    common.insert("roll_damping", copy);
  } else if (const toml::node* node = root.get("roll_damping")) {
    common.insert("roll_damping", *node);
  }
  issues.collect([&] { result.common = detail::parse_motions2d_tables(common, source, base); });

  if (const toml::table* waves = reader.subtable(root, "waves")) {
    reader.check_keys(*waves, "waves.", {"type", "amplitude", "omega", "spectrum", "hs", "tp", "gamma", "components",
                                         "omega_min", "omega_max", "seed", "heading_deg"});
    const auto type = reader.string(*waves, "waves.", "type").value_or("regular");
    if (type != "regular" && type != "irregular") {
      reader.issue(waves->get("type"), "waves.type", type, "must be \"regular\" or \"irregular\"");
    }
    result.irregular = type == "irregular";
    auto positive = [&](const char* key, double& target, bool required) {
      const auto value = reader.number(*waves, "waves.", key);
      if (value) {
        if (!(*value > 0.0)) reader.issue(waves->get(key), std::string("waves.") + key, fmt::format("{}", *value), "must be > 0");
        target = *value;
      } else if (required && waves->get(key) == nullptr) {
        issues.add({source, static_cast<int>(waves->source().begin.line), std::string("waves.") + key, "",
                    fmt::format("required for {} waves", type)});
      }
    };
    if (result.irregular) {
      positive("hs", result.hs, true);
      positive("tp", result.tp, true);
      positive("gamma", result.gamma, false);
      result.spectrum = reader.string(*waves, "waves.", "spectrum").value_or("jonswap");
      if (result.spectrum != "jonswap" && result.spectrum != "pierson-moskowitz") {
        reader.issue(waves->get("spectrum"), "waves.spectrum", result.spectrum,
                     "must be \"jonswap\" or \"pierson-moskowitz\"");
      }
      if (const auto n = reader.integer(*waves, "waves.", "components")) {
        result.components = static_cast<int>(*n);
        if (*n < 1 || *n > 100000) reader.issue(waves->get("components"), "waves.components", fmt::format("{}", *n), "must be in [1, 100000]");
      }
      if (const auto w = reader.number(*waves, "waves.", "omega_min")) result.omega_min = *w;
      if (const auto w = reader.number(*waves, "waves.", "omega_max")) result.omega_max = *w;
      if (const auto seed = reader.integer(*waves, "waves.", "seed")) result.seed = static_cast<std::uint64_t>(*seed);
    } else {
      positive("amplitude", result.amplitude, true);
      positive("omega", result.omega, true);
    }
    if (const auto heading = reader.number(*waves, "waves.", "heading_deg")) result.heading_deg = *heading;
  } else {
    issues.add({source, 0, "waves", "", "a [waves] table is required (type, amplitude and omega, or hs and tp)"});
  }

  auto& o = result.options;
  if (const toml::table* simulation = reader.subtable(root, "simulation")) {
    reader.check_keys(*simulation, "simulation.", {"duration", "time_step", "output_interval", "engine", "integrator",
                                                   "restoring", "free_surface", "froude_krylov", "start", "ramp_time",
                                                   "freeboard", "summary_periods"});
    if (const auto v = reader.number(*simulation, "simulation.", "duration")) o.duration = *v;
    if (const auto v = reader.number(*simulation, "simulation.", "time_step")) o.time_step = *v;
    if (const auto v = reader.number(*simulation, "simulation.", "output_interval")) o.output_interval = *v;
    if (const auto v = reader.number(*simulation, "simulation.", "ramp_time")) o.ramp_time = *v;
    if (const auto v = reader.number(*simulation, "simulation.", "freeboard")) o.freeboard = *v;
    if (const auto v = reader.integer(*simulation, "simulation.", "summary_periods")) {
      result.summary_periods = static_cast<int>(*v);
      if (*v < 1) reader.issue(simulation->get("summary_periods"), "simulation.summary_periods", fmt::format("{}", *v), "must be >= 1");
    }
    using timedomain::RadiationEngine, timedomain::Integrator, timedomain::RestoringModel, timedomain::FreeSurfaceModel,
        timedomain::Start;
    choice(reader, *simulation, "engine", {{"convolution", RadiationEngine::convolution}, {"state-space", RadiationEngine::state_space}}, o.engine);
    choice(reader, *simulation, "integrator", {{"rk4", Integrator::rk4}, {"adaptive", Integrator::adaptive}}, o.integrator);
    choice(reader, *simulation, "restoring", {{"linear", RestoringModel::linear}, {"nonlinear", RestoringModel::nonlinear}}, o.restoring);
    choice(reader, *simulation, "free_surface",
           {{"still", FreeSurfaceModel::still_water}, {"incident", FreeSurfaceModel::incident}, {"full", FreeSurfaceModel::full}},
           o.free_surface);
    bool nonlinear_fk = false;
    choice(reader, *simulation, "froude_krylov", {{"linear", false}, {"nonlinear", true}}, nonlinear_fk);
    o.nonlinear_froude_krylov = nonlinear_fk;
    choice(reader, *simulation, "start", {{"rest", Start::rest}, {"frequency-domain", Start::frequency_domain}}, o.start);
  }
  if (const toml::table* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", {"files"});
    result.output_files = detail::read_output_files(reader, *output);
  }
  // Roll damping model.
  const auto& damping = result.common.roll_damping;
  o.roll_damping = damping;
  o.sway_stiffness = result.common.sway_stiffness / result.common.body_length;
  switch (damping.kind) {
    case roll::RollDampingModel::Kind::none:
      o.viscous_roll = timedomain::ViscousRollModel::none;
      break;
    case roll::RollDampingModel::Kind::linear_quadratic:
      o.viscous_roll = timedomain::ViscousRollModel::quadratic;
      o.roll_linear_damping = damping.linear;
      o.roll_quadratic_damping = damping.quadratic;
      break;
    case roll::RollDampingModel::Kind::ikeda:
      o.viscous_roll = result.ikeda_quadratic ? timedomain::ViscousRollModel::quadratic
                                              : timedomain::ViscousRollModel::amplitude_dependent;
      break;
  }
  if (result.irregular && o.viscous_roll == timedomain::ViscousRollModel::amplitude_dependent) {
    issues.add({source, 0, "roll_damping.model", "ikeda",
                "the amplitude-dependent Ikeda damping needs regular waves; use \"ikeda-quadratic\" in irregular seas"});
  }
  if (result.irregular && o.start == timedomain::Start::frequency_domain) {
    issues.add({source, 0, "simulation.start", "frequency-domain", "needs regular waves; use \"rest\" (with the ramp)"});
  }
  issues.collect([&] { o.validate(source); });
  issues.throw_if_any();
  return result;
}

}  // namespace

Simulate2dCase read_simulate2d_case(const std::filesystem::path& path) {
  return parse(detail::parse_toml_file(path), path.string(), path.parent_path());
}

Simulate2dCase parse_simulate2d_case(const std::string& text, const std::string& source,
                                     const std::filesystem::path& base_directory) {
  return parse(detail::parse_toml(text, source), source, base_directory);
}

}  // namespace seastrip::io
