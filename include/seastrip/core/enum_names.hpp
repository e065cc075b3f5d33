#pragma once
/// \file
/// Names of enumerated options, one table per enum, kept next to the enum it names.
///
/// Case files, the command line and every output spell an option the same way, so each enum
/// that a user can choose has exactly one table of (value, name) pairs, declared by
/// specialising `EnumNames` beside the enum:
///
/// ```cpp
/// enum class Engine { convolution, state_space };
/// template <> struct EnumNames<Engine> {
///   static constexpr std::array<EnumName<Engine>, 2> table{{{Engine::convolution, "convolution"},
///                                                           {Engine::state_space, "state-space"}}};
/// };
/// ```
///
/// `to_string(value)` gives the name, `parse_enum<E>(text)` the value (empty for an unknown
/// name: the caller reports it, with `enum_choices<E>()` as the rule). Nothing falls back to a
/// default silently.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace seastrip {

template <class Enum>
struct EnumName {
  Enum value;
  const char* name;
};

/// Specialise with `static constexpr std::array<EnumName<Enum>, N> table`.
template <class Enum>
struct EnumNames;

template <class Enum>
concept NamedEnum = requires { EnumNames<Enum>::table; };

/// The name of `value` (as case files and outputs spell it).
template <NamedEnum Enum>
[[nodiscard]] constexpr const char* to_string(Enum value) {
  for (const auto& entry : EnumNames<Enum>::table) {
    if (entry.value == value) return entry.name;
  }
  return "?";  // unreachable for a complete table (tests/unit/core/enum_names_test.cpp)
}

/// The value named `text`, or empty when no entry has that name.
template <NamedEnum Enum>
[[nodiscard]] constexpr std::optional<Enum> parse_enum(std::string_view text) {
  for (const auto& entry : EnumNames<Enum>::table) {
    if (text == entry.name) return entry.value;
  }
  return std::nullopt;
}

/// The rule for an unknown name: `must be one of "a", "b" or "c"`.
template <NamedEnum Enum>
[[nodiscard]] std::string enum_choices() {
  const auto& table = EnumNames<Enum>::table;
  std::string list = "must be ";
  if (table.size() > 1) list += "one of ";
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0) list += i + 1 == table.size() ? " or " : ", ";
    list += '"';
    list += table[i].name;
    list += '"';
  }
  return list;
}

}  // namespace seastrip
