// Hydrodynamic databases from netCDF files in Capytaine's layout (io/hydrodynamic_database.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numeric>
#include <set>

#include "netcdf_reader.hpp"
#include "seastrip/core/limits.hpp"
#include "seastrip/io/hydrodynamic_database.hpp"
#include "seastrip/io/wamit.hpp"

namespace seastrip::io {
namespace {

using detail::NetcdfReader;
using hydrodb::Matrix6;
using hydrodb::Vector6c;

constexpr std::array<const char*, 6> rigid_body_dofs{"surge", "sway", "heave", "roll", "pitch", "yaw"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The dataset's axes: the frequencies, headings, dof orders and the complex parts.
struct Layout {
  std::string frequency_dimension;
  std::vector<std::size_t> frequency_order;  ///< file indices of the omegas > 0, ascending
  std::optional<std::size_t> zero_frequency, infinite_frequency;
  std::vector<double> omegas;
  std::vector<std::size_t> heading_order;  ///< file indices, ascending heading
  std::vector<double> headings_deg;
  std::array<std::size_t, 6> radiating{}, influenced{};  ///< file index of mode k
  std::size_t real_part = 0, imaginary_part = 1;
};

// File index of each rigid-body mode in the dof coordinate `dimension`.
std::array<std::size_t, 6> dof_order(const NetcdfReader& nc, const std::string& dimension) {
  if (!nc.has_variable(dimension)) throw InputError({{nc.source(), 0, dimension, "", "the dof coordinate is missing"}});
  const auto names = nc.strings(dimension);
  std::array<std::size_t, 6> order{};
  IssueList issues;
  std::vector<bool> found(6, false);
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::string name = lower(names[i]);
    if (const auto prefix = name.rfind("__"); prefix != std::string::npos) name = name.substr(prefix + 2);
    const auto mode = std::find(rigid_body_dofs.begin(), rigid_body_dofs.end(), name);
    if (mode == rigid_body_dofs.end()) {
      issues.add({nc.source(), 0, dimension, names[i], "only the six rigid-body modes Surge..Yaw are supported (one body)"});
      continue;
    }
    const auto k = static_cast<std::size_t>(mode - rigid_body_dofs.begin());
    if (found[k]) issues.add({nc.source(), 0, dimension, names[i], "this mode appears twice"});
    found[k] = true;
    order[k] = i;
  }
  for (std::size_t k = 0; k < 6; ++k) {
    if (!found[k]) issues.add({nc.source(), 0, dimension, rigid_body_dofs[k], "the mode is missing: the database must cover all six"});
  }
  issues.throw_if_any();
  return order;
}

void frequency_axis(const NetcdfReader& nc, Layout& layout) {
  if (!nc.has_variable("omega")) throw InputError({{nc.source(), 0, "omega", "", "the wave frequencies (omega [rad/s]) are missing"}});
  const auto info = nc.info("omega");
  if (info.dimensions.size() != 1) throw InputError({{nc.source(), 0, "omega", "", "must be one-dimensional"}});
  layout.frequency_dimension = info.dimensions.front();
  const auto omegas = nc.doubles("omega");
  if (omegas.size() > limits::frequencies) {
    throw InputError({{nc.source(), 0, "omega", std::to_string(omegas.size()), fmt::format("at most {} frequencies", limits::frequencies)}});
  }
  IssueList issues;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const double w = omegas[i];
    if (w == 0.0) {
      layout.zero_frequency = i;
    } else if (std::isinf(w) && w > 0.0) {
      layout.infinite_frequency = i;
    } else if (w > 0.0) {
      layout.frequency_order.push_back(i);
    } else {
      issues.add({nc.source(), 0, "omega", fmt::format("{}", w), "frequencies must be >= 0 (0 and inf are the limits)"});
    }
  }
  issues.throw_if_any();
  std::sort(layout.frequency_order.begin(), layout.frequency_order.end(), [&](std::size_t a, std::size_t b) { return omegas[a] < omegas[b]; });
  for (std::size_t i : layout.frequency_order) {
    if (!layout.omegas.empty() && omegas[i] == layout.omegas.back()) {
      throw InputError({{nc.source(), 0, "omega", fmt::format("{:g}", omegas[i]), "appears twice"}});
    }
    layout.omegas.push_back(omegas[i]);
  }
}

void heading_axis(const NetcdfReader& nc, Layout& layout) {
  if (!nc.has_variable("wave_direction")) {
    throw InputError({{nc.source(), 0, "wave_direction", "", "the wave headings (wave_direction [rad]) are missing"}});
  }
  const auto directions = nc.doubles("wave_direction");
  if (directions.size() > limits::headings) {
    throw InputError({{nc.source(), 0, "wave_direction", std::to_string(directions.size()), fmt::format("at most {} headings", limits::headings)}});
  }
  // Finite before sorting: a NaN breaks the sort's ordering (found by fuzzing: an endless sort).
  for (double d : directions) {
    if (!std::isfinite(d * 180.0 / pi)) throw InputError({{nc.source(), 0, "wave_direction", fmt::format("{}", d), "must be finite"}});
  }
  layout.heading_order.resize(directions.size());
  std::iota(layout.heading_order.begin(), layout.heading_order.end(), 0);
  std::sort(layout.heading_order.begin(), layout.heading_order.end(), [&](std::size_t a, std::size_t b) { return directions[a] < directions[b]; });
  for (std::size_t i : layout.heading_order) {
    const double deg = directions[i] * 180.0 / pi;
    if (!layout.headings_deg.empty() && deg == layout.headings_deg.back()) {
      throw InputError({{nc.source(), 0, "wave_direction", fmt::format("{:g}", directions[i]), "appears twice"}});
    }
    layout.headings_deg.push_back(deg);
  }
}

void complex_parts(const NetcdfReader& nc, Layout& layout) {
  if (!nc.has_variable("complex")) return;  // [re, im] without labels
  const auto labels = nc.strings("complex");
  const auto re = std::find(labels.begin(), labels.end(), "re"), im = std::find(labels.begin(), labels.end(), "im");
  if (labels.size() != 2 || re == labels.end() || im == labels.end()) {
    throw InputError({{nc.source(), 0, "complex", fmt::format("{}", labels.size()), "the complex coordinate must be [re, im]"}});
  }
  layout.real_part = static_cast<std::size_t>(re - labels.begin());
  layout.imaginary_part = static_cast<std::size_t>(im - labels.begin());
}

// One variable's values, addressed by dimension name.
class Array {
 public:
  // `dimensions` are the ones the caller indexes; `first_of` those whose first value is taken;
  // any other dimension must have one value.
  Array(const NetcdfReader& nc, const std::string& name, const std::set<std::string>& dimensions,
        const std::set<std::string>& first_of = {})
      : source_(nc.source()), info_(nc.info(name)), values_(nc.doubles(name)) {
    for (std::size_t d = 0; d < info_.dimensions.size(); ++d) {
      const auto& dim = info_.dimensions[d];
      if (dimensions.count(dim) == 0 && first_of.count(dim) == 0 && info_.shape[d] != 1) {
        throw InputError({{nc.source(), 0, name, fmt::format("{} has {} values", dim, info_.shape[d]),
                           fmt::format("select one {} before saving (xarray: ds.sel({}=...))", dim, dim)}});
      }
    }
    for (const auto& dim : dimensions) {
      if (std::find(info_.dimensions.begin(), info_.dimensions.end(), dim) == info_.dimensions.end()) {
        throw InputError({{nc.source(), 0, name, "", fmt::format("has no dimension {} (dimensions: {})", dim, fmt::join(info_.dimensions, ", "))}});
      }
    }
  }
  [[nodiscard]] double at(const std::vector<std::pair<std::string, std::size_t>>& index) const {
    std::size_t flat = 0;
    for (std::size_t d = 0; d < info_.dimensions.size(); ++d) {
      std::size_t i = 0;
      for (const auto& [dim, value] : index) {
        if (dim == info_.dimensions[d]) i = value;
      }
      // A hostile or damaged file can give a coordinate more values than the variable's dimension.
      if (i >= info_.shape[d]) {
        throw InputError({{source_, 0, info_.name, fmt::format("{} has {} values", info_.dimensions[d], info_.shape[d]),
                           fmt::format("index {} is out of range: the file's coordinates and this variable disagree", i)}});
      }
      flat = flat * info_.shape[d] + i;
    }
    if (flat >= values_.size()) {
      throw InputError({{source_, 0, info_.name, fmt::format("{} values", values_.size()), "fewer values than its dimensions give"}});
    }
    return values_[flat];
  }

 private:
  std::string source_;
  NetcdfReader::VariableInfo info_;
  std::vector<double> values_;
};

// A [radiating, influenced] matrix at one file frequency index (none: a matrix without one).
Matrix6 radiation_matrix(const Array& a, const Layout& l, std::optional<std::size_t> frequency) {
  Matrix6 m;
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t j = 0; j < 6; ++j) {
      std::vector<std::pair<std::string, std::size_t>> index{{"radiating_dof", l.radiating[j]}, {"influenced_dof", l.influenced[k]}};
      if (frequency) index.emplace_back(l.frequency_dimension, *frequency);
      m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = a.at(index);
    }
  }
  return m;
}

// Forces [frequency, heading] in the database's order, conjugated to exp(+i omega t).
std::vector<Vector6c> forces(const NetcdfReader& nc, const std::string& name, const Layout& l) {
  const Array a(nc, name, {l.frequency_dimension, "wave_direction", "influenced_dof", "complex"});
  std::vector<Vector6c> out;
  for (std::size_t w : l.frequency_order) {
    for (std::size_t h : l.heading_order) {
      Vector6c x;
      for (std::size_t k = 0; k < 6; ++k) {
        std::vector<std::pair<std::string, std::size_t>> index{
            {l.frequency_dimension, w}, {"wave_direction", h}, {"influenced_dof", l.influenced[k]}, {"complex", l.real_part}};
        const double re = a.at(index);
        index.back().second = l.imaginary_part;
        x(static_cast<Eigen::Index>(k)) = {re, -a.at(index)};
      }
      out.push_back(x);
    }
  }
  return out;
}

double scalar(const NetcdfReader& nc, const char* name) {
  if (!nc.has_variable(name)) throw InputError({{nc.source(), 0, name, "", "the scalar is missing (Capytaine writes rho, g and water_depth)"}});
  const auto v = nc.doubles(name);
  if (v.size() != 1) throw InputError({{nc.source(), 0, name, fmt::format("{} values", v.size()), "must be one value"}});
  return v.front();
}

// A [radiating, influenced] matrix without frequency, addressed by name (either order in the file).
std::optional<Matrix6> optional_matrix(const NetcdfReader& nc, const char* name, const Layout& l) {
  if (!nc.has_variable(name)) return std::nullopt;
  const Array a(nc, name, {"radiating_dof", "influenced_dof"});
  Matrix6 m;
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t j = 0; j < 6; ++j) {
      m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
          a.at({{"radiating_dof", l.radiating[j]}, {"influenced_dof", l.influenced[k]}});
    }
  }
  return m;
}

std::string format_of(const NetcdfReader& nc) {
  const auto source = nc.global_text("source");
  if (source && source->rfind("seastrip", 0) == 0) return "seastrip netCDF";
  if (nc.global_text("capytaine_version")) return "Capytaine netCDF";
  return "netCDF, Capytaine's layout";
}

}  // namespace

hydrodb::HydrodynamicDatabase read_netcdf_database(const std::filesystem::path& path) {
  const NetcdfReader nc(path);
  Layout l;
  frequency_axis(nc, l);
  heading_axis(nc, l);
  complex_parts(nc, l);
  l.radiating = dof_order(nc, "radiating_dof");
  l.influenced = dof_order(nc, "influenced_dof");
  hydrodb::HydrodynamicDatabase d;
  d.source = path.string();
  d.format = format_of(nc);
  d.water_density = scalar(nc, "rho");
  d.gravity = scalar(nc, "g");
  if (nc.has_variable("water_depth")) d.water_depth = scalar(nc, "water_depth");
  if (nc.has_variable("forward_speed")) {
    for (double u : nc.doubles("forward_speed")) {
      if (u != 0.0) {
        throw InputError({{nc.source(), 0, "forward_speed", fmt::format("{:g} m/s", u),
                           "a database must be at zero forward speed (seastrip's rao export at speed: use the strips)"}});
      }
    }
  }
  d.omegas = l.omegas;
  d.headings_deg = l.headings_deg;
  const std::set<std::string> matrix_dims{l.frequency_dimension, "radiating_dof", "influenced_dof"};
  const Array added_mass(nc, "added_mass", matrix_dims, {"wave_direction"});
  const Array damping(nc, "radiation_damping", matrix_dims, {"wave_direction"});
  for (std::size_t w : l.frequency_order) {
    d.added_mass.push_back(radiation_matrix(added_mass, l, w));
    d.damping.push_back(radiation_matrix(damping, l, w));
  }
  if (l.infinite_frequency) d.infinite_frequency_added_mass = radiation_matrix(added_mass, l, *l.infinite_frequency);
  if (l.zero_frequency) d.zero_frequency_added_mass = radiation_matrix(added_mass, l, *l.zero_frequency);
  if (!d.infinite_frequency_added_mass) d.infinite_frequency_added_mass = optional_matrix(nc, "infinite_frequency_added_mass", l);
  const bool parts = nc.has_variable("Froude_Krylov_force") && nc.has_variable("diffraction_force");
  if (parts) {
    d.froude_krylov = forces(nc, "Froude_Krylov_force", l);
    d.diffraction = forces(nc, "diffraction_force", l);
  }
  if (nc.has_variable("excitation_force")) {
    d.excitation = forces(nc, "excitation_force", l);
  } else if (parts) {
    for (std::size_t i = 0; i < d.froude_krylov.size(); ++i) d.excitation.push_back(d.froude_krylov[i] + d.diffraction[i]);
  } else {
    throw InputError({{nc.source(), 0, "excitation_force", "", "the exciting forces are missing (excitation_force, or both "
                                                              "Froude_Krylov_force and diffraction_force)"}});
  }
  d.hydrostatic_stiffness = optional_matrix(nc, "hydrostatic_stiffness", l);
  d.inertia_matrix = optional_matrix(nc, "inertia_matrix", l);
  d.validate();
  return d;
}

hydrodb::HydrodynamicDatabase read_hydrodynamic_database(const std::filesystem::path& path, double wamit_ulen, double rho, double g) {
  if (path.extension() == ".nc") return read_netcdf_database(path);
  if (path.extension() == ".1") return read_wamit_database(path, wamit_ulen, rho, g);
  throw InputError({{path.string(), 0, "database", path.filename().string(),
                     "name a WAMIT .1 file (its .3, .3fk, .3sc, .hst beside it) or a netCDF .nc file"}});
}

}  // namespace seastrip::io
