#include "netcdf_writer.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <stdexcept>

#include "hdf5_diagnostics.hpp"
#include "seastrip/core/version.hpp"

namespace seastrip::io::detail {

NetcdfWriter::NetcdfWriter(const std::filesystem::path& file, std::filesystem::path target)
    : target_(std::move(target)) {
  quiet_hdf5_diagnostics_on_this_thread();
  check(nc_create(file.c_str(), NC_CLOBBER | NC_NETCDF4, &id_), "creating the file");
}

NetcdfWriter::~NetcdfWriter() {
  if (id_ >= 0) nc_close(id_);
}

void NetcdfWriter::check(int status, const std::string& what) const {
  if (status != NC_NOERR) {
    throw std::runtime_error(fmt::format("{}: netCDF error while {}: {}", target_.string(), what, nc_strerror(status)));
  }
}

int NetcdfWriter::dimension(const char* name, std::size_t size) {
  int dim = 0;
  check(nc_def_dim(id_, name, size, &dim), fmt::format("defining dimension {}", name));
  return dim;
}

int NetcdfWriter::variable(const char* name, const std::vector<int>& dimensions) {
  int var = 0;
  check(nc_def_var(id_, name, NC_DOUBLE, static_cast<int>(dimensions.size()), dimensions.data(), &var),
        fmt::format("defining variable {}", name));
  return var;
}

int NetcdfWriter::string_variable(const char* name, const std::vector<int>& dimensions) {
  int var = 0;
  check(nc_def_var(id_, name, NC_STRING, static_cast<int>(dimensions.size()), dimensions.data(), &var),
        fmt::format("defining variable {}", name));
  return var;
}

void NetcdfWriter::text_attribute(int variable, const char* name, const std::string& value) {
  check(nc_put_att_text(id_, variable, name, value.size(), value.c_str()), fmt::format("writing attribute {}", name));
}

void NetcdfWriter::number_attribute(int variable, const char* name, const std::vector<double>& values) {
  check(nc_put_att_double(id_, variable, name, NC_DOUBLE, values.size(), values.data()), fmt::format("writing attribute {}", name));
}

void NetcdfWriter::global_text(const char* name, const std::string& value) { text_attribute(NC_GLOBAL, name, value); }

void NetcdfWriter::provenance(const std::string& what) {
  global_text("Conventions", "CF-1.8");
  global_text("source", version_string());
  global_text("history", version_string() + ": " + what);
}

void NetcdfWriter::end_definitions() { check(nc_enddef(id_), "finishing the header"); }

void NetcdfWriter::put(int variable, const double* values, const std::string& what) {
  check(nc_put_var_double(id_, variable, values), "writing " + what);
}

void NetcdfWriter::put_strings(int variable, const std::vector<std::string>& values, const std::string& what) {
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  check(nc_put_var_string(id_, variable, pointers.data()), "writing " + what);
}

void NetcdfWriter::close() {
  const int id = id_;
  id_ = -1;
  check(nc_close(id), "closing the file");
}

}  // namespace seastrip::io::detail
