#include "seastrip/io/motions2d_case.hpp"

#include "toml_case_reader.hpp"

namespace seastrip::io {
namespace {

using detail::CaseReader;

void positive(CaseReader& reader, const toml::table& table, const char* prefix, const char* key,
              const std::optional<double>& value, bool allow_zero = false) {
  if (value && !(allow_zero ? *value >= 0.0 : *value > 0.0)) {
    reader.issue(table.get(key), std::string(prefix) + key, fmt::format("{}", *value),
                 allow_zero ? "must be >= 0" : "must be > 0");
  }
}

}  // namespace

Motions2dCase detail::parse_motions2d_tables(const toml::table& root, const std::string& source,
                                             const std::filesystem::path& base_directory) {
  IssueList issues;
  CaseReader reader(source, issues);
  Motions2dCase result;
  result.source = source;
  reader.check_keys(root, "", {"section", "body", "waves", "frequencies", "roll_damping", "mooring", "numerics",
                               "environment", "output"});

  const toml::table* section = reader.subtable(root, "section");
  if (section == nullptr) {
    if (root.get("section") == nullptr) issues.add({source, 0, "section", "", "a [section] table is required"});
  } else {
    detail::read_section_table(reader, issues, *section, source, base_directory, result.section);
  }

  if (const toml::table* body = reader.subtable(root, "body")) {
    reader.check_keys(*body, "body.", {"length", "mass", "z_g", "kg", "roll_inertia", "roll_radius_of_gyration"});
    if (const auto length = reader.number(*body, "body.", "length")) {
      result.body_length = *length;
      positive(reader, *body, "body.", "length", length);
    }
    result.mass = reader.number(*body, "body.", "mass");
    positive(reader, *body, "body.", "mass", result.mass);
    result.z_g = reader.number(*body, "body.", "z_g");
    result.kg = reader.number(*body, "body.", "kg");
    if (result.z_g && result.kg) reader.issue(body->get("kg"), "body.kg", "", "give either body.z_g or body.kg, not both");
    result.roll_inertia = reader.number(*body, "body.", "roll_inertia");
    positive(reader, *body, "body.", "roll_inertia", result.roll_inertia);
    result.roll_radius_of_gyration = reader.number(*body, "body.", "roll_radius_of_gyration");
    positive(reader, *body, "body.", "roll_radius_of_gyration", result.roll_radius_of_gyration);
    if (result.roll_inertia && result.roll_radius_of_gyration) {
      reader.issue(body->get("roll_radius_of_gyration"), "body.roll_radius_of_gyration", "",
                   "give either body.roll_inertia or body.roll_radius_of_gyration, not both");
    }
  }
  if (!result.z_g && !result.kg) {
    issues.add({source, 0, "body.z_g", "", "the centre of gravity is required: give body.z_g (up from the "
                                            "waterline) or body.kg (above the keel)"});
  }
  if (!result.roll_inertia && !result.roll_radius_of_gyration) {
    issues.add({source, 0, "body.roll_inertia", "", "the roll inertia is required: give body.roll_inertia (about G) "
                                                     "or body.roll_radius_of_gyration"});
  }

  if (const toml::table* waves = reader.subtable(root, "waves")) {
    reader.check_keys(*waves, "waves.", {"amplitude", "heading_deg"});
    if (const toml::node* amplitude = waves->get("amplitude")) {
      if (amplitude->is_array()) {
        result.wave_amplitudes = reader.numbers(*waves, "waves.", "amplitude");
      } else if (const auto single = reader.number(*waves, "waves.", "amplitude")) {
        result.wave_amplitudes = {*single};
      }
      if (result.wave_amplitudes.empty()) reader.issue(amplitude, "waves.amplitude", "", "give at least one amplitude");
      for (double a : result.wave_amplitudes) {
        if (!(a > 0.0)) reader.issue(amplitude, "waves.amplitude", fmt::format("{}", a), "wave amplitudes must be > 0 m");
      }
    }
    if (const auto heading = reader.number(*waves, "waves.", "heading_deg")) result.heading_deg = *heading;
  }

  if (const toml::table* frequencies = reader.subtable(root, "frequencies")) {
    detail::read_frequencies_table(reader, *frequencies, result.omega_range, result.omega_values);
  }

  if (const toml::table* damping = reader.subtable(root, "roll_damping")) {
    reader.check_keys(*damping, "roll_damping.", {"model", "bilge_radius", "bilge_keel_breadth", "bilge_keel_length",
                                                  "friction", "eddy", "kinematic_viscosity", "linear", "quadratic"});
    auto& model = result.roll_damping;
    if (const auto kind = reader.string(*damping, "roll_damping.", "model")) {
      if (*kind == "ikeda") {
        model.kind = roll::RollDampingModel::Kind::ikeda;
      } else if (*kind == "linear-quadratic") {
        model.kind = roll::RollDampingModel::Kind::linear_quadratic;
      } else if (*kind == "none") {
        model.kind = roll::RollDampingModel::Kind::none;
      } else {
        reader.issue(damping->get("model"), "roll_damping.model", *kind,
                     "must be \"ikeda\", \"linear-quadratic\" or \"none\"");
      }
    }
    model.bilge_radius = reader.number(*damping, "roll_damping.", "bilge_radius");
    positive(reader, *damping, "roll_damping.", "bilge_radius", model.bilge_radius, true);
    const auto breadth = reader.number(*damping, "roll_damping.", "bilge_keel_breadth");
    positive(reader, *damping, "roll_damping.", "bilge_keel_breadth", breadth, true);
    if (breadth) model.bilge_keels.breadth = *breadth;
    result.bilge_keel_length = reader.number(*damping, "roll_damping.", "bilge_keel_length");
    positive(reader, *damping, "roll_damping.", "bilge_keel_length", result.bilge_keel_length, true);
    if (const auto friction = reader.boolean(*damping, "roll_damping.", "friction")) model.friction = *friction;
    if (const auto eddy = reader.boolean(*damping, "roll_damping.", "eddy")) model.eddy = *eddy;
    const auto viscosity = reader.number(*damping, "roll_damping.", "kinematic_viscosity");
    positive(reader, *damping, "roll_damping.", "kinematic_viscosity", viscosity);
    if (viscosity) model.kinematic_viscosity = *viscosity;
    const auto linear = reader.number(*damping, "roll_damping.", "linear");
    positive(reader, *damping, "roll_damping.", "linear", linear, true);
    const auto quadratic = reader.number(*damping, "roll_damping.", "quadratic");
    positive(reader, *damping, "roll_damping.", "quadratic", quadratic, true);
    if ((linear || quadratic) && model.kind != roll::RollDampingModel::Kind::linear_quadratic) {
      reader.issue(damping->get(linear ? "linear" : "quadratic"), linear ? "roll_damping.linear" : "roll_damping.quadratic",
                   "", "linear and quadratic are used only with model = \"linear-quadratic\"");
    }
    // Whole-body values to per metre.
    if (linear) model.linear = *linear / result.body_length;
    if (quadratic) model.quadratic = *quadratic / result.body_length;
    if (breadth && *breadth > 0.0) {
      const double keel_length = result.bilge_keel_length.value_or(result.body_length);
      model.bilge_keels.length_fraction = keel_length / result.body_length;
      if (keel_length > result.body_length) {
        reader.issue(damping->get("bilge_keel_length"), "roll_damping.bilge_keel_length", fmt::format("{}", keel_length),
                     fmt::format("must not exceed body.length = {:g} m", result.body_length));
      }
    }
  }

  if (const toml::table* mooring = reader.subtable(root, "mooring")) {
    reader.check_keys(*mooring, "mooring.", {"sway_stiffness"});
    const auto stiffness = reader.number(*mooring, "mooring.", "sway_stiffness");
    positive(reader, *mooring, "mooring.", "sway_stiffness", stiffness, true);
    if (stiffness) result.sway_stiffness = *stiffness;
  }

  if (const toml::table* numerics = reader.subtable(root, "numerics")) {
    detail::read_numerics_table(reader, *numerics, {"max_iterations", "tolerance"}, result.options);
    if (const auto iterations = reader.integer(*numerics, "numerics.", "max_iterations")) {
      result.max_iterations = static_cast<int>(*iterations);
      if (*iterations < 1 || *iterations > 10000) {
        reader.issue(numerics->get("max_iterations"), "numerics.max_iterations", fmt::format("{}", *iterations),
                     "must be in [1, 10000]");
      }
    }
    if (const auto tolerance = reader.number(*numerics, "numerics.", "tolerance")) {
      result.tolerance = *tolerance;
      if (!(*tolerance > 0.0 && *tolerance < 0.1)) {
        reader.issue(numerics->get("tolerance"), "numerics.tolerance", fmt::format("{}", *tolerance),
                     "must be in (0, 0.1)");
      }
    }
  }
  if (const toml::table* environment = reader.subtable(root, "environment")) {
    detail::read_environment_table(reader, *environment, result.options);
  }
  if (const toml::table* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", {"files"});
    result.output_files = detail::read_output_files(reader, *output);
  }

  issues.collect([&] { result.options.validate(source); });
  issues.throw_if_any();
  return result;
}

motions2d::SectionBody section_body_from_case(const Motions2dCase& input, const geometry::Section& section,
                                              std::vector<std::string>& warnings) {
  const double rho = input.options.water_density;
  const double length = input.body_length;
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
    throw InputError({{input.source, 0, input.z_g ? "body.z_g" : "body.kg",
                       fmt::format("{:g}", input.z_g ? *input.z_g : *input.kg),
                       fmt::format("GM = {:.4g} m <= 0: the section is unstable in roll (lower the centre of gravity)", gm)}});
  }
  return body;
}

Motions2dCase read_motions2d_case(const std::filesystem::path& path) {
  return detail::parse_motions2d_tables(detail::parse_toml_file(path), path.string(), path.parent_path());
}

Motions2dCase parse_motions2d_case(const std::string& text, const std::string& source,
                                   const std::filesystem::path& base_directory) {
  return detail::parse_motions2d_tables(detail::parse_toml(text, source), source, base_directory);
}

}  // namespace seastrip::io
