#include "toml_case_reader.hpp"

#include "seastrip/io/section_csv.hpp"

namespace seastrip::io::detail {

namespace {
toml::table parse(const std::function<toml::table()>& parser, const std::string& source, bool missing_file) {
  try {
    return parser();
  } catch (const toml::parse_error& error) {
    if (missing_file) throw InputError({{source, 0, "", "", "cannot open the case file (does it exist?)"}});
    throw InputError({{source, static_cast<int>(error.source().begin.line), "", "",
                       fmt::format("TOML syntax error: {}", error.description())}});
  }
}
}  // namespace

toml::table parse_toml(const std::string& text, const std::string& source) {
  return parse([&] { return toml::parse(text, source); }, source, false);
}

toml::table parse_toml_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  return parse([&] { return toml::parse_file(source); }, source, !std::filesystem::exists(path));
}

void read_section_table(CaseReader& reader, IssueList& issues, const toml::table& section, const std::string& source,
                        const std::filesystem::path& base_directory, geometry::SectionInput& input) {
  reader.check_keys(section, "section.", {"file", "points", "symmetric"});
  const bool symmetric = reader.boolean(section, "section.", "symmetric").value_or(false);
  const auto file = reader.string(section, "section.", "file");
  const toml::node* points = section.get("points");
  if (file && points != nullptr) {
    reader.issue(points, "section.points", "", "give either section.file or section.points, not both");
  } else if (file) {
    std::filesystem::path section_path(*file);
    if (section_path.is_relative()) section_path = base_directory / section_path;
    try {
      input = read_section_csv(section_path, symmetric);
    } catch (const InputError& error) {
      for (const auto& i : error.issues()) issues.add(i);
    }
  } else if (points != nullptr) {
    input.source = source + " [section.points]";
    input.symmetric_half = symmetric;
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
        input.points.push_back({*y, *z});
        input.source_lines.push_back(static_cast<int>(element.source().begin.line));
      }
    }
  } else {
    issues.add({source, static_cast<int>(section.source().begin.line), "section", "",
                "give section.file (a y,z CSV) or section.points"});
  }
}

void read_frequencies_table(CaseReader& reader, const toml::table& frequencies, std::optional<std::string>& range,
                            std::vector<double>& values) {
  reader.check_keys(frequencies, "frequencies.", {"omega", "values"});
  range = reader.string(frequencies, "frequencies.", "omega");
  values = reader.numbers(frequencies, "frequencies.", "values");
  if (range && !values.empty()) {
    reader.issue(frequencies.get("values"), "frequencies.values", "", "give either omega or values, not both");
  }
  for (double w : values) {
    if (!(w > 0.0)) {
      reader.issue(frequencies.get("values"), "frequencies.values", fmt::format("{}", w), "frequencies must be > 0 rad/s");
    }
  }
}

void read_numerics_table(CaseReader& reader, const toml::table& numerics, const std::set<std::string>& extra_keys,
                         bem2d::SolverOptions& options) {
  std::set<std::string> allowed{"panels", "lid", "lid_panels", "richardson"};
  allowed.insert(extra_keys.begin(), extra_keys.end());
  reader.check_keys(numerics, "numerics.", allowed);
  if (const auto panels = reader.integer(numerics, "numerics.", "panels")) {
    options.panelling.panel_count = static_cast<int>(*panels);
  }
  if (const auto lid = reader.boolean(numerics, "numerics.", "lid")) options.remove_irregular_frequencies = *lid;
  if (const auto lid_panels = reader.integer(numerics, "numerics.", "lid_panels")) {
    options.lid_panel_count = static_cast<int>(*lid_panels);
  }
  if (const auto richardson = reader.boolean(numerics, "numerics.", "richardson")) {
    options.richardson_extrapolation = *richardson;
  }
}

void read_environment_table(CaseReader& reader, const toml::table& environment, bem2d::SolverOptions& options) {
  reader.check_keys(environment, "environment.", {"rho", "g", "reference_point"});
  if (const auto rho = reader.number(environment, "environment.", "rho")) options.water_density = *rho;
  if (const auto g = reader.number(environment, "environment.", "g")) options.gravity = *g;
  const auto reference = reader.numbers(environment, "environment.", "reference_point");
  if (reference.size() == 2) {
    options.reference_point = {reference[0], reference[1]};
  } else if (environment.get("reference_point") != nullptr) {
    reader.issue(environment.get("reference_point"), "environment.reference_point", "", "must be [y, z] in metres");
  }
}

std::vector<std::string> read_output_files(CaseReader& reader, const toml::table& output) {
  std::vector<std::string> names;
  const toml::node* files = output.get("files");
  if (files == nullptr) return names;
  const toml::array* array = files->as_array();
  if (array == nullptr) {
    reader.issue(files, "output.files", "", "must be an array of file names");
    return names;
  }
  for (const auto& element : *array) {
    if (const auto name = element.value_exact<std::string>()) {
      names.push_back(*name);
    } else {
      reader.issue(&element, "output.files", "", "every element must be a string");
    }
  }
  return names;
}

}  // namespace seastrip::io::detail
