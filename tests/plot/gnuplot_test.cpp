#include "plot/gnuplot.hpp"

#include <gtest/gtest.h>

#include "core/process.hpp"
#include "output/output_dir.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

// Strings that would run commands, end a command or break the script if pasted raw.
const std::vector<std::string> kHostile = {
    "b';system('touch PWNED');'",
    "O'Brien",
    "back\\slash\\",
    "two\nlines; system('touch PWNED2')",
    "`touch PWNED3`",
    "$(touch PWNED4)",
    "@macro ; print 'x'",
    "semi;colon",
    "bad \xff\xfe bytes",
    "\"double\" quotes",
};

TEST(GnuplotQuote, DoublesQuotesAndEscapesControlCharacters) {
  EXPECT_EQ(gnuplot_quote("plain"), "'plain'");
  EXPECT_EQ(gnuplot_quote("O'Brien"), "'O''Brien'");
  EXPECT_EQ(gnuplot_quote("trail'"), "'trail'''");
  EXPECT_EQ(gnuplot_quote("'lead"), "\"'\".'lead'");
  EXPECT_EQ(gnuplot_quote("a''b"), "'a'.\"''\".'b'");
  EXPECT_EQ(gnuplot_quote(""), "''");
  EXPECT_EQ(gnuplot_quote("a\nb"), "'a\\nb'");
  EXPECT_EQ(gnuplot_quote("\xff"), "'\xef\xbf\xbd'");
  for (const std::string& text : kHostile) {
    const std::string quoted = gnuplot_quote(text);
    EXPECT_EQ(quoted.find('\n'), std::string::npos) << text;
  }
}

// The proof against gnuplot itself: each quoted string, printed by gnuplot, comes back as the
// text it stands for, and nothing in it ran.
TEST(GnuplotQuote, GnuplotReadsEachStringBackAsDataAndRunsNothing) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  test::TempDir dir;
  std::string script = "set print 'printed.txt'\n";
  for (const std::string& text : kHostile) script += "print " + gnuplot_quote(text) + "\n";
  write_file(dir / "t.gp", script);
  ASSERT_EQ(run_program({"gnuplot", "t.gp"}, dir.path(), dir / "log.txt"), 0)
      << test::read_file(dir / "log.txt");
  const auto printed = test::lines_of(test::read_file(dir / "printed.txt"));
  ASSERT_EQ(printed.size(), kHostile.size());
  EXPECT_EQ(printed[0], "b';system('touch PWNED');'");
  EXPECT_EQ(printed[1], "O'Brien");
  EXPECT_EQ(printed[2], "back\\slash\\");
  EXPECT_EQ(printed[3], "two\\nlines; system('touch PWNED2')");
  EXPECT_EQ(printed[4], "`touch PWNED3`");
  EXPECT_EQ(printed[5], "$(touch PWNED4)");
  EXPECT_EQ(printed[8], "bad \xef\xbf\xbd\xef\xbf\xbd bytes");
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find("PWNED"), std::string::npos);
  }
}

// gnuplot takes a doubled quote for one only after a character that is not a quote: at the
// start of a text, or two in a row, it once ended the string early and broke the script. Every
// text of up to five quotes, letters and double quotes, and some longer ones, read back whole.
TEST(GnuplotQuote, GnuplotReadsQuotesAtTheStartAndInARowBackWhole) {
  if (!find_program("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  std::vector<std::string> texts = {"'quoted'", "k = '' -1 ''", "50% '%d'", "a'.'b", "'''''''"};
  std::vector<std::string> shorter{""};
  for (int length = 1; length <= 5; ++length) {
    std::vector<std::string> longer;
    for (const std::string& text : shorter) {
      for (const char c : {'\'', 'a', '"'}) longer.push_back(text + c);
    }
    texts.insert(texts.end(), longer.begin(), longer.end());
    shorter = std::move(longer);
  }
  test::TempDir dir;
  std::string script = "set print 'printed.txt'\n";
  for (const std::string& text : texts) script += "print " + gnuplot_quote(text) + "\n";
  write_file(dir / "t.gp", script);
  ASSERT_EQ(run_program({"gnuplot", "t.gp"}, dir.path(), dir / "log.txt"), 0)
      << test::read_file(dir / "log.txt");
  EXPECT_EQ(test::lines_of(test::read_file(dir / "printed.txt")), texts);
}

}  // namespace
}  // namespace wmr
