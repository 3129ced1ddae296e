// Plans the go_to of a pickup-and-flip (Constraint 10, from home to the
// scoop's start) with an installed spatula: the world from the installed
// kitchen, the planner's world from it, one solve. Prints the solve and
// exits 0 when Ipopt solved it.
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "planner/behaviors.h"
#include "planner/sequence_planner.h"
#include "planner/world.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "trials/planner_world.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: plan_go_to KITCHEN.xml\n");
    return 2;
  }
  using namespace spatula;
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromFile(argv[1], &error);
  sim::KitchenLayout layout;
  planner::PlannerWorld world;
  if (!model || !sim::ResolveKitchenLayout(model.get(), argv[1], &layout, &error) ||
      !trials::MakePlannerWorld(model.get(), layout, &world, &error)) {
    std::fprintf(stderr, "plan_go_to: %s\n", error.c_str());
    return 2;
  }
  const planner::PlannerOptions options;
  const planner::BurgerParams burger = trials::BurgerParamsFromModel(model.get());
  const Eigen::Vector3d p_b(0.70, -0.20, world.grill_height_m);  // a Table I location
  const planner::SegmentStart home{world.q_home, planner::JointVec<double>::Zero()};
  const planner::SegmentProblem problem = planner::MakeGoToProblem(world, options, burger, p_b, home);
  if (!problem.ok) {
    std::fprintf(stderr, "plan_go_to: %s\n", problem.message.c_str());
    return 1;
  }
  const planner::PlannedSegment go_to = planner::SolveProblem(world, options, problem);
  std::printf("go_to: %s, %d iterations, T = %.3f s\n", go_to.result.message.c_str(), go_to.result.iterations,
              go_to.result.trajectory.T);
  return go_to.result.success ? 0 : 1;
}
