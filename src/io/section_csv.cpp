#include "seastrip/io/section_csv.hpp"

#include "input_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "seastrip/core/error.hpp"
#include "seastrip/core/parse.hpp"

namespace seastrip::io {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  bool pending = false;
  for (char c : line) {
    if (c == ',' || c == ';') {
      fields.push_back(current);
      current.clear();
      pending = false;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (!current.empty()) {
        pending = true;
      }
    } else {
      if (pending) {  // whitespace-separated columns
        fields.push_back(current);
        current.clear();
        pending = false;
      }
      current.push_back(c);
    }
  }
  if (!current.empty() || !fields.empty()) fields.push_back(current);
  return fields;
}

}  // namespace

geometry::SectionInput parse_section_csv(const std::string& text, const std::string& source,
                                         bool symmetric_half) {
  geometry::SectionInput input;
  input.source = source;
  input.symmetric_half = symmetric_half;
  IssueList issues;
  std::istringstream stream(text);
  std::string line;
  int line_number = 0;
  bool header_allowed = true;
  while (std::getline(stream, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto fields = split_fields(line.substr(first));
    double y = 0.0;
    double z = 0.0;
    const bool y_ok = !fields.empty() && parse_number(fields[0], y);
    const bool z_ok = fields.size() >= 2 && parse_number(fields[1], z);
    if (header_allowed && !y_ok && !z_ok) {  // a header of column names
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (fields.size() != 2) {
      issues.add({source, line_number, "columns", fmt::format("{}", fields.size()),
                  "expected exactly two columns y,z"});
      continue;
    }
    if (!y_ok) issues.add({source, line_number, "y", fields[0], "not a number"});
    if (!z_ok) issues.add({source, line_number, "z", fields[1], "not a number"});
    if (y_ok && z_ok) {
      input.points.push_back({y, z});
      input.source_lines.push_back(line_number);
    }
  }
  if (input.points.empty() && issues.empty()) {
    issues.add({source, 0, "", "", "no points found (expected lines 'y,z')"});
  }
  issues.throw_if_any();
  return input;
}

geometry::SectionInput read_section_csv(const std::filesystem::path& path, bool symmetric_half) {
  return parse_section_csv(detail::read_input_file(path, "section file"), path.string(), symmetric_half);
}

}  // namespace seastrip::io
