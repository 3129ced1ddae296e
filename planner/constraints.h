#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/friction_cone.h"
#include "planner/node_constraint.h"

namespace spatula::planner {

/// Factories for the node constraints the behaviours are made of. Each takes
/// the nodes it holds at; all quantities are of the spatula site S, world W.

/// Constraint 1 / end positions: lower <= p_WS <= upper, m (equal for a target).
std::shared_ptr<const NodeConstraint> SitePositionBox(std::string name, std::vector<int> nodes,
                                                      const Eigen::Vector3d& lower,
                                                      const Eigen::Vector3d& upper);

/// The burger's landing if it leaves the blade at these nodes
/// (PredictBurgerFlight in planner/burger_flight.h, riding at `p_SB`, blade
/// frame, m; touchdown when its centre is at `z_land_m`): rows 0-1 the
/// landing centre's x, y within lower <= (x, y) <= upper (m, world); row 2
/// the top-face normal's z at touchdown <= `max_top_face_z` (it lands upside
/// down and flat).
std::shared_ptr<const NodeConstraint> BurgerLanding(std::string name, std::vector<int> nodes,
                                                    const Eigen::Vector3d& p_SB, double z_land_m,
                                                    const Eigen::Vector3d& gravity_W, const Eigen::Vector2d& lower,
                                                    const Eigen::Vector2d& upper, double max_top_face_z);

/// End orientation: R_WS = R_target, as the three rows of the skew part of
/// R_target^T R_WS (zero at the target; the guess keeps away from the 180-degree twin).
std::shared_ptr<const NodeConstraint> SiteOrientationEquals(std::string name, std::vector<int> nodes,
                                                            const Eigen::Matrix3d& R_target);

/// Constraint 1: orientation o = (o_x, o_y, o_z) (R = Rz Ry Rx) within bounds, rad.
std::shared_ptr<const NodeConstraint> SiteEulerBox(std::string name, std::vector<int> nodes,
                                                   const Eigen::Vector3d& lower,
                                                   const Eigen::Vector3d& upper);

/// Constraint 1: |v_WS| <= speed and |a_WS| <= accel (two squared rows).
std::shared_ptr<const NodeConstraint> SiteSpeedAndAcceleration(std::vector<int> nodes,
                                                               double speed_m_s, double accel_m_s2);

/// Constraint 8 (and 14's first row): the burger does not slip.
std::shared_ptr<const NodeConstraint> FrictionCone(std::vector<int> nodes, double mu, ConeModel model,
                                                   const Eigen::Vector3d& gravity_W);

/// The specific force a burger riding at `p_S` (blade frame, m) would feel
/// from the blade along its normal, n . (a_P - g) (m/s^2; a_P the point's
/// acceleration, world), within [lower, upper]: > 0 the blade presses the
/// burger, < 0 it falls away from it faster than gravity (the burger leaves).
std::shared_ptr<const NodeConstraint> BladeNormalPush(std::string name, std::vector<int> nodes,
                                                      const Eigen::Vector3d& p_S, const Eigen::Vector3d& gravity_W,
                                                      double lower, double upper);

/// Constraint 8 at a point of the blade: FrictionCone with the acceleration
/// of the point p_S (blade frame, m) where the burger rides, a_WS + alpha x r
/// + w x (w x r), instead of the blade centre's.
std::shared_ptr<const NodeConstraint> FrictionConeAt(std::vector<int> nodes, double mu, ConeModel model,
                                                     const Eigen::Vector3d& gravity_W, const Eigen::Vector3d& p_S);

/// The blade's four corners (mid-thickness) at least `z_min` high, m.
std::shared_ptr<const NodeConstraint> BladeCornersAbove(std::string name, std::vector<int> nodes,
                                                        double z_min, double length_m, double width_m);

/// The blade centre within `max_offset_m` (m) sideways of the vertical plane
/// through `p_from_W` and `p_to_W` (m, world; not vertically above each
/// other): one row, the horizontal offset n . (p_WS - p_from_W), n the plane's
/// horizontal unit normal, in [-max_offset_m, max_offset_m].
std::shared_ptr<const NodeConstraint> SiteNearVerticalPlane(std::string name, std::vector<int> nodes,
                                                            const Eigen::Vector3d& p_from_W,
                                                            const Eigen::Vector3d& p_to_W, double max_offset_m);

/// Constraint 12, eq. (24): the blade's front edge on the grill,
/// p_z - (l_l / 2) sin(o_y) = h, written with R_WS(2,0) = -sin(o_y), within
/// [h - below_m, h + above_m]. A band rather than an equality: with the
/// outputs tied to degree-6 polynomials (Constraint 7) the equality at 19
/// interior nodes over-determines the 18 free coefficients; pressing the tip a
/// fraction of a millimetre into the grill is what a scoop does anyway.
std::shared_ptr<const NodeConstraint> TipHeightBand(std::vector<int> nodes, double height_m,
                                                    double below_m, double above_m, double length_m);

/// Lower <= R_WS column `axis` <= upper (Constraint 14: the blade normal
/// Fn = R e_z, axis 2; the blade direction R e_x, axis 0). Components whose
/// bounds are both infinite are not rows.
std::shared_ptr<const NodeConstraint> BladeAxisBox(std::string name, std::vector<int> nodes, int axis,
                                                   const Eigen::Vector3d& lower,
                                                   const Eigen::Vector3d& upper);

/// Nodes first..last inclusive.
std::vector<int> NodeRange(int first, int last);

}  // namespace spatula::planner
