#include "seastrip/io/ship_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "seastrip/io/hull_files.hpp"
#include "seastrip/io/hydrodynamic_database.hpp"
#include "seastrip/io/sweep_files.hpp"
#include "input_file.hpp"
#include "toml_case_reader.hpp"

namespace seastrip::io {
namespace {

using detail::CaseReader;

/// The hull generators of `hull.generator`.
enum class HullGenerator { wigley, box };

}  // namespace
}  // namespace seastrip::io

template <>
struct seastrip::EnumNames<seastrip::io::HullGenerator> {
  using E = io::HullGenerator;
  static constexpr std::array<EnumName<E>, 2> table{{{E::wigley, "wigley"}, {E::box, "box"}}};
};

namespace seastrip::io {
namespace {

// hull.offsets = [{ x = 0.0, y = [...], z = [...] }, ...]: stations aft to forward, x [m from the
// aft perpendicular], half-breadths y and heights z above base from the keel up to the deck.
void read_inline_offsets(CaseReader& reader, const toml::node& node, const std::string& source, double length,
                         geometry::HullInput& out) {
  out.source = source + " [hull.offsets]";
  out.title = "inline offsets";
  out.length_between_perpendiculars = length;
  const toml::array* stations = node.as_array();
  if (stations == nullptr) {
    reader.issue(&node, "hull.offsets", "", "must be an array of stations { x = ..., y = [...], z = [...] }");
    return;
  }
  for (std::size_t i = 0; i < stations->size(); ++i) {
    const toml::table* t = (*stations)[i].as_table();
    const std::string at = fmt::format("hull.offsets[{}].", i + 1);
    if (t == nullptr) {
      reader.issue(&(*stations)[i], "hull.offsets", "", "every station must be a table { x = ..., y = [...], z = [...] }");
      continue;
    }
    reader.check_keys(*t, at, {"x", "y", "z"});
    geometry::HullStation station;
    station.label = fmt::format("station {}", i + 1);
    station.source_line = static_cast<int>(t->source().begin.line);
    station.x = reader.number(*t, at, "x").value_or(0.0);
    if (t->get("x") == nullptr) reader.issue(t, at + "x", "", "every station needs x [m from the aft perpendicular]");
    const auto ys = reader.numbers(*t, at, "y");
    const auto zs = reader.numbers(*t, at, "z");
    if (ys.size() != zs.size()) {
      reader.issue(t, at + "y", fmt::format("{} y, {} z", ys.size(), zs.size()), "y and z must have the same length");
    }
    for (std::size_t p = 0; p < std::min(ys.size(), zs.size()); ++p) station.offsets.push_back({ys[p], zs[p]});
    out.stations.push_back(station);
  }
}

void read_hull(CaseReader& reader, IssueList& issues, const toml::table& hull, const std::filesystem::path& base,
               const std::map<std::string, std::string>& embedded, scenario::ShipHull& out) {
  reader.check_keys(hull, "hull.", {"file", "format", "offsets", "generator", "model", "length", "beam", "draft", "alpha",
                                    "depth", "bilge_radius", "stations", "deck_height"});
  out.deck_height = reader.number(hull, "hull.", "deck_height");
  const auto file = reader.string(hull, "hull.", "file");
  const auto generator = reader.string(hull, "hull.", "generator");
  const auto length = reader.number(hull, "hull.", "length");
  const auto stations = reader.count(hull, "hull.", "stations");
  const toml::node* offsets = hull.get("offsets");
  if (static_cast<int>(file.has_value()) + static_cast<int>(generator.has_value()) + static_cast<int>(offsets != nullptr) > 1) {
    reader.issue(&hull, "hull", "", "give one of hull.file, hull.offsets or hull.generator");
    return;
  }
  if (offsets != nullptr) {
    if (!length) reader.issue(offsets, "hull.length", "", "inline offsets need hull.length (Lpp [m])");
    read_inline_offsets(reader, *offsets, reader.source(), length.value_or(0.0), out.offsets);
    return;
  }
  if (file && embedded.count(*file) != 0) {
    issues.collect([&] {
      out.offsets = parse_seaway_hull(embedded.at(*file), "embedded " + *file);
      if (length) out.offsets.length_between_perpendiculars = *length;
    });
    return;
  }
  if (file) {
    std::filesystem::path path(*file);
    if (path.is_relative()) path = base / path;
    const auto by_extension = path.extension() == ".csv" ? HullFormat::csv : HullFormat::seaway;
    const toml::node* format_node = hull.get("format");
    const auto format = format_node != nullptr ? reader.choice<HullFormat>(hull, "hull.", "format") : by_extension;
    issues.collect([&] {
      if (format == HullFormat::seaway) {
        out.offsets = read_seaway_hull(path);
        if (length) out.offsets.length_between_perpendiculars = *length;
      } else if (format == HullFormat::csv && !length) {
        reader.issue(hull.get("file"), "hull.length", "", "a CSV hull needs hull.length (Lpp [m])");
      } else if (format == HullFormat::csv) {
        out.offsets = read_hull_csv(path, *length);
      }
    });
    return;
  }
  if (!generator) {
    reader.issue(nullptr, "hull", "", "give hull.file (offsets), hull.offsets (inline) or hull.generator (\"wigley\" or \"box\")");
    return;
  }
  const auto kind = reader.choice<HullGenerator>(hull, "hull.", "generator");
  const int n = stations.value_or(41);
  issues.collect([&] {
    if (kind == HullGenerator::wigley) {
      if (const auto model = reader.string(hull, "hull.", "model")) {
        out.offsets = geometry::Hull::wigley_model(*model, n).input();
      } else {
        const auto beam = reader.number(hull, "hull.", "beam");
        const auto draft = reader.number(hull, "hull.", "draft");
        if (!length || !beam || !draft) {
          reader.issue(hull.get("generator"), "hull.generator", "wigley", "needs model, or length, beam and draft");
          return;
        }
        out.offsets = geometry::Hull::wigley(*length, *beam, *draft, reader.number(hull, "hull.", "alpha").value_or(0.0),
                                             reader.number(hull, "hull.", "depth").value_or(1.5 * *draft), n)
                          .input();
      }
    } else if (kind == HullGenerator::box) {
      const auto beam = reader.number(hull, "hull.", "beam");
      const auto depth = reader.number(hull, "hull.", "depth");
      if (!length || !beam || !depth) {
        reader.issue(hull.get("generator"), "hull.generator", "box", "needs length, beam and depth");
        return;
      }
      out.offsets = geometry::Hull::box_barge(*length, *beam, *depth, reader.number(hull, "hull.", "bilge_radius").value_or(0.0),
                                              stations.value_or(21))
                        .input();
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

void read_loading(CaseReader& reader, const toml::table& loading, scenario::ShipLoading& l) {
  const std::string p = "loading.";
  reader.check_keys(loading, p, {"draft", "trim", "kg", "gm", "lcg", "mass", "roll_gyradius", "pitch_gyradius", "yaw_gyradius"});
  if (auto v = reader.number(loading, p, "draft")) l.draft = *v;
  else reader.issue(loading.get("draft"), "loading.draft", "", "the draft at midship is required");
  l.trim = reader.number(loading, p, "trim").value_or(0.0);
  l.kg = reader.number(loading, p, "kg");
  l.gm = reader.number(loading, p, "gm");
  l.lcg = reader.number(loading, p, "lcg");
  l.mass = reader.number(loading, p, "mass");
  l.roll_gyradius = reader.number(loading, p, "roll_gyradius");
  l.pitch_gyradius = reader.number(loading, p, "pitch_gyradius");
  l.yaw_gyradius = reader.number(loading, p, "yaw_gyradius");
}

void read_conditions(CaseReader& reader, const toml::table& conditions, scenario::ShipConditions& c) {
  const std::string p = "conditions.";
  reader.check_keys(conditions, p, {"froude_numbers", "speeds", "headings_deg", "omega", "wave_length_ratio"});
  c.froude_numbers = reader.numbers(conditions, p, "froude_numbers");
  c.speeds = reader.numbers(conditions, p, "speeds");
  c.headings_deg = reader.numbers(conditions, p, "headings_deg");
  c.omegas = detail::read_range_or_values(reader, conditions, p, "omega", true);
  c.wave_length_ratios = detail::read_range_or_values(reader, conditions, p, "wave_length_ratio", false);
}

void read_roll_damping(CaseReader& reader, const toml::table& roll, scenario::ShipRollDamping& m) {
  const std::string p = "roll_damping.";
  reader.check_keys(roll, p, {"model", "roll_amplitude_deg", "wave_amplitude", "bilge_keel_breadth", "bilge_keel_x_aft",
                              "bilge_keel_x_fore", "friction", "eddy", "lift", "wave_speed_correction", "linear",
                              "kinematic_viscosity"});
  if (auto v = reader.choice<strip::ShipRollDampingModel::Kind>(roll, p, "model")) m.model = *v;
  if (auto v = reader.number(roll, p, "roll_amplitude_deg")) m.roll_amplitude_deg = *v;
  if (auto v = reader.number(roll, p, "wave_amplitude")) m.wave_amplitude = *v;
  m.bilge_keel_breadth = reader.number(roll, p, "bilge_keel_breadth").value_or(0.0);
  m.bilge_keel_x_aft = reader.number(roll, p, "bilge_keel_x_aft").value_or(0.0);
  m.bilge_keel_x_fore = reader.number(roll, p, "bilge_keel_x_fore").value_or(0.0);
  m.friction = reader.boolean(roll, p, "friction").value_or(true);
  m.eddy = reader.boolean(roll, p, "eddy").value_or(true);
  m.lift = reader.boolean(roll, p, "lift").value_or(true);
  m.wave_speed_correction = reader.boolean(roll, p, "wave_speed_correction").value_or(true);
  m.linear = reader.number(roll, p, "linear").value_or(0.0);
  m.kinematic_viscosity = reader.number(roll, p, "kinematic_viscosity").value_or(m.kinematic_viscosity);
}

void read_numerics(CaseReader& reader, const toml::table& numerics, scenario::ShipNumerics& o) {
  const std::string p = "numerics.";
  reader.check_keys(numerics, p, {"panels", "lid", "transom_terms", "excitation", "surge", "surge_added_mass_fraction",
                                  "frequency_grid"});
  if (auto v = reader.count(numerics, p, "panels")) o.panels = *v;
  if (auto v = reader.boolean(numerics, p, "lid")) o.lid = *v;
  if (auto v = reader.boolean(numerics, p, "transom_terms")) o.transom_terms = *v;
  if (auto v = reader.choice<strip::StripOptions::Excitation>(numerics, p, "excitation")) o.excitation = *v;
  if (auto v = reader.boolean(numerics, p, "surge")) o.surge = *v;
  if (auto v = reader.number(numerics, p, "surge_added_mass_fraction")) o.surge_added_mass_fraction = *v;
  if (auto v = reader.count(numerics, p, "frequency_grid")) o.frequency_grid = *v;
}

/// The tables of an array of tables ([[points]], [[sea_states]]), each with its numbered prefix.
template <class Read>
void read_entries(CaseReader& reader, const toml::table& root, const char* key, Read&& read) {
  const toml::node* node = root.get(key);
  if (node == nullptr) return;
  const toml::array* array = node->as_array();
  if (array == nullptr) {
    reader.issue(node, key, "", fmt::format("must be an array of tables [[{}]]", key));
    return;
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = (*array)[i];
    const std::string prefix = fmt::format("{}[{}].", key, i + 1);
    const toml::table* t = element.as_table();
    if (t == nullptr) {
      reader.issue(&element, key, "", fmt::format("every [[{}]] entry must be a table", key));
      continue;
    }
    reader.remember(prefix.substr(0, prefix.size() - 1), &element);
    read(*t, prefix, i);
  }
}

void read_point(CaseReader& reader, const toml::table& t, const std::string& p, std::size_t i, std::vector<strip::MotionPoint>& points) {
  reader.check_keys(t, p, {"name", "x", "y", "z"});
  strip::MotionPoint point;
  point.name = reader.string(t, p, "name").value_or(fmt::format("point{}", i + 1));
  point.position = strip::Vector3(reader.number(t, p, "x").value_or(0.0), reader.number(t, p, "y").value_or(0.0),
                                  reader.number(t, p, "z").value_or(0.0));
  points.push_back(point);
}

void read_pressure_point(CaseReader& reader, const toml::table& t, const std::string& p, std::size_t i,
                         std::vector<strip::PressurePoint>& points) {
  reader.check_keys(t, p, {"name", "x", "girth", "y", "z"});
  strip::PressurePoint point;
  point.name = reader.string(t, p, "name").value_or(fmt::format("pressure{}", i + 1));
  const auto x = reader.number(t, p, "x");
  if (!x) reader.issue(&t, p + "x", "", "give the station's x [m from midship]");
  point.x = x.value_or(0.0);
  point.girth = reader.number(t, p, "girth");
  point.y = reader.number(t, p, "y");
  point.z = reader.number(t, p, "z");
  points.push_back(point);
}

void read_sea_state(CaseReader& reader, const toml::table& t, const std::string& p, std::size_t i,
                    std::vector<scenario::ShipSeaState>& seas) {
  reader.check_keys(t, p, {"name", "spectrum", "hs", "tp", "tz", "gamma", "heading_deg", "spreading", "directions",
                           "duration_h", "froude_number", "speed"});
  scenario::ShipSeaState sea;
  sea.name = reader.string(t, p, "name").value_or(fmt::format("sea{}", i + 1));
  if (auto v = reader.choice<waves::SeaSpectrum::Kind>(t, p, "spectrum")) sea.spectrum = *v;
  if (auto v = reader.number(t, p, "hs")) sea.hs = *v;
  else reader.issue(&t, p + "hs", "", "the significant wave height hs [m] is required");
  sea.tp = reader.number(t, p, "tp");
  sea.tz = reader.number(t, p, "tz");
  sea.gamma = reader.number(t, p, "gamma");
  sea.heading_deg = reader.number(t, p, "heading_deg").value_or(180.0);
  sea.spreading = reader.number(t, p, "spreading").value_or(0.0);
  sea.directions = reader.count(t, p, "directions").value_or(15);
  sea.duration_h = reader.number(t, p, "duration_h").value_or(3.0);
  sea.froude_number = reader.number(t, p, "froude_number");
  sea.speed = reader.number(t, p, "speed");
  seas.push_back(sea);
}

void read_simulation(CaseReader& reader, const toml::table& sim, scenario::ShipSimulation& m) {
  const std::string p = "simulation.";
  reader.check_keys(sim, p, {"froude_number", "speed", "force_model", "duration", "time_step", "ramp_time",
                             "initial_roll_deg", "course_keeping", "wave", "wave_amplitude", "wave_omega",
                             "wave_length_ratio", "heading_deg", "sea_state", "components", "seed",
                             "memory_frequencies", "memory_window", "engine", "integrator", "diffraction_elevation"});
  m.froude_number = reader.number(sim, p, "froude_number");
  m.speed = reader.number(sim, p, "speed");
  if (auto v = reader.choice<timedomain::ShipForceModel>(sim, p, "force_model")) m.force_model = *v;
  if (auto v = reader.choice<timedomain::RadiationEngine>(sim, p, "engine")) m.engine = *v;
  if (auto v = reader.choice<timedomain::Integrator>(sim, p, "integrator")) m.integrator = *v;
  m.diffraction_elevation = reader.boolean(sim, p, "diffraction_elevation").value_or(false);
  if (auto v = reader.number(sim, p, "duration")) m.duration = *v;
  m.time_step = reader.number(sim, p, "time_step");  // left out: T_e / 100
  m.ramp_time = reader.number(sim, p, "ramp_time");
  m.initial_roll_deg = reader.number(sim, p, "initial_roll_deg").value_or(0.0);
  m.course_keeping = reader.boolean(sim, p, "course_keeping");
  if (auto v = reader.choice<scenario::WaveKind>(sim, p, "wave")) m.wave = *v;
  m.heading_deg = reader.number(sim, p, "heading_deg").value_or(180.0);
  m.wave_amplitude = reader.number(sim, p, "wave_amplitude").value_or(0.0);
  m.wave_omega = reader.number(sim, p, "wave_omega");
  m.wave_length_ratio = reader.number(sim, p, "wave_length_ratio");
  m.sea_state = reader.string(sim, p, "sea_state").value_or("");
  m.components = reader.count(sim, p, "components").value_or(100);
  m.seed = reader.integer(sim, p, "seed").value_or(1);
  m.memory_frequencies = reader.count(sim, p, "memory_frequencies").value_or(200);
  m.memory_window = reader.number(sim, p, "memory_window");
}

void read_loads(CaseReader& reader, IssueList& issues, const toml::table& loads, const std::filesystem::path& base,
                scenario::ShipLoads& l) {
  const std::string p = "loads.";
  reader.check_keys(loads, p, {"cuts", "mass_file", "mass_x", "mass_per_length"});
  const toml::node* cuts = loads.get("cuts");
  reader.remember("loads.cuts", cuts);
  if (const toml::array* array = cuts != nullptr ? cuts->as_array() : nullptr) {
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::table* t = (*array)[i].as_table();
      if (t == nullptr) {
        reader.issue(&(*array)[i], "loads.cuts", "", "every cut must be a table { name = ..., x = ... }");
        continue;
      }
      const std::string at = fmt::format("loads.cuts[{}].", i + 1);
      reader.remember(at.substr(0, at.size() - 1), t);
      reader.check_keys(*t, at, {"name", "x"});
      strip::LoadCut cut;
      cut.name = reader.string(*t, at, "name").value_or(fmt::format("cut{}", l.cuts.size() + 1));
      if (auto x = reader.number(*t, at, "x")) cut.x = *x;
      else reader.issue(t, at + "x", "", "every cut needs x [m from midship]");
      l.cuts.push_back(cut);
    }
  } else if (cuts != nullptr) {
    reader.issue(cuts, "loads.cuts", "", "give the cuts as an array of tables, e.g. cuts = [{ name = \"midship\", x = 0.0 }]");
  }
  const auto file = reader.string(loads, p, "mass_file");
  const auto xs = reader.numbers(loads, p, "mass_x");
  const auto masses = reader.numbers(loads, p, "mass_per_length");
  if (file && (!xs.empty() || !masses.empty())) {
    reader.issue(loads.get("mass_file"), "loads.mass_file", *file, "give mass_file or mass_x with mass_per_length, not both");
  } else if (file) {
    std::filesystem::path path(*file);
    if (path.is_relative()) path = base / path;
    issues.collect([&] { l.distribution = parse_mass_distribution_csv(detail::read_input_file(path, "mass distribution file"), path.string()); });
  } else if (!xs.empty() || !masses.empty()) {
    l.distribution = strip::MassDistribution{xs, masses};
  }
}

// A 3-vector key ([x, y, z]).
std::optional<strip::Vector3> read_vector3(CaseReader& reader, const toml::table& table, const std::string& prefix, const char* key) {
  if (table.get(key) == nullptr) return std::nullopt;
  const auto values = reader.numbers(table, prefix, key);
  if (values.size() != 3) {
    reader.issue(table.get(key), prefix + key, fmt::format("{} numbers", values.size()), "must be three numbers [x, y, z]");
    return std::nullopt;
  }
  return strip::Vector3(values[0], values[1], values[2]);
}

std::optional<Eigen::Matrix3d> read_matrix3(CaseReader& reader, const toml::table& table, const std::string& prefix, const char* key) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return std::nullopt;
  reader.remember(prefix + key, node);
  const toml::array* rows = node->as_array();
  Eigen::Matrix3d m;
  bool ok = rows != nullptr && rows->size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const toml::array* row = (*rows)[i].as_array();
    ok = row != nullptr && row->size() == 3;
    for (std::size_t j = 0; ok && j < 3; ++j) {
      const auto v = (*row)[j].value<double>();
      ok = v.has_value();
      if (ok) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = *v;
    }
  }
  if (!ok) {
    reader.issue(node, prefix + key, "", "must be a 3x3 array of arrays of numbers [kg m^2]");
    return std::nullopt;
  }
  return m;
}

void read_body(CaseReader& reader, const toml::table& t, scenario::ShipBody& b) {
  const std::string p = "body.";
  reader.check_keys(t, p, {"mass", "centre_of_gravity", "radii_of_gyration", "inertia", "length"});
  if (auto v = reader.number(t, p, "mass")) b.mass = *v;
  else reader.issue(&t, "body.mass", "", "the mass [kg] is required");
  if (auto g = read_vector3(reader, t, p, "centre_of_gravity")) b.centre_of_gravity = *g;
  else if (t.get("centre_of_gravity") == nullptr) reader.issue(&t, "body.centre_of_gravity", "", "G = [x, y, z] [m from the origin] is required");
  b.radii_of_gyration = read_vector3(reader, t, p, "radii_of_gyration");
  b.inertia = read_matrix3(reader, t, p, "inertia");
  b.length = reader.number(t, p, "length");
}

// [hydrodynamics]: the database is read here (relative to the case file), with the case's rho
// and g for WAMIT files (which carry neither).
void read_hydrodynamics(CaseReader& reader, IssueList& issues, const toml::table& t, const std::filesystem::path& base,
                        const scenario::Environment& environment, scenario::ShipHydrodynamics& h) {
  const std::string p = "hydrodynamics.";
  reader.check_keys(t, p, {"database", "ulen"});
  if (auto v = reader.number(t, p, "ulen")) h.wamit_ulen = *v;
  const auto file = reader.string(t, p, "database");
  if (!file) {
    reader.issue(&t, "hydrodynamics.database", "", "name the database: a WAMIT .1 file or a netCDF .nc file");
    return;
  }
  h.database = *file;
  if (!(h.wamit_ulen > 0.0)) return;  // the scenario reports it
  std::filesystem::path path(*file);
  if (path.is_relative()) path = base / path;
  issues.collect([&] {
    h.data = std::make_shared<const hydrodb::HydrodynamicDatabase>(
        read_hydrodynamic_database(path, h.wamit_ulen, environment.water_density, environment.gravity));
  });
}

}  // namespace

void read_joint_model(CaseReader& reader, const toml::table& t, scenario::JointWaveModel& m) {
  const std::string p = "sweep.joint_model.";
  reader.check_keys(t, p, {"alpha", "beta", "gamma", "a0", "a1", "a2", "b0", "b1", "b2", "hs", "tp"});
  for (auto [key, value] : {std::pair{"alpha", &m.alpha}, {"beta", &m.beta}, {"gamma", &m.gamma}, {"a0", &m.a0}, {"a1", &m.a1},
                            {"a2", &m.a2}, {"b0", &m.b0}, {"b1", &m.b1}, {"b2", &m.b2}}) {
    if (auto v = reader.number(t, p, key)) *value = *v;
    else if (std::string(key) != "gamma") reader.issue(&t, p + key, "", "the joint model needs alpha, beta, a0-a2 and b0-b2");
  }
  m.hs = reader.numbers(t, p, "hs");
  m.periods = reader.numbers(t, p, "tp");
}

void read_criterion(CaseReader& reader, const toml::table& t, const std::string& p, scenario::OperabilityCriterion& c) {
  reader.check_keys(t, p, {"response", "statistic", "limit", "threshold"});
  c.response = reader.string(t, p, "response").value_or("");
  if (auto v = reader.choice<scenario::OperabilityCriterion::Statistic>(t, p, "statistic")) c.statistic = *v;
  c.limit = reader.number(t, p, "limit").value_or(0.0);
  c.threshold = reader.number(t, p, "threshold").value_or(0.0);
}

// [sweep]: the scatter diagram (a CSV file, or a joint model), headings, speeds, spectrum, the
// time domain's seeds and duration, the long-term and operability requests.
void read_sweep(CaseReader& reader, IssueList& issues, const toml::table& t, const std::filesystem::path& base, scenario::SweepSpec& w,
                std::string& scatter_text) {
  const std::string p = "sweep.";
  reader.check_keys(t, p, {"mode", "scatter_file", "joint_model", "headings_deg", "heading_probabilities", "froude_numbers", "speeds",
                           "spectrum", "gamma", "spreading", "directions", "minimum_probability", "seeds", "duration", "seed",
                           "long_term", "exceedance_probabilities", "return_periods_years", "criteria", "force_model", "engine",
                           "integrator", "components"});
  if (auto v = reader.choice<scenario::SweepMode>(t, p, "mode")) w.mode = *v;
  const auto file = reader.string(t, p, "scatter_file");
  const auto* joint = t.get("joint_model");
  if (file && joint != nullptr) reader.issue(joint, p + "joint_model", "", "give scatter_file or joint_model, not both");
  if (file) {
    issues.collect([&] {
      const auto path = std::filesystem::path(*file).is_absolute() ? std::filesystem::path(*file) : base / *file;
      scatter_text = detail::read_input_file(path, "scatter diagram");
      w.scatter = parse_scatter_csv(scatter_text, path.string());
    });
  } else if (joint != nullptr) {
    if (const auto* jt = joint->as_table()) {
      scenario::JointWaveModel model;
      read_joint_model(reader, *jt, model);
      const std::size_t before = issues.issues().size();
      model.validate(issues, reader.source());
      if (issues.issues().size() == before) w.scatter = model.discretised();
    } else {
      reader.issue(joint, p + "joint_model", "", "must be a table");
    }
  } else {
    reader.issue(&t, p + "scatter_file", "", "the sweep needs a scatter diagram: scatter_file = \"FILE.csv\" or a [sweep.joint_model]");
  }
  if (t.get("headings_deg")) w.headings_deg = reader.numbers(t, p, "headings_deg");
  w.heading_probabilities = reader.numbers(t, p, "heading_probabilities");
  w.froude_numbers = reader.numbers(t, p, "froude_numbers");
  w.speeds = reader.numbers(t, p, "speeds");
  if (auto v = reader.choice<waves::SeaSpectrum::Kind>(t, p, "spectrum")) w.spectrum = *v;
  w.gamma = reader.number(t, p, "gamma");
  w.spreading = reader.number(t, p, "spreading").value_or(0.0);
  w.directions = reader.count(t, p, "directions").value_or(15);
  w.minimum_probability = reader.number(t, p, "minimum_probability").value_or(0.0);
  w.seeds = reader.count(t, p, "seeds").value_or(1);
  w.duration = reader.number(t, p, "duration").value_or(3.0 * 3600.0);
  w.seed = reader.integer(t, p, "seed").value_or(1);
  if (auto v = reader.choice<timedomain::ShipForceModel>(t, p, "force_model")) w.force_model = *v;
  if (auto v = reader.choice<timedomain::RadiationEngine>(t, p, "engine")) w.engine = *v;
  if (auto v = reader.choice<timedomain::Integrator>(t, p, "integrator")) w.integrator = *v;
  w.components = reader.count(t, p, "components").value_or(100);
  if (const auto* names = t.get("long_term")) {
    if (const auto* a = names->as_array()) {
      for (const auto& e : *a) {
        if (auto v = e.value_exact<std::string>()) w.long_term.push_back(*v);
        else reader.issue(&e, p + "long_term", "", "must be an array of response names");
      }
    } else {
      reader.issue(names, p + "long_term", "", "must be an array of response names");
    }
  }
  if (t.get("exceedance_probabilities")) w.exceedance_probabilities = reader.numbers(t, p, "exceedance_probabilities");
  if (t.get("return_periods_years")) w.return_periods_years = reader.numbers(t, p, "return_periods_years");
  read_entries(reader, t, "criteria", [&](const toml::table& c, const std::string& prefix, std::size_t) {
    read_criterion(reader, c, "sweep." + prefix, w.criteria.emplace_back());
  });
}

ShipCase parse_ship_case(const std::string& text, const std::string& source, const std::filesystem::path& base,
                         const std::map<std::string, std::string>& embedded_files) {
  const toml::table root = detail::parse_toml(text, source);
  IssueList issues;
  CaseReader reader(source, issues);
  ShipCase out;
  scenario::ShipScenario& s = out.scenario;
  s.source = source;
  reader.check_keys(root, "", {"hull", "loading", "conditions", "roll_damping", "numerics", "environment", "points", "pressure_points",
                               "external", "sea_states", "output", "simulation", "loads", "hydrodynamics", "body", "sweep"});
  if (const auto* environment = reader.subtable(root, "environment")) {
    reader.check_keys(*environment, "environment.", {"rho", "g", "water_depth"});
    if (auto v = reader.water_depth(*environment, "environment.")) s.environment.water_depth = *v;
    if (auto v = reader.number(*environment, "environment.", "rho")) s.environment.water_density = *v;
    if (auto v = reader.number(*environment, "environment.", "g")) s.environment.gravity = *v;
  }
  if (const auto* t = reader.subtable(root, "hydrodynamics")) {
    reader.read_part("hydrodynamics", [&] { read_hydrodynamics(reader, issues, *t, base, s.environment, s.hydrodynamics.emplace()); });
  }
  if (const auto* t = reader.subtable(root, "body")) read_body(reader, *t, s.body.emplace());
  const toml::table* hull = reader.subtable(root, "hull");
  if (hull != nullptr) {
    reader.read_part("hull", [&] { read_hull(reader, issues, *hull, base, embedded_files, s.hull); });
  } else if (!s.hydrodynamics) {
    reader.issue(nullptr, "hull", "", "the case needs a [hull] table (or a [hydrodynamics] database with [body])");
  }
  if (const auto* loading = reader.subtable(root, "loading")) {
    read_loading(reader, *loading, s.loading);
  } else if (hull != nullptr) {
    reader.issue(nullptr, "loading", "", "the case needs a [loading] table (draft, kg or gm)");
  }
  if (const auto* t = reader.subtable(root, "conditions")) read_conditions(reader, *t, s.conditions);
  if (const auto* t = reader.subtable(root, "roll_damping")) read_roll_damping(reader, *t, s.roll_damping);
  if (const auto* t = reader.subtable(root, "numerics")) read_numerics(reader, *t, s.numerics);
  read_entries(reader, root, "pressure_points", [&](const toml::table& t, const std::string& p, std::size_t i) {
    read_pressure_point(reader, t, p, i, s.pressure_points);
  });
  read_entries(reader, root, "points", [&](const toml::table& t, const std::string& p, std::size_t i) {
    read_point(reader, t, p, i, s.points);
  });
  if (const auto* external = reader.subtable(root, "external")) {
    reader.check_keys(*external, "external.", {"damping", "stiffness"});
    bool present = false;
    s.external.damping = read_matrix(reader, *external, "damping", present);
    s.external.stiffness = read_matrix(reader, *external, "stiffness", present);
  }
  read_entries(reader, root, "sea_states", [&](const toml::table& t, const std::string& p, std::size_t i) {
    read_sea_state(reader, t, p, i, s.sea_states);
  });
  if (const auto* t = reader.subtable(root, "simulation")) read_simulation(reader, *t, s.simulation.emplace());
  if (const auto* t = reader.subtable(root, "loads")) read_loads(reader, issues, *t, base, s.loads.emplace());
  std::string scatter_text;
  if (const auto* t = reader.subtable(root, "sweep")) reader.read_part("sweep", [&] { read_sweep(reader, issues, *t, base, out.sweep.emplace(), scatter_text); });
  out.fingerprint = sweep_case_fingerprint(text, scatter_text);
  if (const auto* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", {"files", "wamit_ulen"});
    out.output_files = detail::read_output_files(reader, *output);
    if (auto v = reader.number(*output, "output.", "wamit_ulen")) {
      out.wamit_ulen = *v;
      if (!(*v > 0.0)) reader.issue(output->get("wamit_ulen"), "output.wamit_ulen", fmt::format("{}", *v), "must be > 0 m");
    }
  }
  reader.finish([&] {
    IssueList found;
    found.collect([&] { s.validate(); });
    if (out.sweep) out.sweep->validate(found, source);
    found.throw_if_any();
  });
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
  const auto base = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parse_ship_case(detail::read_input_file(path, "case file"), path.string(), base);
}

}  // namespace seastrip::io
