#include "trials/service_verdicts.h"

namespace spatula::trials {
namespace {

// Step times carry rounding; a time within this of a segment's end is at it.
constexpr double kTimeEpsS = 1e-9;

// The end of the segment named `name` in `run`, s from its start; -infinity
// if absent.
double EndOf(const sim::JudgedRun& run, const char* name) {
  for (const sim::TrajectorySegment& s : run.segments) {
    if (s.name == name) return s.end_s();
  }
  return -std::numeric_limits<double>::infinity();
}

}  // namespace

ServiceVerdict JudgeServiceFlip(sim::JudgedRun run, double start_s, const std::vector<ShiftCollision>& collisions) {
  const double scoop_end_s = EndOf(run, "scoop"), pickup_end_s = EndOf(run, "pickup");
  bool failed_scoop = false, failed_pickup = false, failed_flip = false;
  for (const ShiftCollision& c : collisions) {
    const double t = c.t_s - start_s;
    if (t <= scoop_end_s + kTimeEpsS) {
      if (run.judged_scoop && !failed_scoop) sim::FailForCollision(c.line, &run.scoop);
      failed_scoop = true;
    } else if (t <= pickup_end_s + kTimeEpsS) {
      if (run.judged_pickup && !failed_pickup) sim::FailForCollision(c.line, &run.pickup);
      failed_pickup = true;
    } else {
      if (run.judged_flip && !failed_flip) sim::FailForCollision(c.line, &run.flip);
      failed_flip = true;
    }
  }
  ServiceVerdict out;
  if (!run.judged_scoop) {
    out.message = "the flip was not judged";
  } else if (!run.scoop.success) {
    out.message = "scoop: " + run.scoop.message;
  } else if (!run.judged_pickup) {
    out.message = "the flip was not judged";
  } else if (!run.pickup.success) {
    out.message = "pickup: " + run.pickup.message;
  } else if (!run.judged_flip) {
    out.message = "the flip was not judged";
  } else {
    out.success = run.flip.success;
    out.message = run.flip.message;
  }
  return out;
}

ServiceVerdict JudgeServiceTransfer(sim::TransferVerdict verdict, const std::vector<ShiftCollision>& collisions) {
  if (!collisions.empty()) sim::FailForCollision(collisions.front().line, &verdict);
  return {verdict.success, verdict.message};
}

}  // namespace spatula::trials
