// FindInvalidUtf8 agrees with nlohmann::json's own UTF-8 check (the one that
// throws when a scenario's text is written into scenario.json), and names
// the first bad byte.
#include "common/utf8.h"

#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace spatula {
namespace {

constexpr size_t kValid = std::string_view::npos;

TEST(Utf8Test, AcceptsEveryLengthOfCharacterUpToU10FFFF) {
  EXPECT_EQ(FindInvalidUtf8(""), kValid);
  EXPECT_EQ(FindInvalidUtf8("plain ascii\t\n"), kValid);
  EXPECT_EQ(FindInvalidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x8d\x94 \xf4\x8f\xbf\xbf"), kValid);  // é € 🍔 U+10FFFF
  EXPECT_EQ(FindInvalidUtf8("\xef\xbb\xbf"), kValid);                                           // the byte-order mark
  EXPECT_EQ(FindInvalidUtf8(std::string_view("a\0b", 3)), kValid);                              // U+0000 is UTF-8
}

TEST(Utf8Test, NamesTheFirstByteOfABadSequence) {
  EXPECT_EQ(FindInvalidUtf8("caf\xe9"), 3u);              // Latin-1
  EXPECT_EQ(FindInvalidUtf8("ab\x80"), 2u);               // a lone continuation byte
  EXPECT_EQ(FindInvalidUtf8("\xc0\xaf"), 0u);             // overlong "/"
  EXPECT_EQ(FindInvalidUtf8("\xe0\x80\xaf"), 0u);         // overlong, three bytes
  EXPECT_EQ(FindInvalidUtf8("\xf0\x80\x80\xaf"), 0u);     // overlong, four bytes
  EXPECT_EQ(FindInvalidUtf8("x\xed\xa0\x80"), 1u);        // surrogate U+D800
  EXPECT_EQ(FindInvalidUtf8("\xf4\x90\x80\x80"), 0u);     // U+110000
  EXPECT_EQ(FindInvalidUtf8("\xf8\x88\x80\x80\x80"), 0u); // five-byte form
  EXPECT_EQ(FindInvalidUtf8("ok\xe2\x82"), 2u);           // cut short at the end
  EXPECT_EQ(FindInvalidUtf8("\xe2\x82x"), 0u);            // cut short by another character
  EXPECT_EQ(FindInvalidUtf8("\xc3\xa9\xff"), 2u);
}

TEST(Utf8Test, AgreesWithNlohmannJsonOnRandomBytes) {
  std::mt19937_64 rng(11);
  int valid = 0;
  for (int i = 0; i < 20000; ++i) {
    // Mostly the bytes around multi-byte sequences, so that both answers are common.
    std::string s;
    for (size_t k = 0, n = rng() % 6; k < n; ++k) {
      const unsigned r = static_cast<unsigned>(rng() % 4);
      s += static_cast<char>(r == 0 ? rng() % 0x80 : r == 1 ? 0x80 + rng() % 0x40 : 0xC0 + rng() % 0x40);
    }
    bool json_ok = true;
    try {
      (void)nlohmann::json(s).dump();
    } catch (const nlohmann::json::type_error&) {
      json_ok = false;
    }
    const size_t bad = FindInvalidUtf8(s);
    ASSERT_EQ(bad == kValid, json_ok) << "bytes: " << nlohmann::json(s).dump(-1, ' ', true,
                                                                          nlohmann::json::error_handler_t::replace);
    if (bad != kValid) {
      EXPECT_EQ(FindInvalidUtf8(s.substr(0, bad)), kValid);  // all before it is valid
    }
    valid += json_ok ? 1 : 0;
  }
  EXPECT_GT(valid, 2000);
  EXPECT_LT(valid, 18000);
}

TEST(Utf8Test, PrefixNeverEndsInsideACharacter) {
  EXPECT_EQ(Utf8Prefix("short", 60), "short");
  EXPECT_EQ(Utf8Prefix("abcdef", 3), "abc");
  EXPECT_EQ(Utf8Prefix("a\xc3\xa9", 2), "a");                  // not the first byte of é
  EXPECT_EQ(Utf8Prefix("a\xc3\xa9z", 3), "a\xc3\xa9");
  EXPECT_EQ(Utf8Prefix("\xf0\x9f\x8d\x94\xf0\x9f\x8d\x94", 7), "\xf0\x9f\x8d\x94");
}

}  // namespace
}  // namespace spatula
