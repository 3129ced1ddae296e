#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/kitchen.h"

namespace spatula::sim {

/// The kitchen of a grill service: the model's patty and copies of it, each
/// parked on the counter behind the robot (out of the overhead camera's
/// view and the arm's way) until the line cook puts it on the grill.

/// The most patties a service kitchen holds.
inline constexpr int kMaxServiceBurgers = 12;

/// Where patty `k` (0-based) waits, bottom centre, m, world: a row on the
/// counter top behind the robot's base.
Eigen::Vector3d ParkingSpot(int k);

/// `kitchen_xml` (a kitchen MJCF with one body named kBurgerBodyName) with
/// `count` patties: the model's own and copies named burger2, burger3, ...
/// (every name inside prefixed the same way: burger2_free, burger2_core),
/// all parked (ParkingSpot), the home keyframe extended to hold them. Empty
/// with a message on bad input (no such body, count out of [1,
/// kMaxServiceBurgers]).
std::string KitchenXmlWithBurgers(const std::string& kitchen_xml, int count, std::string* error);

/// The body and free joint of each patty of such a model, in order.
struct ServiceBurgerIds {
  int body_id = -1;
  int joint_id = -1;
};
bool FindServiceBurgers(const mjModel* model, int count, std::vector<ServiceBurgerIds>* ids, std::string* error);

/// `layout` with its burger (body and free joint) set to `ids`: what the
/// judges, the tracker's records and the contact classifier then watch.
KitchenLayout LayoutForBurger(const KitchenLayout& layout, const ServiceBurgerIds& ids);

}  // namespace spatula::sim
