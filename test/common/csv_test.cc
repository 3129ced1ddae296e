// The CSV writer: fields quoted as RFC 4180 asks and only then, numbers that
// read back as themselves, a value never measured as an empty field.
#include "common/csv.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace spatula {
namespace {

TEST(CsvFieldTest, PlainTextStaysAsItIs) {
  EXPECT_EQ(CsvField("go_to"), "go_to");
  EXPECT_EQ(CsvField(""), "");
  EXPECT_EQ(CsvField("fell off the blade"), "fell off the blade");
  EXPECT_EQ(CsvField("it's 'quoted'"), "it's 'quoted'");
}

TEST(CsvFieldTest, CommasQuotesAndLineBreaksAreQuoted) {
  EXPECT_EQ(CsvField("planning failed: 3, then 4"), "\"planning failed: 3, then 4\"");
  EXPECT_EQ(CsvField("the \"flip\" b2"), "\"the \"\"flip\"\" b2\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(CsvField("\""), "\"\"\"\"");
}

TEST(CsvNumberTest, NumbersReadBackAndNaNIsEmpty) {
  EXPECT_EQ(CsvNumber(0.641), "0.641");
  EXPECT_EQ(CsvNumber(-0.33), "-0.33");
  EXPECT_EQ(CsvNumber(95), "95");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(CsvNumber(third)), third);
  EXPECT_EQ(CsvNumber(std::nan("")), "");
  EXPECT_EQ(CsvNumber(std::numeric_limits<double>::infinity()), "");
}

TEST(CsvWriterTest, RowsAreJoinedByCommasAndEndedByLineFeeds) {
  CsvWriter csv({"shift", "message", "side1_s"});
  csv.Row({"0", "flipped b1, b2", CsvNumber(std::nan(""))});
  csv.Row({"1", "say \"cheese\"", CsvNumber(91)});
  EXPECT_EQ(csv.text(),
            "shift,message,side1_s\n"
            "0,\"flipped b1, b2\",\n"
            "1,\"say \"\"cheese\"\"\",91\n");
}

TEST(CsvWriterDeathTest, ARowOfAnotherWidthIsAnInternalError) {
  CsvWriter csv({"a", "b"});
  EXPECT_DEATH(csv.Row({"1"}), "fields.size\\(\\) == columns_");
}

}  // namespace
}  // namespace spatula
