// The generic registry: keys, parameters, errors.
#include <gtest/gtest.h>

#include "core/registry.hpp"

using namespace geosph;

TEST(Registry, AddCreateAndList) {
  Registry<int, int> r("doubler");
  r.add(
      "twice", [](int x) { return 2 * x; }, {{"factor", "-", 2.0, 0.0, 10.0, "scale", false}},
      "doubles");
  r.add("thrice", [](int x) { return 3 * x; });
  EXPECT_EQ(r.create("twice", 4), 8);
  EXPECT_EQ(r.keys(), (std::vector<std::string>{"thrice", "twice"}));
  EXPECT_EQ(r.entry("twice").params.at(0).name, "factor");
  EXPECT_FALSE(r.entry("twice").params.at(0).required());
  EXPECT_THROW(r.add("twice", [](int x) { return x; }), std::logic_error);
}

TEST(Registry, UnknownKeySuggestsAndListsValidOnes) {
  Registry<int, int> r("doubler");
  r.add("twice", [](int x) { return 2 * x; });
  r.add("thrice", [](int x) { return 3 * x; });
  try {
    r.create("twcie", 1);
    FAIL();
  } catch (const UnknownKeyError& e) {
    EXPECT_STREQ(e.what(), "unknown doubler 'twcie' (did you mean 'twice'?); valid: thrice, twice");
  }
  try {
    r.create("xyzzy-long-name", 1);
    FAIL();
  } catch (const UnknownKeyError& e) {
    EXPECT_STREQ(e.what(), "unknown doubler 'xyzzy-long-name'; valid: thrice, twice");
  }
}

TEST(ParamSpec, TypedKindsSayWhatTheyTake) {
  const auto slip = ParamSpec::choice("slip", {"no_slip", "free_slip"}, "no_slip", "at walls");
  EXPECT_EQ(slip.kind, ParamSpec::Kind::choice);
  EXPECT_FALSE(slip.required());
  EXPECT_EQ(slip.choices, (std::vector<std::string>{"no_slip", "free_slip"}));
  EXPECT_TRUE(ParamSpec::table("law", "a soil model").required());
  EXPECT_TRUE(ParamSpec::vector("at", "m", "D", "a point").required());
  EXPECT_FALSE(ParamSpec::vector("at", "m", "D", "a point", "the whole layer").required());
  EXPECT_TRUE(ParamSpec("k", "m/s").required());
  EXPECT_FALSE(ParamSpec("band", "m", 0.0, 0.0, 1e300, "", false, "dx").required());
}
