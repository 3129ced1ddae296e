#include "planner/plan_library.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "planner/trajectory_json.h"

namespace spatula::planner {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "spatula plan library";
constexpr int kVersion = 3;  // 2: trajectories as rows (planner/trajectory_json.h); 3: friction-cone rows in m/s^2

bool Numbers(const json& j, std::vector<double>* v) {
  if (!j.is_array()) return false;
  v->clear();
  v->reserve(j.size());
  for (const json& x : j) {
    if (!x.is_number()) return false;
    v->push_back(x.get<double>());
  }
  return true;
}

}  // namespace

const LibraryPlan* PlanLibrary::Nearest(const Eigen::Vector3d& p_b_W, double max_distance_m) const {
  const LibraryPlan* best = nullptr;
  double best_d = max_distance_m;
  for (const LibraryPlan& plan : plans) {
    const double d = (plan.p_b_W - p_b_W).head<2>().norm();
    if (d <= best_d) {
      best_d = d;
      best = &plan;
    }
  }
  return best;
}

namespace {

// Whether two plans' seeds can be blended: the same segments, trajectories
// of the same length, multipliers of the same size.
bool SameShape(const PlanSeeds& a, const PlanSeeds& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    const SegmentSeed& x = a[k];
    const SegmentSeed& y = b[k];
    if (x.name != y.name || x.trajectory.num_nodes() != y.trajectory.num_nodes() ||
        x.multipliers.lambda.size() != y.multipliers.lambda.size() ||
        x.multipliers.z_L.size() != y.multipliers.z_L.size() ||
        x.multipliers.z_U.size() != y.multipliers.z_U.size()) {
      return false;
    }
  }
  return true;
}

}  // namespace

PlanSeeds PlanLibrary::SeedsFor(const Eigen::Vector3d& p_b_W, double max_distance_m, int* corners) const {
  if (corners != nullptr) *corners = 0;
  // The nearest plan in each quadrant around p_b, indexed (x side) + 2 (y
  // side), a side 1 where the plan's coordinate is at least p_b's: on a grid
  // point, that plan is corner 3 and takes the whole weight.
  std::array<const LibraryPlan*, 4> corner{};
  std::array<double, 4> distance{};
  distance.fill(max_distance_m);
  for (const LibraryPlan& plan : plans) {
    const Eigen::Vector2d d = (plan.p_b_W - p_b_W).head<2>();
    const int q = (d.x() >= 0 ? 1 : 0) + (d.y() >= 0 ? 2 : 0);
    if (d.norm() <= distance[q]) {
      distance[q] = d.norm();
      corner[q] = &plan;
    }
  }
  const bool all = corner[0] != nullptr && corner[1] != nullptr && corner[2] != nullptr && corner[3] != nullptr;
  if (all) {
    constexpr double kSameM = 1e-9;
    const Eigen::Vector3d& lo = corner[0]->p_b_W;
    const Eigen::Vector3d& hi = corner[3]->p_b_W;
    bool cell = std::abs(corner[1]->p_b_W.x() - hi.x()) <= kSameM && std::abs(corner[1]->p_b_W.y() - lo.y()) <= kSameM &&
                std::abs(corner[2]->p_b_W.x() - lo.x()) <= kSameM && std::abs(corner[2]->p_b_W.y() - hi.y()) <= kSameM &&
                hi.x() - lo.x() > kSameM && hi.y() - lo.y() > kSameM;
    for (int c = 1; cell && c < 4; ++c) cell = SameShape(corner[0]->seeds, corner[c]->seeds);
    if (cell) {
      const double tx = (p_b_W.x() - lo.x()) / (hi.x() - lo.x());
      const double ty = (p_b_W.y() - lo.y()) / (hi.y() - lo.y());
      const std::array<double, 4> w = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
      const int nearest = static_cast<int>(std::min_element(distance.begin(), distance.end()) - distance.begin());
      PlanSeeds out = corner[nearest]->seeds;  // names and multipliers
      for (size_t k = 0; k < out.size(); ++k) {
        NodeTrajectory& t = out[k].trajectory;
        t.q.setZero();
        t.qd.setZero();
        t.qdd.setZero();
        t.u.setZero();
        t.alpha.setZero();
        t.T = 0;
        for (int c = 0; c < 4; ++c) {
          const NodeTrajectory& from = corner[c]->seeds[k].trajectory;
          t.q += w[c] * from.q;
          t.qd += w[c] * from.qd;
          t.qdd += w[c] * from.qdd;
          t.u += w[c] * from.u;
          t.alpha += w[c] * from.alpha;
          t.T += w[c] * from.T;
        }
      }
      if (corners != nullptr) *corners = 4;
      return out;
    }
  }
  const LibraryPlan* near = Nearest(p_b_W, max_distance_m);
  if (near == nullptr) return {};
  if (corners != nullptr) *corners = 1;
  return near->seeds;
}

std::vector<Eigen::Vector3d> LibraryGrid(const PlannerWorld& world, double step_m, double inset_m) {
  std::vector<Eigen::Vector3d> points;
  if (!(step_m > 0)) return points;
  const double x0 = world.grill_x_range_m[0] + inset_m, x1 = world.grill_x_range_m[1] - inset_m;
  const double y0 = world.grill_y_range_m[0] + inset_m, y1 = world.grill_y_range_m[1] - inset_m;
  if (!(x1 >= x0) || !(y1 >= y0)) return points;
  // Centred in the region: the same margin at both ends.
  const int nx = static_cast<int>(std::floor((x1 - x0) / step_m + 1e-9)) + 1;
  const int ny = static_cast<int>(std::floor((y1 - y0) / step_m + 1e-9)) + 1;
  const double cx = 0.5 * (x0 + x1 - (nx - 1) * step_m), cy = 0.5 * (y0 + y1 - (ny - 1) * step_m);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      // Clamped: 0.55 + 8 x 0.05 is a hair past 0.95 in doubles.
      points.emplace_back(std::clamp(cx + i * step_m, x0, x1), std::clamp(cy + j * step_m, y0, y1),
                          world.grill_height_m);
    }
  }
  return points;
}

PlanLibrary BuildPlanLibrary(const PlannerWorld& world, const PlannerOptions& options, const BurgerParams& burger,
                             const std::vector<Eigen::Vector3d>& locations, std::vector<std::string>* failed) {
  PlanLibrary library;
  library.q_start = world.q_home;
  library.mu = options.mu;
  const SegmentStart start{world.q_home, JointVec<double>::Zero()};
  for (const Eigen::Vector3d& p_b : locations) {
    const Plan plan = PlanPickupAndFlip(world, options, burger, p_b, start);
    if (!plan.success) {
      if (failed != nullptr) {
        std::ostringstream msg;
        msg << "(" << p_b.x() << ", " << p_b.y() << ", " << p_b.z() << "): " << plan.message;
        failed->push_back(msg.str());
      }
      continue;
    }
    LibraryPlan entry;
    entry.p_b_W = p_b;
    entry.seeds = SeedsOf(plan);
    for (const PlannedSegment& s : plan.segments) entry.costs.push_back(s.result.cost);
    library.plans.push_back(std::move(entry));
  }
  return library;
}

bool PlanLibraryIsCurrent(const PlanLibrary& library, const PlannerWorld& world, const PlannerOptions& options,
                          const BurgerParams& burger, std::string* message, int max_iterations) {
  if (library.plans.empty()) {
    *message = "the library holds no plans";
    return false;
  }
  if ((library.q_start - world.q_home).norm() > 1e-9) {
    *message = "the library's plans start from another home pose";
    return false;
  }
  const LibraryPlan& first = library.plans.front();
  PlannerOptions as_built = options;
  as_built.mu = library.mu;
  const Plan plan = PlanPickupAndFlip(world, as_built, burger, first.p_b_W,
                                      SegmentStart{world.q_home, JointVec<double>::Zero()}, &first.seeds);
  if (!plan.success) {
    *message = "its first plan does not re-solve: " + plan.message;
    return false;
  }
  if (plan.segments.size() != first.seeds.size() || first.costs.size() != first.seeds.size()) {
    *message = "its first plan has other segments than this planner's";
    return false;
  }
  for (size_t k = 0; k < plan.segments.size(); ++k) {
    const SolveResult& r = plan.segments[k].result;
    std::ostringstream msg;
    if (!r.warm_started) {
      msg << plan.segments[k].name << " did not start warm (its seed does not fit this problem)";
    } else if (r.iterations > max_iterations) {
      msg << plan.segments[k].name << " took " << r.iterations << " iterations from its own solution (at most "
          << max_iterations << " if the library were built for these options)";
    } else if (std::abs(r.cost - first.costs[k]) > 1e-4 * std::max(1.0, std::abs(first.costs[k]))) {
      msg << plan.segments[k].name << " re-solved to cost " << r.cost << ", the library recorded " << first.costs[k];
    }
    if (!msg.str().empty()) {
      *message = "built for other options or another model: " + msg.str();
      return false;
    }
  }
  *message = "current";
  return true;
}

bool WritePlanLibrary(const std::string& path, const PlanLibrary& library, std::string* error) {
  json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  doc["q_start"] = std::vector<double>(library.q_start.data(), library.q_start.data() + kNumJoints);
  doc["mu"] = library.mu;
  doc["plans"] = json::array();
  for (const LibraryPlan& plan : library.plans) {
    json p;
    p["p_b"] = {plan.p_b_W.x(), plan.p_b_W.y(), plan.p_b_W.z()};
    p["costs"] = plan.costs;
    p["segments"] = json::array();
    for (const SegmentSeed& s : plan.seeds) {
      json seg = {{"name", s.name},
                  {"lambda", s.multipliers.lambda},
                  {"z_L", s.multipliers.z_L},
                  {"z_U", s.multipliers.z_U}};
      internal::AddTrajectoryJson(s.trajectory, &seg);
      p["segments"].push_back(std::move(seg));
    }
    doc["plans"].push_back(std::move(p));
  }
  const std::vector<std::uint8_t> bytes = json::to_cbor(doc);
  return WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()), error);
}

bool ReadPlanLibrary(const std::string& path, PlanLibrary* library, std::string* error) {
  *library = PlanLibrary{};
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot be read";
    return false;
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const json doc = json::from_cbor(bytes, /*strict=*/true, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    *error = path + ": not a plan library (not CBOR)";
    return false;
  }
  auto fail = [&](const std::string& what) {
    *error = path + ": " + what;
    *library = PlanLibrary{};
    return false;
  };
  if (doc.value("format", "") != kFormat) return fail("not a plan library (format is not '" + std::string(kFormat) + "')");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != kVersion) {
    return fail("version must be " + std::to_string(kVersion));
  }
  std::vector<double> q0;
  if (!doc.contains("q_start") || !Numbers(doc["q_start"], &q0) || q0.size() != kNumJoints) {
    return fail("q_start must be " + std::to_string(kNumJoints) + " numbers");
  }
  library->q_start = Eigen::Map<const JointVec<double>>(q0.data());
  if (!doc.contains("mu") || !doc["mu"].is_number() || !(doc["mu"].get<double>() > 0)) {
    return fail("mu must be a number > 0");
  }
  library->mu = doc["mu"].get<double>();
  if (!doc.contains("plans") || !doc["plans"].is_array()) return fail("plans must be an array");
  for (size_t i = 0; i < doc["plans"].size(); ++i) {
    const json& p = doc["plans"][i];
    const std::string at = "plans[" + std::to_string(i) + "]";
    LibraryPlan plan;
    std::vector<double> p_b;
    if (!p.is_object() || !p.contains("p_b") || !Numbers(p["p_b"], &p_b) || p_b.size() != 3) {
      return fail(at + ".p_b must be 3 numbers");
    }
    plan.p_b_W = Eigen::Vector3d(p_b[0], p_b[1], p_b[2]);
    if (!p.contains("costs") || !Numbers(p["costs"], &plan.costs)) return fail(at + ".costs must be numbers");
    if (!p.contains("segments") || !p["segments"].is_array() || p["segments"].size() != plan.costs.size()) {
      return fail(at + ".segments must be an array, one per cost");
    }
    for (size_t k = 0; k < p["segments"].size(); ++k) {
      const json& s = p["segments"][k];
      const std::string seg_at = at + ".segments[" + std::to_string(k) + "]";
      if (!s.is_object() || !s.contains("name") || !s["name"].is_string()) return fail(seg_at + ".name must be text");
      SegmentSeed seed;
      seed.name = s["name"].get<std::string>();
      std::string what;
      if (!internal::TrajectoryFromJson(s, &seed.trajectory, &what)) return fail(seg_at + what);
      if (seed.trajectory.num_nodes() < 3 || seed.trajectory.num_nodes() > 1001) {
        return fail(seg_at + ".q must have 3 to 1001 rows (nodes)");
      }
      for (const char* field : {"lambda", "z_L", "z_U"}) {
        if (!s.contains(field)) return fail(seg_at + "." + field + " is missing");
      }
      if (!Numbers(s["lambda"], &seed.multipliers.lambda) || !Numbers(s["z_L"], &seed.multipliers.z_L) ||
          !Numbers(s["z_U"], &seed.multipliers.z_U) || seed.multipliers.z_L.size() != seed.multipliers.z_U.size()) {
        return fail(seg_at + ": lambda, z_L and z_U must be numbers, z_L and z_U of one size");
      }
      plan.seeds.push_back(std::move(seed));
    }
    library->plans.push_back(std::move(plan));
  }
  return true;
}

Plan PlanPickupAndFlipFromLibrary(const PlannerWorld& world, const PlannerOptions& options,
                                  const BurgerParams& burger, const Eigen::Vector3d& p_b, const SegmentStart& start,
                                  const PlanLibrary* library, double max_distance_m, int* seed_plans) {
  PlanSeeds seeds;
  if (seed_plans != nullptr) *seed_plans = 0;
  if (library != nullptr && (start.q - library->q_start).norm() <= 1e-9 && start.qd.norm() <= 1e-9) {
    seeds = library->SeedsFor(p_b, max_distance_m, seed_plans);
  }
  return PlanPickupAndFlip(world, options, burger, p_b, start, seeds.empty() ? nullptr : &seeds);
}

}  // namespace spatula::planner
