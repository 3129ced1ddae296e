#include "trials/trial_planner.h"

namespace spatula::trials {

double PlannedMotion::solve_time_s() const {
  double sum = 0;
  for (const PlannedMotionSegment& s : segments) sum += s.solve_time_s;
  return sum;
}

int PlannedMotion::Find(const std::string& name) const {
  for (int k = 0; k < static_cast<int>(segments.size()); ++k) {
    if (segments[k].name == name) return k;
  }
  return -1;
}

PlannedMotionSegment TrialPlanner::ReplanFlip(const FlipRequest& request, const PlannedMotion& plan) {
  const PlannedMotion again = PlanPickupAndFlip(request);
  const int k = again.Find(kFlip);
  if (k >= 0) return again.segments[k];
  PlannedMotionSegment failed;
  failed.name = kFlip;
  failed.message = again.message.empty() ? "no flip in the replanned motion" : again.message;
  return failed;
}

PlannedMotion TrialPlanner::PlanTransfer(const TransferRequest&) {
  PlannedMotion out;
  out.message = "the " + name() + " planner cannot plan a transfer";
  return out;
}

}  // namespace spatula::trials
