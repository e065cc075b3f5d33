#include "seastrip/io/radiation_cache.hpp"

#include <fmt/format.h>

#include <system_error>

#include "netcdf_reader.hpp"
#include "netcdf_writer.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/version.hpp"
#include "seastrip/io/atomic_file.hpp"
#include "seastrip/io/sweep_files.hpp"

namespace seastrip::io {
namespace {

std::string hex(const std::string& bytes) {
  std::string out;
  out.reserve(2 * bytes.size());
  for (unsigned char c : bytes) out += fmt::format("{:02x}", c);
  return out;
}

// The arrays of RadiationData are written as flat row-major doubles (complex ones as _re and _im
// variables), each with its own dimensions; read_data undoes write_data variable by variable.
std::vector<double> flatten(const std::vector<Eigen::Matrix3d>& items) {
  std::vector<double> out;
  for (const auto& m : items) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
    }
  }
  return out;
}

template <class Complex3>
void append_parts(std::vector<double>& re, std::vector<double>& im, const Complex3& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    re.push_back(v(i).real());
    im.push_back(v(i).imag());
  }
}

void write_array(detail::NetcdfWriter& file, std::vector<std::pair<int, std::vector<double>>>& pending, const std::string& name,
                 const std::vector<std::size_t>& shape, std::vector<double> values) {
  if (values.empty()) return;  // a zero-length dimension would be netCDF's unlimited one
  std::vector<int> dims;
  for (std::size_t d = 0; d < shape.size(); ++d) dims.push_back(file.dimension((name + "_" + std::to_string(d)).c_str(), shape[d]));
  pending.emplace_back(file.variable(name.c_str(), dims), std::move(values));
}

void write_data(const std::filesystem::path& temporary, const std::filesystem::path& target, const std::string& key,
                const memory::RadiationData& data) {
  detail::NetcdfWriter file(temporary, target);
  file.provenance("the radiation data of one 2D section (seastrip simulate --cache)");
  file.global_text("seastrip_build", version_string());
  file.global_text("section_key", hex(key));
  const std::size_t n = data.omegas.size();
  std::vector<std::pair<int, std::vector<double>>> pending;
  write_array(file, pending, "heading_deg", {1}, {data.heading_deg});
  write_array(file, pending, "length_scale", {1}, {data.length_scale});
  write_array(file, pending, "water_depth", {1}, {data.water_depth});
  write_array(file, pending, "omega", {n}, data.omegas);
  write_array(file, pending, "added_mass", {n, 3, 3}, flatten(data.added_mass));
  write_array(file, pending, "damping", {n, 3, 3}, flatten(data.damping));
  write_array(file, pending, "added_mass_infinite", {3, 3}, flatten({data.added_mass_infinite}));
  write_array(file, pending, "side_y", {2}, {data.side_y[0], data.side_y[1]});
  std::vector<double> re, im;
  for (const auto& sides : data.side_elevation) {
    for (const auto& v : sides) append_parts(re, im, v);
  }
  write_array(file, pending, "side_elevation_re", {data.side_elevation.size(), 2, 3}, re);
  write_array(file, pending, "side_elevation_im", {data.side_elevation.size(), 2, 3}, im);
  for (const auto* forces : {&data.excitation, &data.froude_krylov}) {
    re.clear();
    im.clear();
    for (const auto& v : *forces) append_parts(re, im, v);
    const std::string name = forces == &data.excitation ? "excitation" : "froude_krylov";
    write_array(file, pending, name + "_re", {forces->size(), 3}, re);
    write_array(file, pending, name + "_im", {forces->size(), 3}, im);
  }
  re.clear();
  im.clear();
  for (const auto& sides : data.side_diffracted_elevation) {
    for (const auto& z : sides) {
      re.push_back(z.real());
      im.push_back(z.imag());
    }
  }
  write_array(file, pending, "side_diffracted_elevation_re", {data.side_diffracted_elevation.size(), 2}, re);
  write_array(file, pending, "side_diffracted_elevation_im", {data.side_diffracted_elevation.size(), 2}, im);
  file.end_definitions();
  for (const auto& [variable, values] : pending) file.put(variable, values.data(), "section radiation data");
  file.close();
}

// `name`'s values in items of `per_item` doubles (none when the file has no such variable).
std::vector<double> read_array(const detail::NetcdfReader& file, const std::string& name, std::size_t per_item) {
  if (!file.has_variable(name)) return {};
  auto values = file.doubles(name);
  if (values.size() % per_item != 0) throw InputError({{file.source(), 0, name, "", "has the wrong shape"}});
  return values;
}

std::shared_ptr<const memory::RadiationData> read_data(const detail::NetcdfReader& file) {
  auto data = std::make_shared<memory::RadiationData>();
  data->omegas = read_array(file, "omega", 1);
  for (auto [name, value] : {std::pair{"heading_deg", &data->heading_deg}, std::pair{"length_scale", &data->length_scale},
                             std::pair{"water_depth", &data->water_depth}}) {
    const auto values = read_array(file, name, 1);
    if (values.size() != 1) throw InputError({{file.source(), 0, name, "", "missing"}});
    *value = values.front();
  }
  for (const auto* name : {"added_mass", "damping"}) {
    const auto values = read_array(file, name, 9);
    auto& out = std::string(name) == "added_mass" ? data->added_mass : data->damping;
    for (std::size_t i = 0; i < values.size(); i += 9) out.push_back(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&values[i]));
  }
  const auto infinite = read_array(file, "added_mass_infinite", 9);
  if (infinite.size() == 9) data->added_mass_infinite = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(infinite.data());
  const auto side_y = read_array(file, "side_y", 2);
  if (side_y.size() == 2) data->side_y = {side_y[0], side_y[1]};
  const auto complex_items = [&](const std::string& name, std::size_t per_item) {
    const auto re = read_array(file, name + "_re", per_item), im = read_array(file, name + "_im", per_item);
    if (re.size() != im.size()) throw InputError({{file.source(), 0, name, "", "real and imaginary parts differ in size"}});
    std::vector<std::complex<double>> out;
    for (std::size_t i = 0; i < re.size(); ++i) out.emplace_back(re[i], im[i]);
    return out;
  };
  const auto sides = complex_items("side_elevation", 6);
  for (std::size_t i = 0; i < sides.size(); i += 6) {
    data->side_elevation.push_back({Eigen::Vector3cd(sides[i], sides[i + 1], sides[i + 2]), Eigen::Vector3cd(sides[i + 3], sides[i + 4], sides[i + 5])});
  }
  for (auto* forces : {&data->excitation, &data->froude_krylov}) {
    const auto values = complex_items(forces == &data->excitation ? "excitation" : "froude_krylov", 3);
    for (std::size_t i = 0; i < values.size(); i += 3) forces->emplace_back(values[i], values[i + 1], values[i + 2]);
  }
  const auto diffracted = complex_items("side_diffracted_elevation", 2);
  for (std::size_t i = 0; i < diffracted.size(); i += 2) data->side_diffracted_elevation.push_back({diffracted[i], diffracted[i + 1]});
  const std::size_t n = data->omegas.size();
  if (data->added_mass.size() != n || data->damping.size() != n) {
    throw InputError({{file.source(), 0, "added_mass, damping", "", "not one per frequency"}});
  }
  return data;
}

}  // namespace

DirectoryRadiationStore::DirectoryRadiationStore(std::filesystem::path directory) : directory_(std::move(directory)) {
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error || !std::filesystem::is_directory(directory_)) {
    throw InputError({{"--cache", 0, "directory", directory_.string(),
                       fmt::format("cannot be used as the cache directory ({})", error ? error.message() : "it is not a directory")}});
  }
}

std::filesystem::path DirectoryRadiationStore::file_of(const std::string& key) const {
  return directory_ / fmt::format("section_{}.nc", sweep_fingerprint({key, version_string()}));
}

std::shared_ptr<const memory::RadiationData> DirectoryRadiationStore::load(const std::string& key) {
  const auto path = file_of(key);
  std::lock_guard lock(mutex_);
  if (!std::filesystem::exists(path)) return nullptr;
  try {
    const detail::NetcdfReader file(path);
    // Another build, or (a hash collision) another section: not ours to use; save() replaces it.
    if (file.global_text("seastrip_build") != version_string() || file.global_text("section_key") != hex(key)) return nullptr;
    return read_data(file);
  } catch (const std::exception& e) {
    warnings_.push_back(fmt::format("cache file {} could not be read ({}); the section was solved again", path.string(), e.what()));
    return nullptr;
  }
}

void DirectoryRadiationStore::save(const std::string& key, const memory::RadiationData& data) {
  const auto path = file_of(key);
  std::lock_guard lock(mutex_);
  try {
    AtomicPath target(path);
    write_data(target.temporary(), path, key, data);
    target.commit();
  } catch (const std::exception& e) {
    warnings_.push_back(fmt::format("cache file {} could not be written ({})", path.string(), e.what()));
  }
}

std::vector<std::string> DirectoryRadiationStore::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

}  // namespace seastrip::io
