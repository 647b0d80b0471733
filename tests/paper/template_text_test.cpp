#include "paper/template_text.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace wmr {
namespace {

std::string error_of(std::string_view text, const TemplateValues& values) {
  try {
    fill_template(text, values, "t.md");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(FillTemplate, ReplacesEveryPlaceholderAndKeepsTheRest) {
  EXPECT_EQ(fill_template("a {{x}} b {{y_2}}{{x}}\n", {{"x", "1"}, {"y_2", "two"}}, "t.md"),
            "a 1 b two1\n");
  EXPECT_EQ(fill_template("no placeholders { } {x}", {}, "t.md"), "no placeholders { } {x}");
  EXPECT_EQ(fill_template("", {}, "t.md"), "");
}

TEST(FillTemplate, PastesValuesWithoutScanningThem) {
  // A value that looks like a placeholder stays as it is: generated text cannot inject one.
  EXPECT_EQ(fill_template("[{{x}}]", {{"x", "{{y}} }}"}}, "t.md"), "[{{y}} }}]");
}

TEST(FillTemplate, NamesTheFileAndLineOfAPlaceholderWithoutAValue) {
  EXPECT_EQ(error_of("one\ntwo {{missing}}\n", {}),
            "t.md:2: no value for the placeholder {{missing}}");
}

TEST(FillTemplate, RefusesAValueThatNoPlaceholderUses) {
  EXPECT_EQ(error_of("{{a}}", {{"a", ""}, {"b", ""}}),
            "t.md: no placeholder {{b}} for the value given");
}

TEST(FillTemplate, RefusesMalformedPlaceholders) {
  EXPECT_EQ(error_of("x\n\n{{Upper}}", {{"Upper", ""}}),
            "t.md:3: a '{{' that opens no {{name}} placeholder");
  EXPECT_EQ(error_of("{{}}", {}), "t.md:1: a '{{' that opens no {{name}} placeholder");
  EXPECT_EQ(error_of("{{open", {}), "t.md:1: a '{{' that opens no {{name}} placeholder");
  EXPECT_EQ(error_of("{{ a }}", {{"a", ""}}), "t.md:1: a '{{' that opens no {{name}} placeholder");
  EXPECT_EQ(error_of("a\nb }} c", {}), "t.md:2: a '}}' that closes nothing");
  EXPECT_EQ(error_of("{{a}} }}", {{"a", ""}}), "t.md:1: a '}}' that closes nothing");
}

}  // namespace
}  // namespace wmr
