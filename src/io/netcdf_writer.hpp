#pragma once
// Private to the io module: a netCDF-4 file being written, with every call checked and the error
// naming the file. Write into AtomicPath::temporary(), then close() and commit().
#include <filesystem>
#include <string>
#include <vector>

namespace seastrip::io::detail {

class NetcdfWriter {
 public:
  /// Creates `file` (clobbering) as netCDF-4 (HDF5; strings allowed); `target` names the result
  /// in error messages.
  NetcdfWriter(const std::filesystem::path& file, std::filesystem::path target);
  ~NetcdfWriter();
  NetcdfWriter(const NetcdfWriter&) = delete;
  NetcdfWriter& operator=(const NetcdfWriter&) = delete;

  int dimension(const char* name, std::size_t size);
  /// A double variable over `dimensions` (none: a scalar).
  int variable(const char* name, const std::vector<int>& dimensions);
  /// A string variable over `dimensions` (coordinate labels).
  int string_variable(const char* name, const std::vector<int>& dimensions);
  void text_attribute(int variable, const char* name, const std::string& value);
  void number_attribute(int variable, const char* name, const std::vector<double>& values);
  void global_text(const char* name, const std::string& value);
  /// The global attributes every seastrip file carries: Conventions (CF-1.8), source (the
  /// version, core/version.hpp) and history ("seastrip 0.2.0 (git ...): `what`"). No time stamp,
  /// so that the same run gives the same file.
  void provenance(const std::string& what);
  void end_definitions();
  void put(int variable, const double* values, const std::string& what);
  void put_strings(int variable, const std::vector<std::string>& values, const std::string& what);
  void close();

 private:
  void check(int status, const std::string& what) const;
  std::filesystem::path target_;
  int id_ = -1;
};

}  // namespace seastrip::io::detail
