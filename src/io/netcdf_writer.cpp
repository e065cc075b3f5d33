#include "netcdf_writer.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <stdexcept>

#include "seastrip/core/version.hpp"

namespace seastrip::io::detail {

NetcdfWriter::NetcdfWriter(const std::filesystem::path& file, std::filesystem::path target)
    : target_(std::move(target)) {
  check(nc_create(file.c_str(), NC_CLOBBER | NC_NETCDF4 | NC_CLASSIC_MODEL, &id_), "creating the file");
}

NetcdfWriter::~NetcdfWriter() {
  if (id_ >= 0) nc_close(id_);
}

void NetcdfWriter::check(int status, const char* what) const {
  if (status != NC_NOERR) {
    throw std::runtime_error(fmt::format("{}: netCDF error while {}: {}", target_.string(), what, nc_strerror(status)));
  }
}

int NetcdfWriter::dimension(const char* name, std::size_t size) {
  int dim = 0;
  check(nc_def_dim(id_, name, size, &dim), "defining dimensions");
  return dim;
}

int NetcdfWriter::variable(const char* name, const std::vector<int>& dimensions, const std::string& units,
                           const std::string& description) {
  int var = 0;
  check(nc_def_var(id_, name, NC_DOUBLE, static_cast<int>(dimensions.size()), dimensions.data(), &var), name);
  text_attribute(var, "units", units);
  text_attribute(var, "long_name", description);
  return var;
}

void NetcdfWriter::text_attribute(int variable, const char* name, const std::string& value) {
  check(nc_put_att_text(id_, variable, name, value.size(), value.c_str()), "writing attributes");
}

void NetcdfWriter::global_text(const char* name, const std::string& value) { text_attribute(NC_GLOBAL, name, value); }

void NetcdfWriter::global_numbers(const char* name, const std::vector<double>& values) {
  check(nc_put_att_double(id_, NC_GLOBAL, name, NC_DOUBLE, values.size(), values.data()), "writing attributes");
}

void NetcdfWriter::global_integers(const char* name, const std::vector<int>& values) {
  check(nc_put_att_int(id_, NC_GLOBAL, name, NC_INT, values.size(), values.data()), "writing attributes");
}

void NetcdfWriter::provenance(const std::string& what) {
  global_text("Conventions", "CF-1.8");
  global_text("source", version_string());
  global_text("history", version_string() + ": " + what);
}

void NetcdfWriter::end_definitions() { check(nc_enddef(id_), "finishing the header"); }

void NetcdfWriter::put(int variable, const double* values, const char* what) {
  check(nc_put_var_double(id_, variable, values), what);
}

void NetcdfWriter::close() {
  const int id = id_;
  id_ = -1;
  check(nc_close(id), "closing the file");
}

}  // namespace seastrip::io::detail
