#include "seastrip/io/hydro2d_case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <toml++/toml.h>

#include "seastrip/core/error.hpp"
#include "seastrip/io/section_csv.hpp"

namespace seastrip::io {
namespace {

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

}  // namespace

Hydro2dCase read_hydro2d_case(const std::filesystem::path& path) {
  const std::string source = path.string();
  toml::table root;
  try {
    root = toml::parse_file(source);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source();
    if (!std::filesystem::exists(path)) {
      throw InputError({{source, 0, "", "", "cannot open the case file (does it exist?)"}});
    }
    throw InputError({{source, static_cast<int>(where.begin.line), "", "",
                       fmt::format("TOML syntax error: {}", error.description())}});
  }
  IssueList issues;
  CaseReader reader(source, issues);
  Hydro2dCase result;
  reader.check_keys(root, "", {"section", "frequencies", "waves", "numerics", "environment", "output"});

  // [section]
  const toml::table* section = reader.subtable(root, "section");
  if (section == nullptr) {
    if (root.get("section") == nullptr) issues.add({source, 0, "section", "", "a [section] table is required"});
  } else {
    reader.check_keys(*section, "section.", {"file", "points", "symmetric"});
    const bool symmetric = reader.boolean(*section, "section.", "symmetric").value_or(false);
    const auto file = reader.string(*section, "section.", "file");
    const toml::node* points = section->get("points");
    if (file && points != nullptr) {
      reader.issue(points, "section.points", "", "give either section.file or section.points, not both");
    } else if (file) {
      std::filesystem::path section_path(*file);
      if (section_path.is_relative()) section_path = path.parent_path() / section_path;
      try {
        result.section = read_section_csv(section_path, symmetric);
      } catch (const InputError& error) {
        for (const auto& i : error.issues()) issues.add(i);
      }
    } else if (points != nullptr) {
      result.section.source = source + " [section.points]";
      result.section.symmetric_half = symmetric;
      const toml::array* array = points->as_array();
      if (array == nullptr) {
        reader.issue(points, "section.points", "", "must be an array of [y, z] pairs");
      } else {
        for (const auto& element : *array) {
          const toml::array* pair = element.as_array();
          const auto y = pair != nullptr && pair->size() == 2 ? (*pair)[0].value<double>() : std::nullopt;
          const auto z = pair != nullptr && pair->size() == 2 ? (*pair)[1].value<double>() : std::nullopt;
          if (!y || !z) {
            reader.issue(&element, "section.points", "", "every point must be a pair [y, z] of numbers");
            continue;
          }
          result.section.points.push_back({*y, *z});
          result.section.source_lines.push_back(static_cast<int>(element.source().begin.line));
        }
      }
    } else {
      issues.add({source, static_cast<int>(section->source().begin.line), "section", "",
                  "give section.file (a y,z CSV) or section.points"});
    }
  }

  // [frequencies]
  if (const toml::table* frequencies = reader.subtable(root, "frequencies")) {
    reader.check_keys(*frequencies, "frequencies.", {"omega", "values"});
    result.omega_range = reader.string(*frequencies, "frequencies.", "omega");
    result.omega_values = reader.numbers(*frequencies, "frequencies.", "values");
    if (result.omega_range && !result.omega_values.empty()) {
      reader.issue(frequencies->get("values"), "frequencies.values", "", "give either omega or values, not both");
    }
    for (double w : result.omega_values) {
      if (!(w > 0.0)) reader.issue(frequencies->get("values"), "frequencies.values", fmt::format("{}", w), "frequencies must be > 0 rad/s");
    }
  }

  // [waves]
  if (const toml::table* waves = reader.subtable(root, "waves")) {
    reader.check_keys(*waves, "waves.", {"heading_deg"});
    result.heading_deg = reader.number(*waves, "waves.", "heading_deg");
  }

  // [numerics]
  if (const toml::table* numerics = reader.subtable(root, "numerics")) {
    reader.check_keys(*numerics, "numerics.", {"panels", "lid", "lid_panels", "richardson"});
    if (const auto panels = reader.integer(*numerics, "numerics.", "panels")) {
      result.options.panelling.panel_count = static_cast<int>(*panels);
    }
    if (const auto lid = reader.boolean(*numerics, "numerics.", "lid")) result.options.remove_irregular_frequencies = *lid;
    if (const auto lid_panels = reader.integer(*numerics, "numerics.", "lid_panels")) {
      result.options.lid_panel_count = static_cast<int>(*lid_panels);
    }
    if (const auto richardson = reader.boolean(*numerics, "numerics.", "richardson")) {
      result.options.richardson_extrapolation = *richardson;
    }
  }

  // [environment]
  if (const toml::table* environment = reader.subtable(root, "environment")) {
    reader.check_keys(*environment, "environment.", {"rho", "g", "reference_point"});
    if (const auto rho = reader.number(*environment, "environment.", "rho")) result.options.water_density = *rho;
    if (const auto g = reader.number(*environment, "environment.", "g")) result.options.gravity = *g;
    const auto reference = reader.numbers(*environment, "environment.", "reference_point");
    if (reference.size() == 2) {
      result.options.reference_point = {reference[0], reference[1]};
    } else if (environment->get("reference_point") != nullptr) {
      reader.issue(environment->get("reference_point"), "environment.reference_point", "", "must be [y, z] in metres");
    }
  }

  // [output]
  if (const toml::table* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", {"files", "elevation_points"});
    if (const toml::node* files = output->get("files")) {
      const toml::array* array = files->as_array();
      if (array == nullptr) {
        reader.issue(files, "output.files", "", "must be an array of file names");
      } else {
        for (const auto& element : *array) {
          if (const auto name = element.value_exact<std::string>()) {
            result.output_files.push_back(*name);
          } else {
            reader.issue(&element, "output.files", "", "every element must be a string");
          }
        }
      }
    }
    result.elevation_points_y = reader.numbers(*output, "output.", "elevation_points");
  }

  try {
    result.options.validate(source);
  } catch (const InputError& error) {
    for (const auto& i : error.issues()) issues.add(i);
  }
  issues.throw_if_any();
  return result;
}

}  // namespace seastrip::io
