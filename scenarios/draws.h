#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "common/random.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// The seed of part `key` of what `parent` seeds: a stream of its own, so
/// that drawing more or less in one part leaves the others' values.
/// MixSeed(parent ^ MixSeed(key)).
inline uint64_t SubSeed(uint64_t parent, uint64_t key) { return MixSeed(parent ^ MixSeed(key)); }

/// The seed of a run's unit (a trial, a shift): a function of the scenario's
/// seed and the unit's key alone, so that a unit draws the same whichever
/// units run with it, in whatever order or process.
inline uint64_t UnitSeed(uint64_t scenario_seed, uint64_t unit_key) {
  return SubSeed(MixSeed(scenario_seed), unit_key);
}

/// Unit keys. A trial's: (location + 1) << 32 plus its repeat. A shift's:
/// "SHIFT" in the high bytes plus its index, apart from every trial's. A
/// patty's within its shift (SubSeed of the shift's seed): "BURGER" in the
/// high bytes plus its index.
inline uint64_t TrialKey(int location_index, int repeat) {
  return 0x100000000ull * static_cast<uint64_t>(location_index + 1) + static_cast<uint64_t>(repeat);
}
inline uint64_t ShiftKey(int shift) { return 0x5348494654000000ull + static_cast<uint64_t>(shift); }
inline uint64_t PattyKey(int patty) { return 0x4255524745520000ull + static_cast<uint64_t>(patty); }

/// A unit's seeded draws from a scenario's ranges (scenarios/scenario.h
/// PerturbSpec). Each call takes a fixed count of uniform numbers from the
/// stream, whatever the scenario sets, so that a range added or left out
/// leaves the other draws' values.
class DrawStream {
 public:
  explicit DrawStream(uint64_t seed) : stream_(seed) {}
  /// Uniform in `range`, or NaN (the model's value) when absent; one number.
  double In(const std::optional<Range>& range);
  /// Uniform in [-half_width, +half_width]; one number.
  double Within(double half_width);
  /// Uniform over the disc of `radius_m` about the origin (radius sqrt(u) R),
  /// m, size 2, in the frame the caller names; two numbers.
  Eigen::Vector2d InDisc(double radius_m);

 private:
  RandomStream stream_;
};

}  // namespace spatula::scenarios
