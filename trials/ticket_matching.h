#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace spatula::trials {

/// A located patty is matched to the robot's record of one within this, m:
/// a flipped patty lands up to 5 cm off in x and in y (the flip judge's
/// margin), 7 cm in all; patties lie at least 12.5 cm apart (the scenario's
/// spacing check), and the nearest pairs are matched first.
inline constexpr double kMatchRadiusM = 0.09;

/// Which detection is which ticket's patty: greedy nearest matching, the
/// closest (ticket, detection) pair within `radius_m` first, then the
/// closest of the rest, until none is left within the radius (ties: the
/// lower ticket, then the lower detection). `tickets_xy_W` holds where each
/// ticket's patty was last seen (m, world x-y), or nothing for a ticket not
/// waiting on the grill; `detections_xy_W` the camera's patties (m, world
/// x-y). Returns per ticket the index of its detection, -1 for none.
std::vector<int> MatchDetectionsToTickets(const std::vector<Eigen::Vector2d>& detections_xy_W,
                                          const std::vector<std::optional<Eigen::Vector2d>>& tickets_xy_W,
                                          double radius_m = kMatchRadiusM);

}  // namespace spatula::trials
