#include "toml_case_reader.hpp"

#include "input_file.hpp"

#include "seastrip/io/ranges.hpp"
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
  const std::string text = read_input_file(path, "case file");
  return parse_toml(text, path.string());
}

void read_section_table(CaseReader& reader, IssueList& issues, const toml::table& section,
                        const std::filesystem::path& base_directory, geometry::SectionInput& input) {
  const std::string& source = reader.source();
  reader.check_keys(section, "section.", {"file", "points", "symmetric"});
  const bool symmetric = reader.boolean(section, "section.", "symmetric").value_or(false);
  const auto file = reader.string(section, "section.", "file");
  const toml::node* points = section.get("points");
  if (file && points != nullptr) {
    reader.issue(points, "section.points", "", "give either section.file or section.points, not both");
  } else if (file) {
    std::filesystem::path section_path(*file);
    if (section_path.is_relative()) section_path = base_directory / section_path;
    issues.collect([&] { input = read_section_csv(section_path, symmetric); });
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

std::vector<double> read_range_or_values(CaseReader& reader, const toml::table& table, const std::string& prefix,
                                         const char* key, bool positive) {
  const toml::node* node = table.get(key);
  if (node == nullptr || !node->is_string()) return reader.numbers(table, prefix, key);
  const auto text = reader.string(table, prefix, key);
  try {
    return parse_range(*text, prefix + key, positive);
  } catch (const InputError& error) {
    for (const auto& i : error.issues()) reader.issue(node, prefix + key, *text, fmt::format("{} '{}': {}", i.field, i.value, i.rule));
  }
  return {};
}

std::vector<double> read_frequencies_table(CaseReader& reader, const toml::table& frequencies) {
  reader.check_keys(frequencies, "frequencies.", {"omega", "values"});
  if (frequencies.get("omega") != nullptr && frequencies.get("values") != nullptr) {
    reader.issue(frequencies.get("values"), "frequencies.values", "", "give either omega or values, not both");
  }
  if (frequencies.get("omega") != nullptr) return read_range_or_values(reader, frequencies, "frequencies.", "omega", true);
  return reader.numbers(frequencies, "frequencies.", "values");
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
