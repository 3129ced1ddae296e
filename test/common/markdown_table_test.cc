// The Markdown table writer: the header, the rule, a row per call, cells
// that cannot break the table, empty cells as report.md and service.md
// have always written them.
#include "common/markdown_table.h"

#include <string>

#include <gtest/gtest.h>

namespace spatula {
namespace {

TEST(MarkdownTableTest, HeaderRuleAndRows) {
  MarkdownTable table({"segment", "median (s)"});
  table.Row({"go_to", "0.120"});
  table.Row({"flip", "0.300"});
  EXPECT_EQ(table.text(),
            "| segment | median (s) |\n"
            "|---|---|\n"
            "| go_to | 0.120 |\n"
            "| flip | 0.300 |\n");
}

TEST(MarkdownTableTest, EmptyCellsAreOneSpaceWide) {
  MarkdownTable table({"", ""});
  table.Row({"**total**", ""});
  EXPECT_EQ(table.text(), "| | |\n|---|---|\n| **total** | |\n");
}

TEST(MarkdownTableTest, PipesAndLineBreaksInACellCannotBreakTheRow) {
  MarkdownTable table({"shift", "message"});
  table.Row({"0", "a|b\nc\r\nd"});
  EXPECT_EQ(table.text(), "| shift | message |\n|---|---|\n| 0 | a/b c  d |\n");
  EXPECT_EQ(MarkdownCell("x | y"), "x / y");
}

TEST(MarkdownTableDeathTest, ARowOfAnotherWidthIsAnInternalError) {
  MarkdownTable table({"a", "b"});
  EXPECT_DEATH(table.Row({"1", "2", "3"}), "cells.size\\(\\) == columns_");
}

}  // namespace
}  // namespace spatula
