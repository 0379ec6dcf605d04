// summary.json's writer: nested objects laid out at their depth, strings escaped.
#include <gtest/gtest.h>

#include "core/run/io/json.hpp"

using namespace geosph;

TEST(Json, NestedObjectsAtTheirDepthAndControlCharactersEscaped) {
  JsonObject inner, results, summary;
  inner.set("front", 1.5);
  results.set("factor_of_safety", 1.35);
  results.set("at_factor_of_safety", inner);
  summary.set("results", results);
  summary.set("note", std::string("a\tb\n\"c\""));
  EXPECT_EQ(summary.str(),
            "{\n"
            "  \"note\": \"a\\u0009b\\n\\\"c\\\"\",\n"
            "  \"results\": {\n"
            "    \"at_factor_of_safety\": {\n"
            "      \"front\": 1.5\n"
            "    },\n"
            "    \"factor_of_safety\": 1.35\n"
            "  }\n"
            "}");
  JsonObject none;
  none.set("x", NAN);
  EXPECT_EQ(none.str(), "{\n  \"x\": null\n}");
}
