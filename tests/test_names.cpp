// Each enum's names, once (turf/names.hpp): every value has one, every name
// reads back as its value, and nothing else reads.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "turf/names.hpp"

namespace turf {
namespace {

template <typename Enum, std::size_t N>
void expect_round_trip(const EnumName<Enum> (&table)[N]) {
  std::set<std::string> names;
  for (const EnumName<Enum>& e : table) {
    EXPECT_STREQ(enum_name(e.value), e.name);
    Enum back{};
    EXPECT_EQ(enum_from_name(e.name, &back), Status::ok) << e.name;
    EXPECT_EQ(back, e.value) << e.name;
    EXPECT_TRUE(names.insert(e.name).second) << "twice: " << e.name;
    for (const char* c = e.name; *c != '\0'; ++c) EXPECT_FALSE(*c >= 'A' && *c <= 'Z') << e.name;
  }
  // Not a name: a prefix, a longer word, another case, empty, null; *out untouched.
  const std::string first = table[0].name;
  for (const std::string& bad : {first.substr(0, first.size() - 1), first + "s", std::string("Thesis"), std::string()}) {
    Enum out = table[N - 1].value;
    EXPECT_EQ(enum_from_name(bad.c_str(), &out), Status::invalid_argument) << bad;
    EXPECT_EQ(out, table[N - 1].value);
  }
  Enum out = table[0].value;
  EXPECT_EQ(enum_from_name(nullptr, &out), Status::invalid_argument);
  EXPECT_EQ(enum_from_name(table[0].name, static_cast<Enum*>(nullptr)), Status::invalid_argument);
  // A value with no name.
  EXPECT_STREQ(enum_name(static_cast<Enum>(200)), "unknown_value");
}

TEST(Names, EveryEnumRoundTrips) {
  expect_round_trip(kCameraKindNames);
  expect_round_trip(kFeatureKindNames);
  expect_round_trip(kPolarityRuleNames);
  expect_round_trip(kEdgePixelRuleNames);
  expect_round_trip(kKindRuleNames);
  expect_round_trip(kPolarityNames);
  expect_round_trip(kLineKindNames);
  expect_round_trip(kTeamNames);
  expect_round_trip(kFootRuleNames);
  expect_round_trip(kResetRuleNames);
  expect_round_trip(kLineChoiceNames);
}

TEST(Names, TheNamesTheFilesAndCommandLinesUse) {
  EXPECT_STREQ(enum_name(CameraKind::thesis), "thesis");
  EXPECT_STREQ(enum_name(LineKind::unknown), "unknown");
  EXPECT_STREQ(enum_name(ResetRule::lenser), "lenser");
  EXPECT_STREQ(enum_name(FootRule::edge), "edge");
  EXPECT_STREQ(enum_name(Team::blue), "blue");
  EXPECT_STREQ(enum_name(Polarity::left), "left");
}

}  // namespace
}  // namespace turf
