#pragma once

#include <string>
#include <vector>

#include "sim/judges.h"
#include "sim/track_and_judge.h"
#include "trials/shift_world.h"

namespace spatula::trials {

/// A service patty's verdicts are the flip trial's: each stage judged by
/// the same judges (sim/track_and_judge.h), chained, and failed by a
/// collision in it. In a shift a collision is besides a bad contact (an arm
/// link or the handle touching the world or a patty) anything the shift
/// world books during the task (trials/shift_world.h): the blade or the arm
/// touching another patty, or two patties touching (a landing on a
/// neighbour).
struct ServiceVerdict {
  bool success = false;
  std::string message;  ///< the verdict's, or the first failed stage's ("scoop: ...")
};

/// The flip of `run` (tracked from shift time `start_s`, s) with the shift
/// world's `collisions` during the task (shift times) failing the stage
/// each falls in: the scoop's up to the end of the scoop, the pickup's up
/// to the end of the pickup, the flip's from then on. Flipped when the
/// scoop, the pickup and the flip were judged and each succeeded.
ServiceVerdict JudgeServiceFlip(sim::JudgedRun run, double start_s, const std::vector<ShiftCollision>& collisions);

/// The transfer's verdict, failed by any of the shift world's `collisions`
/// during the task.
ServiceVerdict JudgeServiceTransfer(sim::TransferVerdict verdict, const std::vector<ShiftCollision>& collisions);

}  // namespace spatula::trials
