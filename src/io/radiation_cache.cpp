#include "seastrip/io/radiation_cache.hpp"

#include <fmt/format.h>


#include "cache_files.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::io {
namespace {

using detail::read_array;
using detail::read_complex_array;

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
void append(std::vector<std::complex<double>>& out, const Complex3& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
}

void write_data(detail::NetcdfWriter& file, const memory::RadiationData& data) {
  const std::size_t n = data.omegas.size();
  detail::PendingArrays arrays(file);
  arrays.add("heading_deg", {1}, {data.heading_deg});
  arrays.add("length_scale", {1}, {data.length_scale});
  arrays.add("water_depth", {1}, {data.water_depth});
  arrays.add("omega", {n}, data.omegas);
  arrays.add("added_mass", {n, 3, 3}, flatten(data.added_mass));
  arrays.add("damping", {n, 3, 3}, flatten(data.damping));
  arrays.add("added_mass_infinite", {3, 3}, flatten({data.added_mass_infinite}));
  arrays.add("side_y", {2}, {data.side_y[0], data.side_y[1]});
  std::vector<std::complex<double>> values;
  for (const auto& sides : data.side_elevation) {
    for (const auto& v : sides) append(values, v);
  }
  arrays.add_complex("side_elevation", {data.side_elevation.size(), 2, 3}, values);
  for (const auto* forces : {&data.excitation, &data.froude_krylov}) {
    values.clear();
    for (const auto& v : *forces) append(values, v);
    arrays.add_complex(forces == &data.excitation ? "excitation" : "froude_krylov", {forces->size(), 3}, values);
  }
  values.clear();
  for (const auto& sides : data.side_diffracted_elevation) values.insert(values.end(), sides.begin(), sides.end());
  arrays.add_complex("side_diffracted_elevation", {data.side_diffracted_elevation.size(), 2}, values);
  arrays.write_and_close("section radiation data");
}

memory::RadiationData read_data(const detail::NetcdfReader& file) {
  memory::RadiationData data;
  data.omegas = read_array(file, "omega", 1);
  for (auto [name, value] : {std::pair{"heading_deg", &data.heading_deg}, std::pair{"length_scale", &data.length_scale},
                             std::pair{"water_depth", &data.water_depth}}) {
    const auto values = read_array(file, name, 1);
    if (values.size() != 1) throw InputError({{file.source(), 0, name, "", "missing"}});
    *value = values.front();
  }
  for (const auto* name : {"added_mass", "damping"}) {
    const auto values = read_array(file, name, 9);
    auto& out = std::string(name) == "added_mass" ? data.added_mass : data.damping;
    for (std::size_t i = 0; i < values.size(); i += 9) out.push_back(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&values[i]));
  }
  const auto infinite = read_array(file, "added_mass_infinite", 9);
  if (infinite.size() == 9) data.added_mass_infinite = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(infinite.data());
  const auto side_y = read_array(file, "side_y", 2);
  if (side_y.size() == 2) data.side_y = {side_y[0], side_y[1]};
  const auto sides = read_complex_array(file, "side_elevation", 6);
  for (std::size_t i = 0; i < sides.size(); i += 6) {
    data.side_elevation.push_back({Eigen::Vector3cd(sides[i], sides[i + 1], sides[i + 2]), Eigen::Vector3cd(sides[i + 3], sides[i + 4], sides[i + 5])});
  }
  for (auto* forces : {&data.excitation, &data.froude_krylov}) {
    const auto values = read_complex_array(file, forces == &data.excitation ? "excitation" : "froude_krylov", 3);
    for (std::size_t i = 0; i < values.size(); i += 3) forces->emplace_back(values[i], values[i + 1], values[i + 2]);
  }
  const auto diffracted = read_complex_array(file, "side_diffracted_elevation", 2);
  for (std::size_t i = 0; i < diffracted.size(); i += 2) data.side_diffracted_elevation.push_back({diffracted[i], diffracted[i + 1]});
  const std::size_t n = data.omegas.size();
  if (data.added_mass.size() != n || data.damping.size() != n) {
    throw InputError({{file.source(), 0, "added_mass, damping", "", "not one per frequency"}});
  }
  return data;
}

}  // namespace

DirectoryRadiationStore::DirectoryRadiationStore(std::filesystem::path directory)
    : files_(std::make_unique<detail::CacheDirectory>(std::move(directory), "section")) {}

DirectoryRadiationStore::~DirectoryRadiationStore() = default;

std::filesystem::path DirectoryRadiationStore::file_of(const std::string& key) const { return files_->file_of(key); }

std::shared_ptr<const memory::RadiationData> DirectoryRadiationStore::load(const std::string& key) {
  auto data = files_->load<memory::RadiationData>(key, "the section was", read_data);
  return data ? std::make_shared<const memory::RadiationData>(std::move(*data)) : nullptr;
}

void DirectoryRadiationStore::save(const std::string& key, const memory::RadiationData& data) {
  files_->save(key, "the radiation data of one 2D section (seastrip simulate --cache)",
              [&](detail::NetcdfWriter& file) { write_data(file, data); });
}

std::vector<std::string> DirectoryRadiationStore::warnings() const { return files_->warnings(); }

}  // namespace seastrip::io
