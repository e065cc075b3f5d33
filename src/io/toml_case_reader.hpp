#pragma once
// Private to the io module: reading TOML case files with every problem collected, each with the
// file, line and key (toml++ keeps the source position of every node).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip::io::detail {

/// Reads the values of a TOML document with every problem collected: types, unknown keys and
/// unknown names here; the values' rules are the scenario's (`validate()`), whose issues name the
/// key and get the key's line from `with_line`.
class CaseReader {
 public:
  CaseReader(std::string source, IssueList& issues) : source_(std::move(source)), issues_(issues) {}

  [[nodiscard]] const std::string& source() const noexcept { return source_; }

  void issue(const toml::node* node, const std::string& key, const std::string& value, const std::string& rule) {
    const int line = node != nullptr ? static_cast<int>(node->source().begin.line) : 0;
    issues_.add({source_, line, key, value, rule});
  }

  /// Remembers where `key` (a full path: "simulation.duration", "sea_states[2].hs") is.
  void remember(const std::string& key, const toml::node* node) {
    if (node != nullptr) lines_.emplace(key, static_cast<int>(node->source().begin.line));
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
    remember(prefix + key, node);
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

  /// A water depth [m]: a number, or `inf` for deep water (the one key where inf has a meaning).
  std::optional<double> water_depth(const toml::table& table, const std::string& prefix) {
    const toml::node* node = table.get("water_depth");
    if (node == nullptr) return std::nullopt;
    remember(prefix + "water_depth", node);
    if (const auto value = node->value<double>(); value && (std::isfinite(*value) || *value > 0.0)) return *value;
    issue(node, prefix + "water_depth", "", "must be a depth in metres, or inf for deep water");
    return std::nullopt;
  }

  std::optional<long> integer(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    remember(prefix + key, node);
    if (const auto value = node->value_exact<int64_t>()) return static_cast<long>(*value);
    issue(node, prefix + key, "", "must be an integer");
    return std::nullopt;
  }

  /// An integer that must fit an int (counts): larger magnitudes are an issue, not a wrap-around.
  std::optional<int> count(const toml::table& table, const std::string& prefix, const char* key) {
    const auto value = integer(table, prefix, key);
    if (!value) return std::nullopt;
    if (*value < -1000000000L || *value > 1000000000L) {
      issue(table.get(key), prefix + key, fmt::format("{}", *value), "is far outside any sensible range");
      return std::nullopt;
    }
    return static_cast<int>(*value);
  }

  std::optional<bool> boolean(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    remember(prefix + key, node);
    if (const auto value = node->value_exact<bool>()) return *value;
    issue(node, prefix + key, "", "must be true or false");
    return std::nullopt;
  }

  std::optional<std::string> string(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node == nullptr) return std::nullopt;
    remember(prefix + key, node);
    if (const auto value = node->value_exact<std::string>()) return *value;
    issue(node, prefix + key, "", "must be a string");
    return std::nullopt;
  }

  /// One of the names of `Enum`'s table (core/enum_names.hpp); an unknown name is an issue.
  template <NamedEnum Enum>
  std::optional<Enum> choice(const toml::table& table, const std::string& prefix, const char* key) {
    const auto text = string(table, prefix, key);
    if (!text) return std::nullopt;
    const auto value = parse_enum<Enum>(*text);
    if (!value) issue(table.get(key), prefix + key, *text, enum_choices<Enum>());
    return value;
  }

  std::vector<double> numbers(const toml::table& table, const std::string& prefix, const char* key) {
    std::vector<double> values;
    const toml::node* node = table.get(key);
    if (node == nullptr) return values;
    remember(prefix + key, node);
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

  /// A number, or a list of numbers.
  std::vector<double> number_or_numbers(const toml::table& table, const std::string& prefix, const char* key) {
    const toml::node* node = table.get(key);
    if (node != nullptr && !node->is_array()) {
      if (const auto single = number(table, prefix, key)) return {*single};
      return {};
    }
    return numbers(table, prefix, key);
  }

  const toml::table* subtable(const toml::table& root, const char* key) {
    const toml::node* node = root.get(key);
    if (node == nullptr) return nullptr;
    remember(key, node);
    if (const auto* table = node->as_table()) return table;
    issue(node, key, "", "must be a table ([" + std::string(key) + "])");
    return nullptr;
  }

  /// The line of the issue's key (or of the nearest enclosing table or entry), when it has none.
  [[nodiscard]] InputIssue with_line(InputIssue issue) const {
    if (issue.line != 0 || issue.source != source_) return issue;
    for (std::string key = issue.field; !key.empty();) {
      if (const auto it = lines_.find(key); it != lines_.end()) {
        issue.line = it->second;
        break;
      }
      const auto cut = key.find_last_of(".[");
      key = cut == std::string::npos ? std::string() : key.substr(0, cut);
    }
    return issue;
  }

  /// Runs `read`, which reads one part of the case ("hull", "section": offsets from a file or
  /// inline); if it reports anything, the part counts as unread (see finish).
  template <class Read>
  void read_part(const std::string& part, Read&& read) {
    const std::size_t before = issues_.issues().size();
    read();
    if (issues_.issues().size() != before) unread_.insert(part);
  }

  /// Adds the issues of the scenario's `validate()` with their lines, then throws everything
  /// found. What the reading already reported is not reported twice: the scenario's complaints
  /// about a key with a reader issue, or about a part that could not be read (its keys, and the
  /// issues its own validation raises under the part's own source, such as the hull file's),
  /// are left out.
  template <class Validate>
  void finish(Validate&& validate) {
    std::set<std::string> reported;
    for (const auto& issue : issues_.issues()) reported.insert(issue.field);
    try {
      validate();
    } catch (const InputError& error) {
      for (const auto& issue : error.issues()) {
        if (reported.count(issue.field) != 0 || unread_.count(top_table(issue.field)) != 0) continue;
        if (!unread_.empty() && issue.source != source_) continue;
        issues_.add(with_line(issue));
      }
    }
    issues_.throw_if_any();
  }

 private:
  static std::string top_table(const std::string& field) { return field.substr(0, field.find_first_of(".[")); }

  std::string source_;
  IssueList& issues_;
  std::map<std::string, int> lines_;
  std::set<std::string> unread_;
};

/// Parses a TOML document (file or text); throws InputError with the line of a syntax error.
toml::table parse_toml(const std::string& text, const std::string& source);
toml::table parse_toml_file(const std::filesystem::path& path);

/// Reads a [section] table (file relative to `base_directory`, or inline points) into `input`.
void read_section_table(CaseReader& reader, IssueList& issues, const toml::table& section,
                        const std::filesystem::path& base_directory, geometry::SectionInput& input);

/// `key = "START:STOP:COUNT"` (io/ranges.hpp) or `key = [...]`; range errors become issues of
/// `prefix + key` with its line.
std::vector<double> read_range_or_values(CaseReader& reader, const toml::table& table, const std::string& prefix,
                                         const char* key, bool positive);

/// Reads `omega = "START:STOP:COUNT"` or `values = [...]` of a [frequencies] table.
std::vector<double> read_frequencies_table(CaseReader& reader, const toml::table& frequencies);

/// Reads output.files (an array of file names).
std::vector<std::string> read_output_files(CaseReader& reader, const toml::table& output);

}  // namespace seastrip::io::detail
