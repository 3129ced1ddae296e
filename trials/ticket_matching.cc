#include "trials/ticket_matching.h"

namespace spatula::trials {

std::vector<int> MatchDetectionsToTickets(const std::vector<Eigen::Vector2d>& detections_xy_W,
                                          const std::vector<std::optional<Eigen::Vector2d>>& tickets_xy_W,
                                          double radius_m) {
  std::vector<int> match(tickets_xy_W.size(), -1);
  std::vector<bool> used(detections_xy_W.size(), false);
  for (;;) {
    double best = radius_m;
    int bk = -1, bs = -1;
    for (size_t k = 0; k < tickets_xy_W.size(); ++k) {
      if (!tickets_xy_W[k] || match[k] >= 0) continue;
      for (size_t s = 0; s < detections_xy_W.size(); ++s) {
        if (used[s]) continue;
        const double d = (detections_xy_W[s] - *tickets_xy_W[k]).norm();
        if (d < best) best = d, bk = static_cast<int>(k), bs = static_cast<int>(s);
      }
    }
    if (bk < 0) return match;
    used[bs] = true;
    match[bk] = bs;
  }
}

}  // namespace spatula::trials
