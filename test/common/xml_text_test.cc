// XmlEscape: any bytes become text an XML 1.0 parser accepts, and what can
// be kept is kept.
#include "common/xml_text.h"

#include <string>

#include <gtest/gtest.h>

namespace spatula {
namespace {

TEST(XmlEscapeTest, EscapesMarkupAndQuotes) {
  EXPECT_EQ(XmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
}

TEST(XmlEscapeTest, KeepsLineBreaksAsCharacterReferences) {
  EXPECT_EQ(XmlEscape("one\ntwo\tthree\r"), "one&#10;two&#9;three&#13;");
}

TEST(XmlEscapeTest, KeepsValidUtf8) { EXPECT_EQ(XmlEscape("30 \xC2\xB0 \xE2\x82\xAC"), "30 \xC2\xB0 \xE2\x82\xAC"); }

TEST(XmlEscapeTest, ReplacesWhatXmlCannotHold) {
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(XmlEscape("a\x1b[31mb"), "a" + r + "[31mb");  // ESC
  EXPECT_EQ(XmlEscape(std::string("x\0y", 3)), "x" + r + "y");             // NUL
  EXPECT_EQ(XmlEscape("\xFF\xFE"), r + r);                                  // not UTF-8
  EXPECT_EQ(XmlEscape("\xEF\xBF\xBE"), r);                                  // U+FFFE
  EXPECT_EQ(XmlEscape("ab\xC3"), "ab" + r);                                 // cut short
}

}  // namespace
}  // namespace spatula
