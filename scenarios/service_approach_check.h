#pragma once

#include <string>

#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// Whether every patty of a service scenario has an approach the blade can
/// take with all the others on the grill (the worst case: any two may be
/// there together): among the approaches the robot searches
/// (trials::ChooseApproach, turned up to trials::ServiceOptions'
/// max_approach_yaw_rad either way off world +x and shifted sideways), one
/// whose footprint clears every other patty's rim, each patty the largest
/// drawn and at its location (a placement offset that closes the gap is
/// found in the shift, by the planned blade's swept clearance), for the
/// model's blade. Else false
/// with `file:line: burgers[i].location: ... no approach ...`, naming the
/// patties in the way of the best approach, and of the straight one.
bool CheckServiceApproaches(const Scenario& scenario, std::string* error);

}  // namespace spatula::scenarios
