// The grid and random forms of `locations:`, read and resolved into points.
#include "scenarios/location_forms.h"

#include <cmath>

#include <fmt/format.h>

#include "common/demand.h"
#include "common/quantities.h"
#include "common/random.h"
#include "scenarios/scenario_values.h"
#include "trials/reachability.h"

namespace spatula::scenarios {
namespace {

constexpr const char* kForms =
    "expected a non-empty list of [x, y, z] in m, {grid: {x: [X0, X1, NX], y: [Y0, Y1, NY], z: Z}} or {random: "
    "{count: N, seed: S}}";

// [lo, hi, n] of one grid axis: lo <= hi in m, n points; one point needs lo = hi.
std::pair<Eigen::Vector2d, int> Axis(const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) {
    Throw(node, field, "expected [first, last, count], two coordinates in m and an integer, got " + Show(node));
  }
  const Eigen::Vector2d range(Number(node[0], field + "[0]", kPointCoordinateM),
                              Number(node[1], field + "[1]", kPointCoordinateM));
  const int n = static_cast<int>(Integer(node[2], field + "[2]", kGridPointsPerAxis));
  if (range[0] > range[1]) {
    Throw(node, field, fmt::format("first {:g} m is past last {:g} m; allowed: first <= last", range[0], range[1]));
  }
  return {range, n};
}

void ReadGrid(const YAML::Node& grid, const std::string& field, Scenario* s) {
  if (!grid.IsMap()) Throw(grid, field, "expected {x: [X0, X1, NX], y: [Y0, Y1, NY], z: Z}, got " + Show(grid));
  CheckKeys(grid, field + ".", {"x", "y", "z"});
  for (const char* key : {"x", "y", "z"}) {
    if (!grid[key]) Throw(grid, field + "." + key, "is required: the grid has x, y and z");
  }
  const auto [x_m, nx] = Axis(grid["x"], field + ".x");
  const auto [y_m, ny] = Axis(grid["y"], field + ".y");
  const double z_m = Number(grid["z"], field + ".z", kBeliefGrillHeightM);
  const size_t total = static_cast<size_t>(nx) * static_cast<size_t>(ny);
  if (total > kMaxScenarioPoints) {
    Throw(grid, field, fmt::format("has {} x {} = {} points; allowed: at most {}", nx, ny, total, kMaxScenarioPoints));
  }
  s->locations = GridPoints(x_m, nx, y_m, ny, z_m);
  s->point_lines.assign(s->locations.size(), grid.Mark().line + 1);
}

void ReadRandom(const YAML::Node& random, const std::string& field, Scenario* s) {
  if (!random.IsMap()) Throw(random, field, "expected {count: N, seed: S} (z optional), got " + Show(random));
  CheckKeys(random, field + ".", {"count", "seed", "z"});
  for (const char* key : {"count", "seed"}) {
    if (!random[key]) Throw(random, field + "." + key, "is required: random points have a count and a seed");
  }
  RandomLocationsSpec spec;
  spec.count = static_cast<int>(Integer(random["count"], field + ".count", kRandomLocationCount));
  if (static_cast<size_t>(spec.count) > kMaxScenarioPoints) {
    Throw(random["count"], field + ".count",
          fmt::format("{} points; allowed: at most {}", spec.count, kMaxScenarioPoints));
  }
  spec.seed = static_cast<uint64_t>(Integer(random["seed"], field + ".seed", kSeed));
  if (random["z"]) spec.z_m = Number(random["z"], field + ".z", kBeliefGrillHeightM);
  spec.line = random.Mark().line + 1;
  spec.column = random.Mark().column + 1;
  s->random_locations = spec;
}

}  // namespace

std::vector<Eigen::Vector3d> GridPoints(const Eigen::Vector2d& x_m, int nx, const Eigen::Vector2d& y_m, int ny,
                                        double z_m) {
  SPATULA_DEMAND(nx >= 1 && ny >= 1);
  auto at = [](const Eigen::Vector2d& r, int n, int i) { return n == 1 ? r[0] : r[0] + i * (r[1] - r[0]) / (n - 1); };
  std::vector<Eigen::Vector3d> out;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) out.emplace_back(at(x_m, nx, i), at(y_m, ny, j), z_m);
  }
  return out;
}

std::vector<Eigen::Vector3d> RandomPoints(int count, uint64_t seed, const Eigen::Vector2d& x_m,
                                          const Eigen::Vector2d& y_m, double z_m) {
  RandomStream draw(MixSeed(seed));
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    const double x = draw.Uniform(x_m[0], x_m[1]);
    const double y = draw.Uniform(y_m[0], y_m[1]);
    out.emplace_back(x, y, z_m);
  }
  return out;
}

void ReadLocations(const YAML::Node& node, const std::string& field, Scenario* s) {
  s->random_locations.reset();
  if (!node.IsMap()) {
    if (!node.IsSequence()) Throw(node, field, std::string(kForms) + ", got " + Show(node));
    s->locations = Points(node, field, &s->point_lines);
    return;
  }
  CheckKeys(node, field + ".", {"grid", "random"});
  if (node.size() != 1) {
    Throw(node, field, std::string("expected one of grid or random, got ") + (node.size() == 0 ? "neither" : "both"));
  }
  s->locations.clear();
  if (node["grid"]) {
    ReadGrid(node["grid"], field + ".grid", s);
  } else {
    ReadRandom(node["random"], field + ".random", s);
  }
}

void ResolveRandomLocations(Scenario* s) {
  if (!s->random_locations) return;
  const RandomLocationsSpec& spec = *s->random_locations;
  const trials::BurgerRegion region = trials::FindBurgerRegion(s->model);
  auto fail = [&](const std::string& what) {
    throw ScenarioError{spec.line, spec.column, "locations.random", what};
  };
  if (!region.model_loaded) fail("cannot draw points over the grill: " + region.message);
  const double r = s->perturb.position_m;
  const Eigen::Vector2d x_m(region.x_range_m[0] + r, region.x_range_m[1] - r);
  const Eigen::Vector2d y_m(region.y_range_m[0] + r, region.y_range_m[1] - r);
  if (!(x_m[0] < x_m[1] && y_m[0] < y_m[1])) {
    fail(fmt::format("the reachable grill x in [{:g}, {:g}], y in [{:g}, {:g}] m shrunk by perturb.position_m {:g} m "
                     "leaves no room",
                     region.x_range_m[0], region.x_range_m[1], region.y_range_m[0], region.y_range_m[1], r));
  }
  const double z_m = std::isnan(spec.z_m) ? region.grill_height_m : spec.z_m;
  s->locations = RandomPoints(spec.count, spec.seed, x_m, y_m, z_m);
  s->point_lines.assign(s->locations.size(), spec.line);
}

}  // namespace spatula::scenarios
