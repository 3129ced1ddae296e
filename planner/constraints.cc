#include "planner/constraints.h"

#include <cmath>
#include <limits>

#include "planner/burger_flight.h"

namespace spatula::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Acceleration of the point p_S (blade frame, m) of the blade, m/s^2, world:
// a_WS + alpha x r + w x (w x r) with r = R_WS p_S.
template <typename In>
auto PointAcceleration(const In& in, const Eigen::Vector3d& p_S) {
  using T = std::decay_t<decltype(in.site.p_WS[0])>;
  const Vec3<T> r = in.site.R_WS * p_S.template cast<T>();
  return Vec3<T>(in.site.a_WS + in.site.alpha_WS.cross(r) + in.site.w_WS.cross(in.site.w_WS.cross(r)));
}

// Constraint 8 with the acceleration `accel(in)` (world, m/s^2) of the point
// where the burger rides.
template <typename Accel>
std::shared_ptr<const NodeConstraint> ConeAt(std::string name, std::vector<int> nodes, double mu, ConeModel model,
                                             const Eigen::Vector3d& gravity_W, Accel accel) {
  const int rows = ConeRowCount(model);
  return MakeNodeConstraint(std::move(name), std::move(nodes), Eigen::VectorXd::Zero(rows),
                            Eigen::VectorXd::Constant(rows, kInf),
                            [mu, model, gravity_W, accel](const auto& in, auto* out) {
                              FrictionConeRows(model, mu, in.site.R_WS, accel(in), gravity_W, out);
                            });
}

}  // namespace

std::vector<int> NodeRange(int first, int last) {
  std::vector<int> nodes;
  for (int i = first; i <= last; ++i) nodes.push_back(i);
  return nodes;
}

std::shared_ptr<const NodeConstraint> SitePositionBox(std::string name, std::vector<int> nodes,
                                                      const Eigen::Vector3d& lower,
                                                      const Eigen::Vector3d& upper) {
  return MakeNodeConstraint(std::move(name), std::move(nodes), lower, upper,
                            [](const auto& in, auto* out) {
                              for (int r = 0; r < 3; ++r) out[r] = in.site.p_WS[r];
                            });
}

std::shared_ptr<const NodeConstraint> BurgerLanding(std::string name, std::vector<int> nodes,
                                                    const Eigen::Vector3d& p_SB, double z_land_m,
                                                    const Eigen::Vector3d& gravity_W, const Eigen::Vector2d& lower,
                                                    const Eigen::Vector2d& upper, double max_top_face_z) {
  return MakeNodeConstraint(std::move(name), std::move(nodes), Eigen::Vector3d(lower.x(), lower.y(), -kInf),
                            Eigen::Vector3d(upper.x(), upper.y(), max_top_face_z),
                            [p_SB, z_land_m, gravity_W](const auto& in, auto* out) {
                              const auto flight = PredictBurgerFlight(in.site, p_SB, z_land_m, gravity_W);
                              out[0] = flight.p_land_W.x();
                              out[1] = flight.p_land_W.y();
                              out[2] = flight.n_land_W.z();
                            });
}

std::shared_ptr<const NodeConstraint> SiteOrientationEquals(std::string name, std::vector<int> nodes,
                                                            const Eigen::Matrix3d& R_target) {
  const Eigen::Matrix3d Rt = R_target.transpose();
  return MakeNodeConstraint(std::move(name), std::move(nodes), Eigen::Vector3d::Zero(),
                            Eigen::Vector3d::Zero(), [Rt](const auto& in, auto* out) {
                              using T = std::decay_t<decltype(out[0])>;
                              const Mat3<T> E = Rt.template cast<T>() * in.site.R_WS;
                              out[0] = 0.5 * (E(2, 1) - E(1, 2));
                              out[1] = 0.5 * (E(0, 2) - E(2, 0));
                              out[2] = 0.5 * (E(1, 0) - E(0, 1));
                            });
}

std::shared_ptr<const NodeConstraint> SiteEulerBox(std::string name, std::vector<int> nodes,
                                                   const Eigen::Vector3d& lower,
                                                   const Eigen::Vector3d& upper) {
  return MakeNodeConstraint(std::move(name), std::move(nodes), lower, upper,
                            [](const auto& in, auto* out) {
                              using T = std::decay_t<decltype(out[0])>;
                              const Vec3<T> o = EulerZYXFromRotation<T>(in.site.R_WS);
                              for (int r = 0; r < 3; ++r) out[r] = o[r];
                            });
}

std::shared_ptr<const NodeConstraint> SiteSpeedAndAcceleration(std::vector<int> nodes,
                                                               double speed_m_s, double accel_m_s2) {
  return MakeNodeConstraint("spatula speed and acceleration (Constraint 1)", std::move(nodes),
                            Eigen::Vector2d(-kInf, -kInf),
                            Eigen::Vector2d(speed_m_s * speed_m_s, accel_m_s2 * accel_m_s2),
                            [](const auto& in, auto* out) {
                              out[0] = in.site.v_WS.squaredNorm();
                              out[1] = in.site.a_WS.squaredNorm();
                            });
}

std::shared_ptr<const NodeConstraint> FrictionCone(std::vector<int> nodes, double mu, ConeModel model,
                                                   const Eigen::Vector3d& gravity_W) {
  return ConeAt("friction cone", std::move(nodes), mu, model, gravity_W,
                [](const auto& in) { return in.site.a_WS; });
}

std::shared_ptr<const NodeConstraint> BladeNormalPush(std::string name, std::vector<int> nodes,
                                                      const Eigen::Vector3d& p_S, const Eigen::Vector3d& gravity_W,
                                                      double lower, double upper) {
  return MakeNodeConstraint(std::move(name), std::move(nodes), Eigen::VectorXd::Constant(1, lower),
                            Eigen::VectorXd::Constant(1, upper), [p_S, gravity_W](const auto& in, auto* out) {
                              using T = std::decay_t<decltype(out[0])>;
                              const Vec3<T> f = PointAcceleration(in, p_S) - gravity_W.template cast<T>();
                              out[0] = in.site.R_WS.col(2).dot(f);
                            });
}

std::shared_ptr<const NodeConstraint> FrictionConeAt(std::vector<int> nodes, double mu, ConeModel model,
                                                     const Eigen::Vector3d& gravity_W, const Eigen::Vector3d& p_S) {
  return ConeAt("friction cone where the burger rides", std::move(nodes), mu, model, gravity_W,
                [p_S](const auto& in) { return PointAcceleration(in, p_S); });
}

std::shared_ptr<const NodeConstraint> BladeCornersAbove(std::string name, std::vector<int> nodes,
                                                        double z_min, double length_m, double width_m) {
  const double hl = 0.5 * length_m, hw = 0.5 * width_m;
  return MakeNodeConstraint(std::move(name), std::move(nodes), Eigen::Vector4d::Constant(z_min),
                            Eigen::Vector4d::Constant(kInf), [hl, hw](const auto& in, auto* out) {
                              const auto& R = in.site.R_WS;
                              const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, 1, -1};
                              for (int c = 0; c < 4; ++c) {
                                out[c] = in.site.p_WS[2] + R(2, 0) * (sx[c] * hl) + R(2, 1) * (sy[c] * hw);
                              }
                            });
}

std::shared_ptr<const NodeConstraint> SiteNearVerticalPlane(std::string name, std::vector<int> nodes,
                                                            const Eigen::Vector3d& p_from_W,
                                                            const Eigen::Vector3d& p_to_W, double max_offset_m) {
  const Eigen::Vector2d d = (p_to_W - p_from_W).head<2>();
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized();
  const Eigen::Vector2d p0 = p_from_W.head<2>();
  return MakeNodeConstraint(std::move(name), std::move(nodes), Eigen::VectorXd::Constant(1, -max_offset_m),
                            Eigen::VectorXd::Constant(1, max_offset_m), [n, p0](const auto& in, auto* out) {
                              out[0] = n.x() * (in.site.p_WS[0] - p0.x()) + n.y() * (in.site.p_WS[1] - p0.y());
                            });
}

std::shared_ptr<const NodeConstraint> TipHeightBand(std::vector<int> nodes, double height_m,
                                                    double below_m, double above_m, double length_m) {
  const double hl = 0.5 * length_m;
  return MakeNodeConstraint("blade tip on the grill (Constraint 12)", std::move(nodes),
                            Eigen::VectorXd::Constant(1, height_m - below_m),
                            Eigen::VectorXd::Constant(1, height_m + above_m),
                            [hl](const auto& in, auto* out) {
                              out[0] = in.site.p_WS[2] + in.site.R_WS(2, 0) * hl;
                            });
}

std::shared_ptr<const NodeConstraint> BladeAxisBox(std::string name, std::vector<int> nodes, int axis,
                                                   const Eigen::Vector3d& lower,
                                                   const Eigen::Vector3d& upper) {
  // Only the components with a finite bound become rows: a bound of +-1 on a
  // unit vector's component is vacuous and, worse, degenerate (its gradient
  // vanishes where it would be active), which stalls Ipopt.
  std::vector<int> components;
  for (int r = 0; r < 3; ++r) {
    if (std::isfinite(lower[r]) || std::isfinite(upper[r])) components.push_back(r);
  }
  Eigen::VectorXd lo(components.size()), hi(components.size());
  for (size_t k = 0; k < components.size(); ++k) {
    lo[k] = lower[components[k]];
    hi[k] = upper[components[k]];
  }
  return MakeNodeConstraint(std::move(name), std::move(nodes), lo, hi,
                            [axis, components](const auto& in, auto* out) {
                              for (size_t k = 0; k < components.size(); ++k) {
                                out[k] = in.site.R_WS(components[k], axis);
                              }
                            });
}

}  // namespace spatula::planner
