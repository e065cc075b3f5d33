#include "seastrip/core/error.hpp"

#include <gtest/gtest.h>

namespace {

TEST(InputIssue, NamesFileLineFieldValueAndRule) {
  const seastrip::InputIssue issue{"hull.csv", 12, "z", "0.3", "points must lie on or below the waterline"};
  EXPECT_EQ(issue.to_string(), "hull.csv:12: field 'z' = '0.3': points must lie on or below the waterline");
}

TEST(InputIssue, WithoutFieldOrLine) {
  const seastrip::InputIssue issue{"hull.csv", 0, "", "", "cannot open the section file"};
  EXPECT_EQ(issue.to_string(), "hull.csv: cannot open the section file");
}

TEST(IssueList, ThrowsAllIssuesAtOnce) {
  seastrip::IssueList list;
  EXPECT_NO_THROW(list.throw_if_any());
  list.add({"a.csv", 1, "y", "x", "not a number"});
  list.add({"a.csv", 2, "z", "", "missing"});
  try {
    list.throw_if_any();
    FAIL() << "expected InputError";
  } catch (const seastrip::InputError& error) {
    EXPECT_EQ(error.issues().size(), 2u);
    EXPECT_NE(std::string(error.what()).find("a.csv:2"), std::string::npos);
  }
}

}  // namespace
