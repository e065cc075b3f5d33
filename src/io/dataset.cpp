// The generic layout of results (io/dataset.hpp) and its netCDF writer.
#include "seastrip/io/dataset.hpp"

#include <fmt/format.h>

#include <map>
#include <stdexcept>

#include "netcdf_writer.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

void write_attributes(detail::NetcdfWriter& nc, int variable, const Attributes& attributes) {
  for (const auto& [name, value] : attributes) {
    if (const auto* text = std::get_if<std::string>(&value)) {
      nc.text_attribute(variable, name.c_str(), *text);
    } else if (const auto* number = std::get_if<double>(&value)) {
      nc.number_attribute(variable, name.c_str(), {*number});
    } else {
      nc.number_attribute(variable, name.c_str(), std::get<std::vector<double>>(value));
    }
  }
}

}  // namespace

const Variable& Dataset::variable(const std::string& name) const {
  for (const auto& v : variables) {
    if (v.name == name) return v;
  }
  throw std::out_of_range("dataset has no variable " + name);
}

void Dataset::check() const {
  std::map<std::string, std::size_t> sizes;
  for (const auto& c : coordinates) {
    if (!c.labels.empty() && !c.values.empty()) throw std::logic_error("coordinate " + c.name + " has values and labels");
    sizes[c.name] = c.size();
  }
  for (const auto& v : variables) {
    std::size_t count = 1;
    for (const auto& d : v.dimensions) {
      const auto it = sizes.find(d);
      if (it == sizes.end()) throw std::logic_error(fmt::format("variable {}: no coordinate {}", v.name, d));
      count *= it->second;
    }
    if (v.real.size() != count || (v.is_complex() && v.imaginary.size() != count)) {
      throw std::logic_error(fmt::format("variable {}: {} values for {} cells", v.name, v.real.size(), count));
    }
  }
}

void write_netcdf(const std::filesystem::path& path, const Dataset& dataset) {
  dataset.check();
  AtomicPath atomic(path);
  detail::NetcdfWriter nc(atomic.temporary(), path);
  std::map<std::string, int> dims;
  bool any_complex = false;
  for (const auto& v : dataset.variables) any_complex |= v.is_complex();
  if (any_complex) dims["complex"] = nc.dimension("complex", 2);
  for (const auto& c : dataset.coordinates) dims[c.name] = nc.dimension(c.name.c_str(), c.size());
  std::string scalar_coordinates;
  for (const auto& v : dataset.variables) {
    if (v.scalar_coordinate) scalar_coordinates += (scalar_coordinates.empty() ? "" : " ") + v.name;
  }
  // Coordinate variables, then the data (complex: the leading `complex` dimension, re then im).
  const int complex_var = any_complex ? nc.string_variable("complex", {dims["complex"]}) : -1;
  std::vector<int> coordinate_vars;
  for (const auto& c : dataset.coordinates) {
    const int id = c.labels.empty() ? nc.variable(c.name.c_str(), {dims[c.name]}) : nc.string_variable(c.name.c_str(), {dims[c.name]});
    write_attributes(nc, id, c.attributes);
    coordinate_vars.push_back(id);
  }
  std::vector<int> data_vars;
  for (const auto& v : dataset.variables) {
    std::vector<int> ids;
    if (v.is_complex()) ids.push_back(dims["complex"]);
    for (const auto& d : v.dimensions) ids.push_back(dims[d]);
    const int id = nc.variable(v.name.c_str(), ids);
    write_attributes(nc, id, v.attributes);
    if (!v.scalar_coordinate && !scalar_coordinates.empty()) nc.text_attribute(id, "coordinates", scalar_coordinates);
    data_vars.push_back(id);
  }
  write_attributes(nc, -1 /* NC_GLOBAL */, dataset.attributes);
  nc.end_definitions();
  if (any_complex) nc.put_strings(complex_var, {"re", "im"}, "complex");
  for (std::size_t i = 0; i < dataset.coordinates.size(); ++i) {
    const auto& c = dataset.coordinates[i];
    if (c.labels.empty()) {
      nc.put(coordinate_vars[i], c.values.data(), c.name);
    } else {
      nc.put_strings(coordinate_vars[i], c.labels, c.name);
    }
  }
  for (std::size_t i = 0; i < dataset.variables.size(); ++i) {
    const auto& v = dataset.variables[i];
    if (!v.is_complex()) {
      nc.put(data_vars[i], v.real.data(), v.name);
      continue;
    }
    std::vector<double> both(v.real);
    both.insert(both.end(), v.imaginary.begin(), v.imaginary.end());
    nc.put(data_vars[i], both.data(), v.name);
  }
  nc.close();
  atomic.commit();
}

}  // namespace seastrip::io
