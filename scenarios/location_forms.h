// The forms of a flip scenario's `locations:` field: a list of [x, y, z], a
// grid, or random points over the reachable grill. Used by the schema table
// and the parser only (not a public header of the library).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// Reads `locations:` into `s`: a list of [x, y, z] (scenario_values.h's
/// Points); {grid: {x: [X0, X1, NX], y: [Y0, Y1, NY], z: Z}}, whose points
/// are X0 + i (X1 - X0) / (NX - 1) (NX = 1: X0) for i < NX, x fastest, each
/// at the entry's line; or {random: {count: N, seed: S, z: Z}} (z optional),
/// kept in s->random_locations for ResolveRandomLocations. Throws
/// ScenarioError at the bad piece.
void ReadLocations(const YAML::Node& node, const std::string& field, Scenario* s);

/// The grid's points, x fastest. Demands nx, ny >= 1.
std::vector<Eigen::Vector3d> GridPoints(const Eigen::Vector2d& x_m, int nx, const Eigen::Vector2d& y_m, int ny,
                                        double z_m);

/// `count` points uniform over [x0, x1) x [y0, y1) at height z, from
/// `seed` alone (common/random.h's RandomStream: the same on every platform).
std::vector<Eigen::Vector3d> RandomPoints(int count, uint64_t seed, const Eigen::Vector2d& x_m,
                                          const Eigen::Vector2d& y_m, double z_m);

/// Fills s->locations from s->random_locations over the model's
/// BurgerRegion (trials/reachability.h), shrunk by perturb.position_m, at
/// the given z or the model's grill height. Does nothing without the random
/// form. Throws ScenarioError at the entry when the model does not load or
/// leaves no region.
void ResolveRandomLocations(Scenario* s);

}  // namespace spatula::scenarios
