#include "seastrip/io/hydro2d_case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <toml++/toml.h>

#include "seastrip/core/error.hpp"
#include "seastrip/io/section_csv.hpp"
#include "toml_case_reader.hpp"

namespace seastrip::io {
using detail::CaseReader;
Hydro2dCase read_hydro2d_case(const std::filesystem::path& path) {
  const std::string source = path.string();
  const toml::table root = detail::parse_toml_file(path);
  IssueList issues;
  CaseReader reader(source, issues);
  Hydro2dCase result;
  reader.check_keys(root, "", {"section", "frequencies", "waves", "numerics", "environment", "output"});

  // [section]
  const toml::table* section = reader.subtable(root, "section");
  if (section == nullptr) {
    if (root.get("section") == nullptr) issues.add({source, 0, "section", "", "a [section] table is required"});
  } else {
    detail::read_section_table(reader, issues, *section, source, path.parent_path(), result.section);
  }

  // [frequencies]
  if (const toml::table* frequencies = reader.subtable(root, "frequencies")) {
    detail::read_frequencies_table(reader, *frequencies, result.omega_range, result.omega_values);
  }

  // [waves]
  if (const toml::table* waves = reader.subtable(root, "waves")) {
    reader.check_keys(*waves, "waves.", {"heading_deg"});
    result.heading_deg = reader.number(*waves, "waves.", "heading_deg");
  }

  // [numerics], [environment]
  if (const toml::table* numerics = reader.subtable(root, "numerics")) {
    detail::read_numerics_table(reader, *numerics, {}, result.options);
  }
  if (const toml::table* environment = reader.subtable(root, "environment")) {
    detail::read_environment_table(reader, *environment, result.options);
  }

  // [output]
  if (const toml::table* output = reader.subtable(root, "output")) {
    reader.check_keys(*output, "output.", {"files", "elevation_points"});
    result.output_files = detail::read_output_files(reader, *output);
    result.elevation_points_y = reader.numbers(*output, "output.", "elevation_points");
  }

  issues.collect([&] { result.options.validate(source); });
  issues.throw_if_any();
  return result;
}

}  // namespace seastrip::io
