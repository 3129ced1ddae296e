#pragma once

namespace spatula {

/// Exact two-sided McNemar test of paired successes (McNemar 1947, exact
/// form): of the pairs whose verdicts differ, `only_first` succeeded in the
/// first run alone and `only_second` in the second alone; under no change
/// each discordant pair is either way with probability 1/2, so the p-value
/// is the two-sided binomial test of min(b, c) of b + c at 1/2 (R's
/// binom.test(b, b + c), which mcnemar.test's exact form is): min(1, 2 P(X
/// <= min(b, c))). 1 when no pair differs. Demands counts >= 0.
double McNemarExactP(int only_first, int only_second);

/// Exact two-sided Fisher test of the 2x2 table [[a, b], [c, d]] (rows: the
/// two runs; columns: successes, failures): the hypergeometric probability,
/// given the margins, of every table no more likely than the one observed
/// (R's fisher.test, with its relative tolerance 1e-7 for ties). Computed
/// with log-gamma, so that tables of thousands of trials stay exact to
/// double precision. Demands counts >= 0.
double FisherExactP(int a, int b, int c, int d);

}  // namespace spatula
