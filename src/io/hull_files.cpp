#include "seastrip/io/hull_files.hpp"

#include "input_file.hpp"
#include "seastrip/core/limits.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "seastrip/core/error.hpp"
#include "seastrip/core/parse.hpp"

namespace seastrip::io {
namespace {

std::string read_text(const std::filesystem::path& path) { return detail::read_input_file(path, "hull file"); }

std::vector<std::string> split(const std::string& line, bool commas) {
  std::vector<std::string> fields;
  std::string current;
  bool any = false;
  for (char c : line) {
    const bool separator = commas ? (c == ',' || c == ';') : (c == ' ' || c == '\t');
    if (separator) {
      fields.push_back(current);
      current.clear();
      any = true;
    } else if (c != '\r' && !(commas && (c == ' ' || c == '\t'))) {
      current.push_back(c);
    }
  }
  if (!current.empty() || any) fields.push_back(current);
  if (!commas) std::erase(fields, std::string());
  return fields;
}

}  // namespace

geometry::HullInput parse_hull_csv(const std::string& text, const std::string& source, double lpp) {
  geometry::HullInput input;
  input.source = source;
  input.title = source;
  input.length_between_perpendiculars = lpp;
  IssueList issues;
  std::istringstream stream(text);
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(stream, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto fields = split(line.substr(first), true);
    if (!header_seen) {
      header_seen = true;
      if (fields.size() < 4 || fields[0] != "station" || fields[1] != "x" || fields[2] != "y" || fields[3] != "z") {
        issues.add({source, line_number, "header", line.substr(first), "the first line must be the header station,x,y,z"});
        break;
      }
      continue;
    }
    if (fields.size() != 4) {
      issues.add({source, line_number, "row", line.substr(first), "expected 4 columns station,x,y,z"});
      continue;
    }
    double x = 0.0, y = 0.0, z = 0.0;
    bool ok = true;
    for (int c = 1; c < 4; ++c) {
      double& target = c == 1 ? x : (c == 2 ? y : z);
      if (!parse_number(fields[static_cast<std::size_t>(c)], target)) {
        issues.add({source, line_number, c == 1 ? "x" : (c == 2 ? "y" : "z"), fields[static_cast<std::size_t>(c)], "must be a number"});
        ok = false;
      }
    }
    if (!ok) continue;
    const double xyz[3] = {x, y, z};
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(xyz[c])) {
        issues.add({source, line_number, c == 0 ? "x" : (c == 1 ? "y" : "z"), fields[static_cast<std::size_t>(c + 1)], "must be a finite number"});
        ok = false;
      } else if (std::abs(xyz[c]) > limits::coordinate) {
        issues.add({source, line_number, c == 0 ? "x" : (c == 1 ? "y" : "z"), fields[static_cast<std::size_t>(c + 1)],
                    fmt::format("must lie within +/-{:g} m", limits::coordinate)});
        ok = false;
      }
    }
    if (!ok) continue;
    if (input.stations.empty() || input.stations.back().label != fields[0]) {
      if (input.stations.size() >= limits::stations) {
        issues.add({source, line_number, "station", fields[0], fmt::format("at most {} stations", limits::stations)});
        break;
      }
      for (const auto& s : input.stations) {
        if (s.label == fields[0]) {
          issues.add({source, line_number, "station", fields[0],
                      fmt::format("the rows of a station must be consecutive (station first seen on line {})", s.source_line)});
        }
      }
      geometry::HullStation station;
      station.label = fields[0];
      station.x = x;
      station.source_line = line_number;
      input.stations.push_back(station);
    } else if (std::abs(x - input.stations.back().x) > 1e-9 * std::max(1.0, std::abs(x))) {
      issues.add({source, line_number, "x", fields[1],
                  fmt::format("every row of station {} must have the same x ({:g})", fields[0], input.stations.back().x)});
    }
    if (input.stations.back().offsets.size() >= limits::contour_points) {
      issues.add({source, line_number, "row", "", fmt::format("at most {} points per station", limits::contour_points)});
      break;
    }
    input.stations.back().offsets.push_back({y, z});
  }
  if (!header_seen) issues.add({source, 0, "", "", "the file is empty"});
  issues.throw_if_any();
  return input;
}

geometry::HullInput read_hull_csv(const std::filesystem::path& path, double lpp) {
  return parse_hull_csv(read_text(path), path.string(), lpp);
}

geometry::HullInput parse_seaway_hull(const std::string& text, const std::string& source) {
  struct Token {
    std::string text;
    int line;
  };
  std::vector<Token> tokens;
  std::string title;
  {
    std::istringstream stream(text);
    std::string line;
    int line_number = 0;
    while (std::getline(stream, line)) {
      ++line_number;
      if (line_number == 2) {
        title = line;
        while (!title.empty() && (title.back() == '\r' || title.back() == ' ')) title.pop_back();
        continue;
      }
      if (line.find("***") != std::string::npos) break;
      for (auto& field : split(line, false)) tokens.push_back({field, line_number});
    }
  }
  std::size_t next = 0;
  IssueList issues;
  const auto number = [&](const char* what) -> std::optional<double> {
    if (next >= tokens.size()) {
      issues.add({source, tokens.empty() ? 0 : tokens.back().line, what, "", "the file ends early"});
      return std::nullopt;
    }
    const Token& t = tokens[next++];
    double v = 0.0;
    if (!parse_number(t.text, v)) {
      issues.add({source, t.line, what, t.text, "must be a number"});
      return std::nullopt;
    }
    return v;
  };
  const auto fail = [&]() -> geometry::HullInput {
    issues.throw_if_any();
    throw InputError({{source, 0, "", "", "not a SEAWAY offsets file"}});
  };
  if (!number("format number")) return fail();
  const auto depth = number("depth");
  const auto ignored = number("line 3 value 2");
  const auto lpp = number("Lpp");
  const auto aft = number("line 3 value 4");
  const auto intervals = number("number of station intervals");
  if (!depth || !ignored || !lpp || !aft || !intervals) return fail();
  if (*intervals < 2 || *intervals > 1000 || std::floor(*intervals) != *intervals) {
    issues.add({source, tokens[next - 1].line, "number of station intervals", fmt::format("{}", *intervals),
                "must be an integer in 2 ... 1000"});
    return fail();
  }
  const auto n_intervals = static_cast<std::size_t>(*intervals);
  std::vector<double> widths;
  for (std::size_t i = 0; i < n_intervals; ++i) {
    const auto w = number("interval width");
    if (!w) return fail();
    if (!(*w > 0.0)) issues.add({source, tokens[next - 1].line, "interval width", fmt::format("{}", *w), "must be > 0"});
    widths.push_back(*w);
  }
  if (!number("flag")) return fail();
  geometry::HullInput input;
  input.source = source;
  input.title = title;
  input.length_between_perpendiculars = *lpp;
  std::vector<double> station_numbers;
  for (std::size_t s = 0; s <= n_intervals; ++s) {
    const int line = next < tokens.size() ? tokens[next].line : 0;
    const auto station_number = number("station number");
    const auto count = number("number of points - 1");
    const auto value = number("station value");
    if (!station_number || !count || !value) return fail();
    if (*count < 1 || *count > 10000 || std::floor(*count) != *count) {
      issues.add({source, line, "number of points - 1", fmt::format("{}", *count), "must be a positive integer"});
      return fail();
    }
    geometry::HullStation station;
    station.label = fmt::format("station {:g}", *station_number);
    station.source_line = line;
    for (int p = 0; p <= static_cast<int>(*count); ++p) {
      const auto z = number("z");
      const auto y = number("y");
      if (!z || !y) return fail();
      station.offsets.push_back({*y, *z});
    }
    station_numbers.push_back(*station_number);
    input.stations.push_back(std::move(station));
  }
  issues.throw_if_any();
  // Positions from the widths, shifted to match the station numbers on the 0-20 scale.
  const double spacing = *lpp / 20.0;
  std::vector<double> cumulative{0.0};
  for (double w : widths) cumulative.push_back(cumulative.back() + w);
  double shift = 0.0;
  for (std::size_t s = 0; s < cumulative.size(); ++s) shift += station_numbers[s] * spacing - cumulative[s];
  shift /= static_cast<double>(cumulative.size());
  for (std::size_t s = 0; s < cumulative.size(); ++s) {
    input.stations[s].x = cumulative[s] + shift;
    const double mismatch = (input.stations[s].x - station_numbers[s] * spacing) / spacing;
    if (std::abs(mismatch) > 0.1) {
      issues.add({source, input.stations[s].source_line, "station number", fmt::format("{:g}", station_numbers[s]),
                  fmt::format("the interval widths put this station at x = {:.4g} m, {:.2f} stations away from its number",
                              input.stations[s].x, mismatch)});
    }
  }
  issues.throw_if_any();
  return input;
}

geometry::HullInput read_seaway_hull(const std::filesystem::path& path) {
  return parse_seaway_hull(read_text(path), path.string());
}

std::string format_hull_csv(const geometry::Hull& hull) {
  std::string out = "station,x,y,z\n";
  for (const auto& s : hull.stations()) {
    for (const auto& p : s.offsets) out += fmt::format("{},{:.10g},{:.10g},{:.10g}\n", s.label, s.x, p.y, p.z);
  }
  return out;
}

}  // namespace seastrip::io
