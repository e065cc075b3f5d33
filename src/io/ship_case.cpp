#include "seastrip/io/ship_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "seastrip/io/hull_files.hpp"
#include "toml_case_reader.hpp"

namespace seastrip::io {
namespace {

using detail::CaseReader;

void read_hull(CaseReader& reader, IssueList& issues, const toml::table& hull, const std::filesystem::path& base,
               const std::map<std::string, std::string>& embedded, ShipCase& out) {
  reader.check_keys(hull, "hull.", {"file", "format", "generator", "model", "length", "beam", "draft", "alpha", "depth",
                                    "bilge_radius", "stations", "deck_height"});
  if (const auto deck = reader.number(hull, "hull.", "deck_height")) {
    if (!(*deck > 0.0)) {
      reader.issue(hull.get("deck_height"), "hull.deck_height", fmt::format("{}", *deck), "must be > 0 m above base");
    } else {
      out.deck_height = *deck;
    }
  }
  const auto file = reader.string(hull, "hull.", "file");
  const auto generator = reader.string(hull, "hull.", "generator");
  const auto length = reader.number(hull, "hull.", "length");
  const auto stations = reader.integer(hull, "hull.", "stations");
  if (file && generator) {
    reader.issue(hull.get("generator"), "hull.generator", *generator, "give either hull.file or hull.generator, not both");
    return;
  }
  if (file && embedded.count(*file) != 0) {
    issues.collect([&] {
      out.hull = parse_seaway_hull(embedded.at(*file), "embedded " + *file);
      if (length) out.hull.length_between_perpendiculars = *length;
    });
    return;
  }
  if (file) {
    std::filesystem::path path(*file);
    if (path.is_relative()) path = base / path;
    std::string format = reader.string(hull, "hull.", "format").value_or(path.extension() == ".csv" ? "csv" : "seaway");
    issues.collect([&] {
      if (format == "seaway") {
        out.hull = read_seaway_hull(path);
        if (length) out.hull.length_between_perpendiculars = *length;
      } else if (format == "csv") {
        if (!length) {
          reader.issue(hull.get("file"), "hull.length", "", "a CSV hull needs hull.length (Lpp [m])");
          return;
        }
        out.hull = read_hull_csv(path, *length);
      } else {
        reader.issue(hull.get("format"), "hull.format", format, "must be \"seaway\" or \"csv\"");
      }
    });
    return;
  }
  if (!generator) {
    reader.issue(nullptr, "hull", "", "give hull.file (offsets) or hull.generator (\"wigley\" or \"box\")");
    return;
  }
  const int n = static_cast<int>(stations.value_or(41));
  issues.collect([&] {
    if (*generator == "wigley") {
      if (const auto model = reader.string(hull, "hull.", "model")) {
        const geometry::Hull h = geometry::Hull::wigley_model(*model, n);
        out.hull = {h.source(), h.title(), h.length(), h.stations()};
      } else {
        const auto beam = reader.number(hull, "hull.", "beam");
        const auto draft = reader.number(hull, "hull.", "draft");
        if (!length || !beam || !draft) {
          reader.issue(hull.get("generator"), "hull.generator", "wigley", "needs model, or length, beam and draft");
          return;
        }
        const geometry::Hull h = geometry::Hull::wigley(*length, *beam, *draft, reader.number(hull, "hull.", "alpha").value_or(0.0),
                                                        reader.number(hull, "hull.", "depth").value_or(1.5 * *draft), n);
        out.hull = {h.source(), h.title(), h.length(), h.stations()};
      }
    } else if (*generator == "box") {
      const auto beam = reader.number(hull, "hull.", "beam");
      const auto depth = reader.number(hull, "hull.", "depth");
      if (!length || !beam || !depth) {
        reader.issue(hull.get("generator"), "hull.generator", "box", "needs length, beam and depth");
        return;
      }
      const geometry::Hull h = geometry::Hull::box_barge(*length, *beam, *depth,
                                                         reader.number(hull, "hull.", "bilge_radius").value_or(0.0),
                                                         static_cast<int>(stations.value_or(21)));
      out.hull = {h.source(), h.title(), h.length(), h.stations()};
    } else {
      reader.issue(hull.get("generator"), "hull.generator", *generator, "must be \"wigley\" or \"box\"");
    }
  });
}

strip::Matrix6 read_matrix(CaseReader& reader, const toml::table& table, const char* key, bool& present) {
  strip::Matrix6 m = strip::Matrix6::Zero();
  const toml::node* node = table.get(key);
  present = node != nullptr;
  if (node == nullptr) return m;
  const toml::array* rows = node->as_array();
  if (rows == nullptr || rows->size() != 6) {
    reader.issue(node, std::string("external.") + key, "", "must be a 6x6 array of arrays (surge..yaw)");
    return m;
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const toml::array* row = (*rows)[i].as_array();
    if (row == nullptr || row->size() != 6) {
      reader.issue(&(*rows)[i], std::string("external.") + key, "", "every row must have 6 numbers");
      continue;
    }
    for (std::size_t j = 0; j < 6; ++j) {
      const auto v = (*row)[j].value<double>();
      if (!v) {
        reader.issue(&(*row)[j], std::string("external.") + key, "", "must be numbers");
        continue;
      }
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = *v;
    }
  }
  return m;
}

}  // namespace

ShipCase parse_ship_case(const std::string& text, const std::string& source, const std::filesystem::path& base,
                         const std::map<std::string, std::string>& embedded_files) {
  const toml::table root = detail::parse_toml(text, source);
  IssueList issues;
  CaseReader reader(source, issues);
  ShipCase out;
  out.source = source;
  reader.check_keys(root, "", {"hull", "loading", "conditions", "roll_damping", "numerics", "environment", "points",
                               "external", "sea_states", "output", "simulation", "loads"});
  if (const auto* environment = reader.subtable(root, "environment")) {
    reader.check_keys(*environment, "environment.", {"rho", "g"});
    if (auto v = reader.number(*environment, "environment.", "rho")) out.options.water_density = *v;
    if (auto v = reader.number(*environment, "environment.", "g")) out.options.gravity = *v;
  }
  const double g = out.options.gravity;
  if (const auto* hull = reader.subtable(root, "hull")) {
    read_hull(reader, issues, *hull, base, embedded_files, out);
    if (out.deck_height) geometry::extend_to_deck(out.hull, *out.deck_height);
  } else {
    reader.issue(nullptr, "hull", "", "the case needs a [hull] table");
  }
  if (const auto* loading = reader.subtable(root, "loading")) {
    reader.check_keys(*loading, "loading.", {"draft", "trim", "kg", "gm", "lcg", "mass", "roll_gyradius", "pitch_gyradius",
                                             "yaw_gyradius"});
    if (auto v = reader.number(*loading, "loading.", "draft")) out.loading.draft = *v;
    else reader.issue(loading->get("draft"), "loading.draft", "", "the draft at midship is required");
    out.loading.trim = reader.number(*loading, "loading.", "trim").value_or(0.0);
    out.kg = reader.number(*loading, "loading.", "kg");
    out.gm = reader.number(*loading, "loading.", "gm");
    if (out.kg && out.gm) reader.issue(loading->get("gm"), "loading.gm", "", "give kg or gm, not both");
    if (!out.kg && !out.gm) reader.issue(nullptr, "loading.kg", "", "give the centre of gravity as kg [m above base] or gm [m]");
    out.lcg = reader.number(*loading, "loading.", "lcg");
    out.mass = reader.number(*loading, "loading.", "mass");
    out.roll_gyradius = reader.number(*loading, "loading.", "roll_gyradius");
    out.pitch_gyradius = reader.number(*loading, "loading.", "pitch_gyradius");
    out.yaw_gyradius = reader.number(*loading, "loading.", "yaw_gyradius");
  } else {
    reader.issue(nullptr, "loading", "", "the case needs a [loading] table (draft, kg or gm)");
  }
  const double lpp = out.hull.length_between_perpendiculars;
  const auto froude_to_speed = [&](double fn) { return fn * std::sqrt(g * std::max(lpp, 0.0)); };
  if (const auto* conditions = reader.subtable(root, "conditions")) {
    reader.check_keys(*conditions, "conditions.", {"froude_numbers", "speeds", "headings_deg", "omega", "wave_length_ratio"});
    const auto froude = reader.numbers(*conditions, "conditions.", "froude_numbers");
    const auto speeds = reader.numbers(*conditions, "conditions.", "speeds");
    if (!froude.empty() && !speeds.empty()) reader.issue(conditions->get("speeds"), "conditions.speeds", "", "give froude_numbers or speeds, not both");
    for (double fn : froude) {
      if (fn < 0.0) reader.issue(conditions->get("froude_numbers"), "conditions.froude_numbers", fmt::format("{}", fn), "must be >= 0");
      out.speeds.push_back(froude_to_speed(fn));
    }
    for (double u : speeds) {
      if (u < 0.0) reader.issue(conditions->get("speeds"), "conditions.speeds", fmt::format("{}", u), "must be >= 0");
      out.speeds.push_back(u);
    }
    out.headings_deg = reader.numbers(*conditions, "conditions.", "headings_deg");
    for (const char* key : {"omega", "wave_length_ratio"}) {
      const toml::node* node = conditions->get(key);
      if (node == nullptr) continue;
      auto& range = std::string(key) == "omega" ? out.omega_range : out.wave_length_range;
      auto& values = std::string(key) == "omega" ? out.omega_values : out.wave_length_ratios;
      if (node->is_string()) {
        range = reader.string(*conditions, "conditions.", key);
      } else {
        values = reader.numbers(*conditions, "conditions.", key);
      }
    }
    if (conditions->get("omega") && conditions->get("wave_length_ratio")) {
      reader.issue(conditions->get("wave_length_ratio"), "conditions.wave_length_ratio", "", "give omega or wave_length_ratio, not both");
    }
  }
  if (out.speeds.empty()) out.speeds = {0.0};
  if (out.headings_deg.empty()) out.headings_deg = {180.0};
  if (const auto* roll = reader.subtable(root, "roll_damping")) {
    reader.check_keys(*roll, "roll_damping.", {"model", "roll_amplitude_deg", "wave_amplitude", "bilge_keel_breadth",
                                               "bilge_keel_x_aft", "bilge_keel_x_fore", "friction", "eddy", "lift",
                                               "wave_speed_correction", "linear", "kinematic_viscosity"});
    auto& m = out.roll_damping;
    if (auto model = reader.string(*roll, "roll_damping.", "model")) {
      if (*model == "ikeda") m.kind = strip::ShipRollDampingModel::Kind::ikeda;
      else if (*model == "none") m.kind = strip::ShipRollDampingModel::Kind::none;
      else reader.issue(roll->get("model"), "roll_damping.model", *model, "must be \"ikeda\" or \"none\"");
    }
    if (auto v = reader.number(*roll, "roll_damping.", "roll_amplitude_deg")) {
      if (!(*v > 0.0 && *v < 90.0)) reader.issue(roll->get("roll_amplitude_deg"), "roll_damping.roll_amplitude_deg", fmt::format("{}", *v), "must be in (0, 90)");
      out.linearisation.roll_amplitude = *v * pi / 180.0;
    }
    if (auto v = reader.number(*roll, "roll_damping.", "wave_amplitude")) {
      if (!(*v >= 0.0)) reader.issue(roll->get("wave_amplitude"), "roll_damping.wave_amplitude", fmt::format("{}", *v), "must be >= 0");
      out.linearisation.wave_amplitude = *v;
    }
    m.bilge_keels.breadth = reader.number(*roll, "roll_damping.", "bilge_keel_breadth").value_or(0.0);
    m.bilge_keels.x_aft = reader.number(*roll, "roll_damping.", "bilge_keel_x_aft").value_or(0.0);
    m.bilge_keels.x_fore = reader.number(*roll, "roll_damping.", "bilge_keel_x_fore").value_or(0.0);
    m.friction = reader.boolean(*roll, "roll_damping.", "friction").value_or(true);
    m.eddy = reader.boolean(*roll, "roll_damping.", "eddy").value_or(true);
    m.lift = reader.boolean(*roll, "roll_damping.", "lift").value_or(true);
    m.wave_speed_correction = reader.boolean(*roll, "roll_damping.", "wave_speed_correction").value_or(true);
    m.user_linear = reader.number(*roll, "roll_damping.", "linear").value_or(0.0);
    m.kinematic_viscosity = reader.number(*roll, "roll_damping.", "kinematic_viscosity").value_or(m.kinematic_viscosity);
    issues.collect([&] { m.validate(source + " [roll_damping]"); });
  }
  if (const auto* numerics = reader.subtable(root, "numerics")) {
    reader.check_keys(*numerics, "numerics.", {"panels", "lid", "transom_terms", "excitation", "surge",
                                               "surge_added_mass_fraction", "frequency_grid"});
    auto& o = out.options;
    if (auto v = reader.integer(*numerics, "numerics.", "panels")) o.panels = static_cast<int>(*v);
    if (auto v = reader.boolean(*numerics, "numerics.", "lid")) o.remove_irregular_frequencies = *v;
    if (auto v = reader.boolean(*numerics, "numerics.", "transom_terms")) o.transom_terms = *v;
    if (auto v = reader.string(*numerics, "numerics.", "excitation")) {
      if (*v == "haskind") o.excitation = strip::StripOptions::Excitation::haskind;
      else if (*v == "direct") o.excitation = strip::StripOptions::Excitation::direct;
      else reader.issue(numerics->get("excitation"), "numerics.excitation", *v, "must be \"haskind\" or \"direct\"");
    }
    if (auto v = reader.boolean(*numerics, "numerics.", "surge")) o.include_surge = *v;
    if (auto v = reader.number(*numerics, "numerics.", "surge_added_mass_fraction")) o.surge_added_mass_fraction = *v;
    if (auto v = reader.integer(*numerics, "numerics.", "frequency_grid")) o.frequency_grid_count = static_cast<int>(*v);
  }
  issues.collect([&] { out.options.validate(source + " [numerics]/[environment]"); });
  if (const toml::node* points = root.get("points")) {
    const toml::array* array = points->as_array();
    if (array == nullptr) {
      reader.issue(points, "points", "", "must be an array of tables [[points]]");
    } else {
      for (const auto& element : *array) {
        const toml::table* t = element.as_table();
        if (t == nullptr) {
          reader.issue(&element, "points", "", "every [[points]] entry must be a table");
          continue;
        }
        reader.check_keys(*t, "points.", {"name", "x", "y", "z"});
        strip::MotionPoint p;
        p.name = reader.string(*t, "points.", "name").value_or(fmt::format("point{}", out.points.size() + 1));
        const bool plain = !p.name.empty() && std::all_of(p.name.begin(), p.name.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
        });
        if (!plain) {
          reader.issue(t->get("name"), "points.name", p.name,
                       "use letters, digits, '_' or '-' only (the name becomes CSV column names)");
        }
        p.position = strip::Vector3(reader.number(*t, "points.", "x").value_or(0.0), reader.number(*t, "points.", "y").value_or(0.0),
                                    reader.number(*t, "points.", "z").value_or(0.0));
        out.points.push_back(p);
      }
    }
  }
  if (const auto* external = reader.subtable(root, "external")) {
    reader.check_keys(*external, "external.", {"damping", "stiffness"});
    bool present = false;
    out.external.damping = read_matrix(reader, *external, "damping", present);
    out.external.stiffness = read_matrix(reader, *external, "stiffness", present);
  }
  if (const toml::node* seas = root.get("sea_states")) {
    const toml::array* array = seas->as_array();
    if (array == nullptr) {
      reader.issue(seas, "sea_states", "", "must be an array of tables [[sea_states]]");
    } else {
      for (const auto& element : *array) {
        const toml::table* t = element.as_table();
        if (t == nullptr) {
          reader.issue(&element, "sea_states", "", "every [[sea_states]] entry must be a table");
          continue;
        }
        const std::string prefix = "sea_states.";
        reader.check_keys(*t, prefix, {"name", "spectrum", "hs", "tp", "tz", "gamma", "heading_deg", "spreading", "directions",
                                       "duration_h", "froude_number", "speed"});
        strip::SeaState sea;
        sea.name = reader.string(*t, prefix, "name").value_or(fmt::format("sea{}", out.sea_states.size() + 1));
        auto& s = sea.spectrum;
        const std::string kind = reader.string(*t, prefix, "spectrum").value_or("jonswap");
        if (kind == "jonswap") s.kind = waves::SeaSpectrum::Kind::jonswap;
        else if (kind == "pierson-moskowitz") s.kind = waves::SeaSpectrum::Kind::pierson_moskowitz;
        else if (kind == "bretschneider") s.kind = waves::SeaSpectrum::Kind::bretschneider;
        else reader.issue(t->get("spectrum"), prefix + "spectrum", kind, "must be \"jonswap\", \"pierson-moskowitz\" or \"bretschneider\"");
        if (auto v = reader.number(*t, prefix, "hs")) s.significant_height = *v;
        else reader.issue(&element, prefix + "hs", "", "the significant wave height hs [m] is required");
        s.gamma = reader.number(*t, prefix, "gamma").value_or(s.kind == waves::SeaSpectrum::Kind::jonswap ? 3.3 : 1.0);
        const auto tp = reader.number(*t, prefix, "tp");
        const auto tz = reader.number(*t, prefix, "tz");
        if (tp && tz) reader.issue(t->get("tz"), prefix + "tz", "", "give tp or tz, not both");
        if (tp) s.peak_period = *tp;
        else if (tz) {
          s.peak_period = s.kind == waves::SeaSpectrum::Kind::jonswap ? *tz / waves::jonswap_zero_crossing_over_peak(s.gamma)
                                                                       : *tz * waves::pierson_moskowitz_peak_to_zero_crossing();
        } else {
          reader.issue(&element, prefix + "tp", "", "give the peak period tp or the zero-crossing period tz [s]");
        }
        s.mean_direction_deg = reader.number(*t, prefix, "heading_deg").value_or(180.0);
        s.spreading_exponent = reader.number(*t, prefix, "spreading").value_or(0.0);
        s.direction_count = static_cast<int>(reader.integer(*t, prefix, "directions").value_or(15));
        sea.duration = 3600.0 * reader.number(*t, prefix, "duration_h").value_or(3.0);
        const auto fn = reader.number(*t, prefix, "froude_number");
        const auto speed = reader.number(*t, prefix, "speed");
        if (fn && speed) reader.issue(t->get("speed"), prefix + "speed", "", "give froude_number or speed, not both");
        sea.speed = fn ? froude_to_speed(*fn) : speed.value_or(out.speeds.front());
        out.sea_states.push_back(sea);
      }
    }
  }
  if (const auto* sim = reader.subtable(root, "simulation")) {
    auto& m = out.simulation;
    m.present = true;
    const std::string prefix = "simulation.";
    reader.check_keys(*sim, prefix, {"froude_number", "speed", "force_model", "duration", "time_step", "ramp_time",
                                     "initial_roll_deg", "course_keeping", "wave", "wave_amplitude", "wave_omega",
                                     "wave_length_ratio", "heading_deg", "sea_state", "components", "seed",
                                     "memory_frequencies", "memory_window", "engine", "integrator", "diffraction_elevation"});
    const auto fn = reader.number(*sim, prefix, "froude_number");
    const auto speed = reader.number(*sim, prefix, "speed");
    if (fn && speed) reader.issue(sim->get("speed"), prefix + "speed", "", "give froude_number or speed, not both");
    if (fn) m.speed = froude_to_speed(*fn);
    if (speed) m.speed = *speed;
    if (m.speed && !(*m.speed >= 0.0)) reader.issue(sim->get(fn ? "froude_number" : "speed"), prefix + "speed", fmt::format("{}", *m.speed), "must be >= 0");
    m.force_model = reader.string(*sim, prefix, "force_model").value_or(m.force_model);
    if (m.force_model != "linear" && m.force_model != "nonlinear-hydrostatics" && m.force_model != "nonlinear-hydrostatics+fk") {
      reader.issue(sim->get("force_model"), prefix + "force_model", m.force_model,
                   "must be \"linear\", \"nonlinear-hydrostatics\" or \"nonlinear-hydrostatics+fk\"");
    }
    m.engine = reader.string(*sim, prefix, "engine").value_or(m.engine);
    m.integrator = reader.string(*sim, prefix, "integrator").value_or(m.integrator);
    if (m.integrator != "abm4" && m.integrator != "rk4") {
      reader.issue(sim->get("integrator"), prefix + "integrator", m.integrator, "must be \"abm4\" or \"rk4\"");
    }
    m.diffraction_elevation = reader.boolean(*sim, prefix, "diffraction_elevation").value_or(false);
    if (m.engine != "state-space" && m.engine != "convolution") {
      reader.issue(sim->get("engine"), prefix + "engine", m.engine, "must be \"convolution\" or \"state-space\"");
    }
    if (auto v = reader.number(*sim, prefix, "duration")) m.duration = *v;
    if (!(m.duration > 0.0)) reader.issue(sim->get("duration"), prefix + "duration", fmt::format("{}", m.duration), "the duration [s] must be > 0");
    m.time_step = reader.number(*sim, prefix, "time_step").value_or(0.0);
    if (!(m.time_step >= 0.0)) reader.issue(sim->get("time_step"), prefix + "time_step", fmt::format("{}", m.time_step), "must be >= 0 (0 = automatic)");
    m.ramp_time = reader.number(*sim, prefix, "ramp_time");
    m.initial_roll_deg = reader.number(*sim, prefix, "initial_roll_deg").value_or(0.0);
    m.course_keeping = reader.boolean(*sim, prefix, "course_keeping");
    m.wave = reader.string(*sim, prefix, "wave").value_or("regular");
    m.heading_deg = reader.number(*sim, prefix, "heading_deg").value_or(180.0);
    if (m.wave == "regular") {
      m.wave_amplitude = reader.number(*sim, prefix, "wave_amplitude").value_or(0.0);
      if (!(m.wave_amplitude >= 0.0)) reader.issue(sim->get("wave_amplitude"), prefix + "wave_amplitude", fmt::format("{}", m.wave_amplitude), "must be >= 0");
      m.wave_omega = reader.number(*sim, prefix, "wave_omega");
      m.wave_length_ratio = reader.number(*sim, prefix, "wave_length_ratio");
      if (m.wave_omega.has_value() == m.wave_length_ratio.has_value()) {
        reader.issue(sim->get("wave"), prefix + "wave_omega", "", "a regular wave needs one of wave_omega [rad/s] or wave_length_ratio (lambda/Lpp)");
      }
    } else if (m.wave == "irregular") {
      m.sea_state = reader.string(*sim, prefix, "sea_state").value_or("");
      bool found = false;
      for (const auto& sea : out.sea_states) found |= sea.name == m.sea_state;
      if (!found) reader.issue(sim->get("sea_state"), prefix + "sea_state", m.sea_state, "must name one of the [[sea_states]]");
      m.components = static_cast<int>(reader.integer(*sim, prefix, "components").value_or(100));
      if (m.components < 10) reader.issue(sim->get("components"), prefix + "components", std::to_string(m.components), "must be >= 10");
      m.seed = reader.integer(*sim, prefix, "seed").value_or(1);
    } else {
      reader.issue(sim->get("wave"), prefix + "wave", m.wave, "must be \"regular\" or \"irregular\"");
    }
    m.memory_frequencies = static_cast<int>(reader.integer(*sim, prefix, "memory_frequencies").value_or(200));
    m.memory_window = reader.number(*sim, prefix, "memory_window").value_or(0.0);
  }
  if (const auto* loads = reader.subtable(root, "loads")) {
    auto& l = out.loads;
    l.present = true;
    const std::string prefix = "loads.";
    reader.check_keys(*loads, prefix, {"cuts", "mass_file", "mass_x", "mass_per_length"});
    const toml::node* cuts = loads->get("cuts");
    const toml::array* array = cuts != nullptr ? cuts->as_array() : nullptr;
    if (array == nullptr || array->empty()) {
      reader.issue(cuts, prefix + "cuts", "", "give the cuts as an array of tables, e.g. cuts = [{ name = \"midship\", x = 0.0 }]");
    } else {
      for (const auto& element : *array) {
        const toml::table* t = element.as_table();
        if (t == nullptr) {
          reader.issue(&element, prefix + "cuts", "", "every cut must be a table { name = ..., x = ... }");
          continue;
        }
        reader.check_keys(*t, prefix + "cuts.", {"name", "x"});
        strip::LoadCut cut;
        cut.name = reader.string(*t, prefix + "cuts.", "name").value_or(fmt::format("cut{}", l.cuts.size() + 1));
        const bool plain = !cut.name.empty() && std::all_of(cut.name.begin(), cut.name.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
        });
        if (!plain) {
          reader.issue(t->get("name"), prefix + "cuts.name", cut.name, "use letters, digits, '_' or '-' only (it names CSV columns)");
        }
        if (auto x = reader.number(*t, prefix + "cuts.", "x")) cut.x = *x;
        else reader.issue(&element, prefix + "cuts.x", "", "every cut needs x [m from midship]");
        l.cuts.push_back(cut);
      }
    }
    const auto file = reader.string(*loads, prefix, "mass_file");
    const auto xs = reader.numbers(*loads, prefix, "mass_x");
    const auto masses = reader.numbers(*loads, prefix, "mass_per_length");
    if (file && (!xs.empty() || !masses.empty())) {
      reader.issue(loads->get("mass_file"), prefix + "mass_file", *file, "give mass_file or mass_x with mass_per_length, not both");
    } else if (file) {
      std::filesystem::path path(*file);
      if (path.is_relative()) path = base / path;
      issues.collect([&] {
        std::ifstream in(path);
        if (!in) throw InputError({{source, static_cast<int>(loads->get("mass_file")->source().begin.line), "loads.mass_file",
                                    path.string(), "cannot open the mass distribution file"}});
        std::ostringstream text_stream;
        text_stream << in.rdbuf();
        l.distribution = parse_mass_distribution_csv(text_stream.str(), path.string());
      });
    } else if (!xs.empty() || !masses.empty()) {
      strip::MassDistribution d{xs, masses};
      issues.collect([&] { d.validate(source + " [loads] mass_x / mass_per_length"); });
      l.distribution = d;
    }
  }
  if (const auto* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", {"files"});
    out.output_files = detail::read_output_files(reader, *output);
  }
  issues.throw_if_any();
  return out;
}

strip::MassDistribution parse_mass_distribution_csv(const std::string& text, const std::string& source) {
  IssueList issues;
  strip::MassDistribution d;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto comma = line.find(',');
    double x = 0.0, m = 0.0;
    const auto parse = [](const std::string& field, double& value) {
      try {
        std::size_t used = 0;
        value = std::stod(field, &used);
        return field.find_first_not_of(" \t\r", used) == std::string::npos;
      } catch (const std::exception&) {
        return false;
      }
    };
    if (comma == std::string::npos || !parse(line.substr(0, comma), x) || !parse(line.substr(comma + 1), m)) {
      if (d.x.empty() && number == 1) continue;  // header line
      issues.add({source, number, "x,mass_per_length", line, "expected two numbers separated by a comma"});
      continue;
    }
    d.x.push_back(x);
    d.mass_per_length.push_back(m);
  }
  issues.throw_if_any();
  d.validate(source);
  return d;
}

ShipCase read_ship_case(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InputError({{path.string(), 0, "", "", "cannot open the case file (does it exist?)"}});
  std::ostringstream text;
  text << file.rdbuf();
  const auto base = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parse_ship_case(text.str(), path.string(), base);
}

}  // namespace seastrip::io
