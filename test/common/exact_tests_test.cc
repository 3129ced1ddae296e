// The exact tests against tables whose p-values are known: Fisher's tea
// tasting, R's binom.test, and values computed independently with exact
// rational arithmetic (Python's math.comb, summing the same tails).
#include "common/exact_tests.h"

#include <gtest/gtest.h>

namespace spatula {
namespace {

// The references are exact fractions printed to 16 digits; log-gamma loses
// a few ulps per term.
constexpr double kRelTol = 1e-9;

void ExpectClose(double got, double want) { EXPECT_NEAR(got, want, kRelTol * want) << "got " << got; }

TEST(FisherExactTest, TeaTastingTableTwoSided) {
  // Fisher (1935): 4 cups of each kind, 3 of 4 named right; p = 34/70.
  ExpectClose(FisherExactP(3, 1, 1, 3), 0.4857142857142857);
}

TEST(FisherExactTest, KnownTables) {
  ExpectClose(FisherExactP(10, 0, 0, 10), 1.082508822446903e-05);   // 2 / C(20, 10)
  ExpectClose(FisherExactP(7, 3, 2, 8), 0.06977851869492735);
  ExpectClose(FisherExactP(1, 9, 11, 3), 0.002759456185220083);
  // Table I's flips, 99 of 100 against 56 of 100.
  ExpectClose(FisherExactP(99, 1, 56, 44), 7.263029089964456e-15);
}

TEST(FisherExactTest, SymmetricInRunsAndOutcomes) {
  EXPECT_DOUBLE_EQ(FisherExactP(7, 3, 2, 8), FisherExactP(2, 8, 7, 3));
  EXPECT_DOUBLE_EQ(FisherExactP(7, 3, 2, 8), FisherExactP(3, 7, 8, 2));
}

TEST(FisherExactTest, EqualRatesGiveOne) {
  EXPECT_DOUBLE_EQ(FisherExactP(5, 5, 5, 5), 1.0);
  EXPECT_DOUBLE_EQ(FisherExactP(0, 0, 0, 0), 1.0);
}

TEST(McNemarExactTest, MatchesBinomTestOfTheDiscordantPairs) {
  // R: binom.test(2, 12)$p.value = 0.03857422 (= 2 * 79 / 4096).
  ExpectClose(McNemarExactP(2, 10), 0.03857421875);
  ExpectClose(McNemarExactP(10, 2), 0.03857421875);
  // 43 trials lost, none gained: 2 / 2^43.
  ExpectClose(McNemarExactP(43, 0), 2.2737367544323206e-13);
}

TEST(McNemarExactTest, NoDiscordantPairOrBalancedIsOne) {
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(1, 0), 1.0);
}

TEST(McNemarExactTest, PairingIsMoreSensitiveThanTotals) {
  // 30 trials each: 29 and 23 successes. Paired, the 6 lost trials with none
  // gained are significant; as two unpaired counts they are not.
  EXPECT_LT(McNemarExactP(6, 0), 0.05);
  EXPECT_GT(FisherExactP(29, 1, 23, 7), 0.05);
}

}  // namespace
}  // namespace spatula
