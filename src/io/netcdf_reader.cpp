#include "netcdf_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <netcdf.h>

#include <algorithm>

#include "hdf5_diagnostics.hpp"
#include "input_file.hpp"
#include "netcdf_header_check.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::io::detail {

NetcdfReader::NetcdfReader(const std::filesystem::path& file) : source_(file.string()) {
  check_input_file(file, "netCDF file");
  file_bytes_ = std::filesystem::file_size(file);
  classic_ = check_netcdf_classic_header(file, file_bytes_);
  quiet_hdf5_diagnostics_on_this_thread();
  const int status = nc_open(file.c_str(), NC_NOWRITE, &id_);
  if (status != NC_NOERR) {
    id_ = -1;
    throw InputError({{source_, 0, "", "", fmt::format("cannot open as netCDF: {}", nc_strerror(status))}});
  }
}

NetcdfReader::~NetcdfReader() {
  if (id_ >= 0) nc_close(id_);
}

void NetcdfReader::check(int status, const std::string& what) const {
  if (status != NC_NOERR) throw InputError({{source_, 0, what, "", fmt::format("netCDF error: {}", nc_strerror(status))}});
}

bool NetcdfReader::has_variable(const std::string& name) const {
  int var = 0;
  return nc_inq_varid(id_, name.c_str(), &var) == NC_NOERR;
}

int NetcdfReader::variable_id(const std::string& name) const {
  int var = 0;
  if (nc_inq_varid(id_, name.c_str(), &var) != NC_NOERR) {
    throw InputError({{source_, 0, name, "", "the file has no variable of this name"}});
  }
  return var;
}

NetcdfReader::VariableInfo NetcdfReader::info(const std::string& name) const {
  const int var = variable_id(name);
  VariableInfo v;
  v.name = name;
  int rank = 0;
  check(nc_inq_varndims(id_, var, &rank), name);
  std::vector<int> dims(static_cast<std::size_t>(rank));
  nc_type type = NC_NAT;
  check(nc_inq_var(id_, var, nullptr, &type, nullptr, dims.data(), nullptr), name);
  v.type = type;
  for (int d : dims) {
    char dim_name[NC_MAX_NAME + 1] = {};
    std::size_t length = 0;
    check(nc_inq_dim(id_, d, dim_name, &length), name);
    v.dimensions.emplace_back(dim_name);
    v.shape.push_back(length);
  }
  return v;
}

// Found by fuzzing: a 1,297-byte file whose header declares 620,756,998 names of 5 characters
// made the reader allocate 3.1 GB before the library could say the values are not there. A classic file stores its
// values uncompressed, so they cannot outnumber its bytes; a netCDF-4 file's deflate filter packs
// at most 1032 bytes into one (zlib technical details, "Maximum compression factor").
std::size_t NetcdfReader::storable_count(const VariableInfo& v, std::size_t value_bytes) const {
  const std::uintmax_t packing = classic_ ? 1 : 1032;
  const std::uintmax_t limit = file_bytes_ * packing / value_bytes;
  std::uintmax_t count = 1;
  for (std::size_t length : v.shape) {
    if (length != 0 && count > limit / length) {
      throw InputError({{source_, 0, v.name, fmt::format("{} values", fmt::join(v.shape, " x ")),
                         fmt::format("a file of {} bytes cannot hold so many values", file_bytes_)}});
    }
    count *= length;
  }
  return static_cast<std::size_t>(count);
}

std::vector<double> NetcdfReader::doubles(const std::string& name) const {
  const auto v = info(name);
  if (v.type == NC_CHAR || v.type == NC_STRING) throw InputError({{source_, 0, name, "", "must be numeric, not text"}});
  std::size_t value_bytes = 0;
  check(nc_inq_type(id_, v.type, nullptr, &value_bytes), name);
  const std::size_t count = storable_count(v, std::max<std::size_t>(value_bytes, 1));
  std::vector<double> values(count);
  if (count > 0) check(nc_get_var_double(id_, variable_id(name), values.data()), name);
  return values;
}

std::vector<std::string> NetcdfReader::strings(const std::string& name) const {
  const auto v = info(name);
  const int var = variable_id(name);
  std::vector<std::string> out;
  if (v.type == NC_STRING && v.shape.size() == 1) {
    std::vector<char*> values(storable_count(v, 1), nullptr);
    check(nc_get_var_string(id_, var, values.data()), name);
    for (char* s : values) out.emplace_back(s != nullptr ? s : "");
    nc_free_string(values.size(), values.data());
    return out;
  }
  if (v.type == NC_CHAR && v.shape.size() == 2) {
    std::vector<char> chars(storable_count(v, 1));
    check(nc_get_var_text(id_, var, chars.data()), name);
    for (std::size_t i = 0; i < v.shape[0]; ++i) {
      std::string s(chars.data() + i * v.shape[1], v.shape[1]);
      s.erase(s.find_last_not_of(std::string(" \0", 2)) + 1);
      out.push_back(s);
    }
    return out;
  }
  throw InputError({{source_, 0, name, "", "must be a list of names (netCDF strings, or characters)"}});
}

std::optional<std::string> NetcdfReader::global_text(const std::string& name) const {
  nc_type type = NC_NAT;
  std::size_t length = 0;
  if (nc_inq_att(id_, NC_GLOBAL, name.c_str(), &type, &length) != NC_NOERR || type != NC_CHAR) return std::nullopt;
  std::string text(length, '\0');
  check(nc_get_att_text(id_, NC_GLOBAL, name.c_str(), text.data()), name);
  return text;
}

}  // namespace seastrip::io::detail
