#pragma once
// Private to the io module: reading TOML case files with every problem collected, each with the
// file, line and key (toml++ keeps the source position of every node).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/io/motions2d_case.hpp"

namespace seastrip::io::detail {

class CaseReader {
 public:
  CaseReader(std::string source, IssueList& issues) : source_(std::move(source)), issues_(issues) {}

  void issue(const toml::node* node, const std::string& key, const std::string& value, const std::string& rule) {
    const int line = node != nullptr ? static_cast<int>(node->source().begin.line) : 0;
    issues_.add({source_, line, key, value, rule});
  }

  // Reports keys of `table` not in `allowed` (typos would otherwise be silently ignored).
  void check_keys(const toml::table& table, const std::string& prefix, const std::set<std::string>& allowed) {
    for (const auto& [key, node] : table) {
      const std::string name(key.str());
      if (allowed.count(name) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        issue(&node, prefix + name, "", fmt::format("unknown key; expected one of: {}", list));
      }
    }
  }

  std::optional<double> number(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    if (const auto value = node->value<double>()) {
      if (!std::isfinite(*value)) {
        issue(node, prefix + key, fmt::format("{}", *value), "must be a finite number");
        return std::nullopt;
      }
      return *value;
    }
    issue(node, prefix + key, "", "must be a number");
    return std::nullopt;
  }

  std::optional<long> integer(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    if (const auto value = node->value_exact<int64_t>()) return static_cast<long>(*value);
    issue(node, prefix + key, "", "must be an integer");
    return std::nullopt;
  }

  std::optional<bool> boolean(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    if (const auto value = node->value_exact<bool>()) return *value;
    issue(node, prefix + key, "", "must be true or false");
    return std::nullopt;
  }

  std::optional<std::string> string(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    if (const auto value = node->value_exact<std::string>()) return *value;
    issue(node, prefix + key, "", "must be a string");
    return std::nullopt;
  }

  std::vector<double> numbers(const toml::table& table, const std::string& prefix, const char* key) {
    std::vector<double> values;
    const toml::node* node = table.get(key);
    if (node == nullptr) return values;
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      issue(node, prefix + key, "", "must be an array of numbers");
      return values;
    }
    for (const auto& element : *array) {
      const auto value = element.value<double>();
      if (!value || !std::isfinite(*value)) {
        issue(&element, prefix + key, "", "every element must be a finite number");
        continue;
      }
      values.push_back(*value);
    }
    return values;
  }

  const toml::table* subtable(const toml::table& root, const char* key) {
    const toml::node* node = root.get(key);
    if (node == nullptr) return nullptr;
    if (const auto* table = node->as_table()) return table;
    issue(node, key, "", "must be a table ([" + std::string(key) + "])");
    return nullptr;
  }

 private:
  std::string source_;
  IssueList& issues_;
};


/// Parses a TOML document (file or text); throws InputError with the line of a syntax error.
toml::table parse_toml(const std::string& text, const std::string& source);
toml::table parse_toml_file(const std::filesystem::path& path);

/// Reads a [section] table (file relative to `base_directory`, or inline points) into `input`.
void read_section_table(CaseReader& reader, IssueList& issues, const toml::table& section, const std::string& source,
                        const std::filesystem::path& base_directory, geometry::SectionInput& input);

/// Reads `omega = "START:STOP:COUNT"` / `values = [...]` of a [frequencies] table.
void read_frequencies_table(CaseReader& reader, const toml::table& frequencies, std::optional<std::string>& range,
                            std::vector<double>& values);

/// Reads [numerics] (panels, lid, lid_panels, richardson and any `extra_keys` the caller reads).
void read_numerics_table(CaseReader& reader, const toml::table& numerics, const std::set<std::string>& extra_keys,
                         bem2d::SolverOptions& options);

/// Reads [environment] (rho, g, reference_point).
void read_environment_table(CaseReader& reader, const toml::table& environment, bem2d::SolverOptions& options);

/// The motions2d case reader on an already parsed document (the simulate2d reader reuses it for
/// the section, body, roll-damping, mooring, environment and numerics tables).
Motions2dCase parse_motions2d_tables(const toml::table& root, const std::string& source,
                                     const std::filesystem::path& base_directory);

/// Reads output.files (an array of file names).
std::vector<std::string> read_output_files(CaseReader& reader, const toml::table& output);

}  // namespace seastrip::io::detail

