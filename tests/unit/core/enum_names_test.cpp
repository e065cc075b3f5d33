// The name tables of the user-visible enums (core/enum_names.hpp): every value has one name,
// names are unique, and the names read back to their values; an unknown name reads as nothing.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/scenario/section.hpp"
#include "seastrip/scenario/ship.hpp"

namespace {

using namespace seastrip;

template <class Enum>
void expect_complete_table(int value_count) {
  const auto& table = EnumNames<Enum>::table;
  EXPECT_EQ(static_cast<int>(table.size()), value_count);
  std::set<std::string> names;
  std::set<int> values;
  for (const auto& entry : table) {
    EXPECT_TRUE(names.insert(entry.name).second) << "duplicate name " << entry.name;
    EXPECT_TRUE(values.insert(static_cast<int>(entry.value)).second) << "duplicate value for " << entry.name;
    EXPECT_EQ(parse_enum<Enum>(entry.name), entry.value) << entry.name;
    EXPECT_STREQ(to_string(entry.value), entry.name);
  }
  for (int v = 0; v < value_count; ++v) EXPECT_EQ(values.count(v), 1u) << "value " << v << " has no name";
  EXPECT_FALSE(parse_enum<Enum>("no-such-name").has_value());
  EXPECT_FALSE(parse_enum<Enum>("").has_value());
}

TEST(EnumNames, EveryUserVisibleEnumHasACompleteTable) {
  expect_complete_table<timedomain::RadiationEngine>(2);
  expect_complete_table<timedomain::RestoringModel>(2);
  expect_complete_table<timedomain::FreeSurfaceModel>(3);
  expect_complete_table<timedomain::Integrator>(3);
  expect_complete_table<timedomain::Start>(2);
  expect_complete_table<timedomain::ViscousRollModel>(3);
  expect_complete_table<timedomain::ShipForceModel>(3);
  expect_complete_table<strip::StripOptions::Excitation>(2);
  expect_complete_table<strip::ShipRollDampingModel::Kind>(2);
  expect_complete_table<roll::RollDampingModel::Kind>(3);
  expect_complete_table<waves::SeaSpectrum::Kind>(3);
  expect_complete_table<scenario::WaveKind>(2);
  expect_complete_table<scenario::SectionRollDampingModel>(4);
  expect_complete_table<scenario::SectionSpectrum>(2);
  expect_complete_table<io::HullFormat>(2);
}

TEST(EnumNames, TheRuleForAnUnknownNameListsTheChoices) {
  EXPECT_EQ(enum_choices<timedomain::FreeSurfaceModel>(), R"(must be one of "still", "incident" or "full")");
  EXPECT_EQ(enum_choices<timedomain::Integrator>(), R"(must be one of "rk4", "abm4" or "adaptive")");
}

}  // namespace
