#include "cache_files.hpp"

#include <system_error>

#include "seastrip/core/error.hpp"
#include "seastrip/core/version.hpp"
#include "seastrip/io/sweep_files.hpp"

namespace seastrip::io::detail {

std::string hex(const std::string& bytes) {
  std::string out;
  out.reserve(2 * bytes.size());
  for (unsigned char c : bytes) out += fmt::format("{:02x}", c);
  return out;
}

void PendingArrays::add(const std::string& name, const std::vector<std::size_t>& shape, std::vector<double> values) {
  if (values.empty()) return;
  std::vector<int> dims;
  for (std::size_t d = 0; d < shape.size(); ++d) dims.push_back(file_.dimension((name + "_" + std::to_string(d)).c_str(), shape[d]));
  arrays_.emplace_back(file_.variable(name.c_str(), dims), std::move(values));
}

void PendingArrays::add_complex(const std::string& name, const std::vector<std::size_t>& shape, const std::vector<std::complex<double>>& values) {
  std::vector<double> re, im;
  re.reserve(values.size());
  im.reserve(values.size());
  for (const auto& z : values) {
    re.push_back(z.real());
    im.push_back(z.imag());
  }
  add(name + "_re", shape, std::move(re));
  add(name + "_im", shape, std::move(im));
}

void PendingArrays::add_strings(const std::string& name, std::vector<std::string> values) {
  if (values.empty()) return;
  const int dim = file_.dimension((name + "_0").c_str(), values.size());
  strings_.emplace_back(file_.string_variable(name.c_str(), {dim}), std::move(values));
}

void PendingArrays::write_and_close(const std::string& what) {
  file_.end_definitions();
  for (const auto& [variable, values] : arrays_) file_.put(variable, values.data(), what);
  for (const auto& [variable, values] : strings_) file_.put_strings(variable, values, what);
  file_.close();
}

std::vector<double> read_array(const NetcdfReader& file, const std::string& name, std::size_t per_item) {
  if (!file.has_variable(name)) return {};
  auto values = file.doubles(name);
  if (values.size() % per_item != 0) throw InputError({{file.source(), 0, name, "", "has the wrong shape"}});
  return values;
}

std::vector<std::complex<double>> read_complex_array(const NetcdfReader& file, const std::string& name, std::size_t per_item) {
  const auto re = read_array(file, name + "_re", per_item), im = read_array(file, name + "_im", per_item);
  if (re.size() != im.size()) throw InputError({{file.source(), 0, name, "", "real and imaginary parts differ in size"}});
  std::vector<std::complex<double>> out;
  out.reserve(re.size());
  for (std::size_t i = 0; i < re.size(); ++i) out.emplace_back(re[i], im[i]);
  return out;
}

CacheDirectory::CacheDirectory(std::filesystem::path directory, std::string prefix) : directory_(std::move(directory)), prefix_(std::move(prefix)) {
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error || !std::filesystem::is_directory(directory_)) {
    throw InputError({{"--cache", 0, "directory", directory_.string(),
                       fmt::format("cannot be used as the cache directory ({})", error ? error.message() : "it is not a directory")}});
  }
}

std::filesystem::path CacheDirectory::file_of(const std::string& key) const {
  return directory_ / fmt::format("{}_{}.nc", prefix_, sweep_fingerprint({key, version_string()}));
}

bool CacheDirectory::carries(const NetcdfReader& file, const std::string& key) {
  return file.global_text("seastrip_build") == version_string() && file.global_text("cache_key") == hex(key);
}

std::vector<std::string> CacheDirectory::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

void begin_cache_file(NetcdfWriter& file, const std::string& key, const std::string& provenance) {
  file.provenance(provenance);
  file.global_text("seastrip_build", version_string());
  file.global_text("cache_key", hex(key));
}

}  // namespace seastrip::io::detail
