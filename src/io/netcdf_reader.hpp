#pragma once
// Private to the io module: a netCDF file opened for reading, with every call checked and the
// error (an InputError: the file is the user's input) naming the file and the variable.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace seastrip::io::detail {

class NetcdfReader {
 public:
  /// Opens `file` (netCDF-3 or netCDF-4); throws InputError when it cannot.
  explicit NetcdfReader(const std::filesystem::path& file);
  ~NetcdfReader();
  NetcdfReader(const NetcdfReader&) = delete;
  NetcdfReader& operator=(const NetcdfReader&) = delete;

  struct VariableInfo {
    std::string name;
    std::vector<std::string> dimensions;
    std::vector<std::size_t> shape;
    int type = 0;  ///< nc_type
  };
  [[nodiscard]] bool has_variable(const std::string& name) const;
  [[nodiscard]] VariableInfo info(const std::string& name) const;
  /// Every value of a numeric variable as double, row-major.
  [[nodiscard]] std::vector<double> doubles(const std::string& name) const;
  /// A 1-D string variable: NC_STRING, or NC_CHAR with the string length as its last dimension.
  [[nodiscard]] std::vector<std::string> strings(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> global_text(const std::string& name) const;
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  [[nodiscard]] int variable_id(const std::string& name) const;
  void check(int status, const std::string& what) const;
  /// The number of values of `v`, each of `value_bytes`, refused (InputError) when the file cannot
  /// hold them: the header's dimension lengths are the file's word, not the bytes it has.
  [[nodiscard]] std::size_t storable_count(const VariableInfo& v, std::size_t value_bytes) const;
  std::string source_;
  std::uintmax_t file_bytes_ = 0;
  bool classic_ = false;  ///< netCDF-3 (CDF-1, -2, -5): values stored uncompressed
  int id_ = -1;
};

}  // namespace seastrip::io::detail
