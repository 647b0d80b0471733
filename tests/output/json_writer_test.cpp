#include "output/json_writer.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wmr {
namespace {

TEST(JsonWriter, WritesNestedObjectsWithNullForNonFinite) {
  JsonWriter json;
  json.begin_object()
      .text("name", "a \"quoted\"\nline")
      .number("x", 0.1)
      .number("bad", std::numeric_limits<double>::quiet_NaN())
      .begin_object("inner")
      .integer("n", 3)
      .end_object()
      .begin_object("empty")
      .end_object()
      .end_object();
  EXPECT_EQ(json.str(),
            "{\n"
            "  \"name\": \"a \\\"quoted\\\"\\nline\",\n"
            "  \"x\": 0.1,\n"
            "  \"bad\": null,\n"
            "  \"inner\": {\n"
            "    \"n\": 3\n"
            "  },\n"
            "  \"empty\": {}\n"
            "}\n");
}

TEST(JsonQuote, EscapesControlCharacters) { EXPECT_EQ(json_quote("\x01"), "\"\\u0001\""); }

}  // namespace
}  // namespace wmr
