#include "planner/robot_model.h"

#include <cmath>
#include <limits>
#include <vector>

#include "common/demand.h"

namespace spatula::planner {
namespace {

Eigen::Matrix3d QuatToMatrix(const mjtNum* quat) {
  mjtNum mat[9];
  mju_quat2Mat(mat, quat);
  Eigen::Matrix3d R;
  R << mat[0], mat[1], mat[2], mat[3], mat[4], mat[5], mat[6], mat[7], mat[8];
  return R;
}

Eigen::Vector3d ToVec3(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// Adds a rigid body of mass m2, centre c2 and central inertia I2 (all in the
// link frame) to the link's mass, centre and central inertia (parallel axes).
void MergeInertia(double m2, const Eigen::Vector3d& c2, const Eigen::Matrix3d& I2,
                  LinkParams* link) {
  const double m1 = link->mass_kg;
  const double m = m1 + m2;
  if (m <= 0) return;
  const Eigen::Vector3d c = (m1 * link->p_BCm + m2 * c2) / m;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                   d * d.transpose()));
  };
  link->I_BCm_B = link->I_BCm_B + shift(m1, link->p_BCm - c) + I2 + shift(m2, c2 - c);
  link->p_BCm = c;
  link->mass_kg = m;
}

template <typename T>
Mat3<T> AxisAngle(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  Eigen::Matrix3d K;
  K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  const Eigen::Matrix3d K2 = K * K;
  const T s = sin(angle);
  const T c1 = T(1) - cos(angle);
  Mat3<T> R;
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      // Skip the structural zeros: for taped scalars every operation costs.
      T entry = (r == col) ? T(1) : T(0);
      if (K(r, col) != 0) entry = entry + s * K(r, col);
      if (K2(r, col) != 0) entry = entry + c1 * K2(r, col);
      R(r, col) = entry;
    }
  }
  return R;
}

std::string BodyName(const mjModel* m, int b) {
  const char* n = mj_id2name(m, mjOBJ_BODY, b);
  return std::string(n ? n : "(unnamed)");
}

// The bodies from the world (excluded) to `site`'s body, top down.
std::vector<int> ChainToSite(const mjModel* m, int site) {
  std::vector<int> chain;
  for (int b = m->site_bodyid[site]; b != 0; b = m->body_parentid[b]) chain.push_back(b);
  return std::vector<int>(chain.rbegin(), chain.rend());
}

// Why joint `j` of body `b` cannot be the hinge of link `link` (0-based)
// of the arm that ends at `site_name`, or "": eq. (1) models one plain hinge
// per link, six in all.
std::string UnsupportedJoint(const mjModel* m, int b, int j, int link, const std::string& site_name) {
  const char* jn = mj_id2name(m, mjOBJ_JOINT, j);
  if (m->jnt_type[j] != mjJNT_HINGE) {
    return "robot model: joint '" + std::string(jn ? jn : "?") + "' of body '" + BodyName(m, b) +
           "' is not a hinge";
  }
  if (link >= kNumJoints) {
    return "robot model: more than 6 joints between the world and site '" + site_name + "'";
  }
  const int dof = m->jnt_dofadr[j];
  if (m->dof_frictionloss[dof] != 0 || m->jnt_stiffness[j] != 0) {
    return "robot model: joint '" + std::string(jn ? jn : "?") +
           "' has frictionloss or stiffness, which eq. (1) does not model";
  }
  return "";
}

// The link that body `b`'s hinge `j` moves, its frame at (R_PB, p_PB) in
// the previous link's; its mass is added after (MergeBodyInertia).
LinkParams LinkOfHinge(const mjModel* m, int b, int j, const Eigen::Matrix3d& R_PB, const Eigen::Vector3d& p_PB) {
  const char* jn = mj_id2name(m, mjOBJ_JOINT, j);
  const int dof = m->jnt_dofadr[j];
  LinkParams L;
  L.body_name = BodyName(m, b);
  L.joint_name = jn ? jn : "";
  L.p_PB = p_PB;
  L.R_PB = R_PB;
  L.axis_B = ToVec3(m->jnt_axis + 3 * j).normalized();
  L.p_BJ = ToVec3(m->jnt_pos + 3 * j);
  L.armature_kgm2 = m->dof_armature[dof];
  L.damping_nms = m->dof_damping[dof];
  const double inf = std::numeric_limits<double>::infinity();
  L.q_min_rad = m->jnt_limited[j] ? m->jnt_range[2 * j] : -inf;
  L.q_max_rad = m->jnt_limited[j] ? m->jnt_range[2 * j + 1] : inf;
  L.qpos_adr = m->jnt_qposadr[j];
  L.dof_adr = dof;
  return L;
}

// Body `b`, at (R_body_in_link, p_body_in_link) in its link's frame, adds
// its mass and inertia to the link.
void MergeBodyInertia(const mjModel* m, int b, const Eigen::Matrix3d& R_body_in_link,
                      const Eigen::Vector3d& p_body_in_link, LinkParams* link) {
  const Eigen::Matrix3d R_inertia = R_body_in_link * QuatToMatrix(m->body_iquat + 4 * b);
  const Eigen::Vector3d c = p_body_in_link + R_body_in_link * ToVec3(m->body_ipos + 3 * b);
  const Eigen::Matrix3d I = R_inertia * ToVec3(m->body_inertia + 3 * b).asDiagonal() *
                            R_inertia.transpose();
  MergeInertia(m->body_mass[b], c, I, link);
}

// A body hanging off the moving part of the chain (from top_down[first_moving]
// on) would be missed by RNEA: the message naming it, or "".
std::string BranchOffTheArm(const mjModel* m, const std::vector<int>& top_down, int first_moving_index) {
  for (int b = 1; b < m->nbody; ++b) {
    bool on_chain = false, parent_moves = false;
    for (size_t k = 0; k < top_down.size(); ++k) {
      if (top_down[k] == b) on_chain = true;
      if (top_down[k] == m->body_parentid[b] && static_cast<int>(k) >= first_moving_index) {
        parent_moves = true;
      }
    }
    if (parent_moves && !on_chain) {
      return "robot model: body '" + BodyName(m, b) + "' branches off the arm at '" +
             BodyName(m, m->body_parentid[b]) + "'; the arm must be a serial chain";
    }
  }
  return "";
}

}  // namespace

template <typename T>
struct RobotModel::LinkState {
  Mat3<T> R_WB;  // link orientation
  Vec3<T> p_WB;  // link frame origin, m
  Vec3<T> z_W;   // joint axis, unit
  Vec3<T> p_WJ;  // joint anchor, m
  Vec3<T> w_W;   // angular velocity, rad/s
  Vec3<T> alpha_W;  // angular acceleration, rad/s^2
  Vec3<T> v_WJ;  // velocity of the anchor point, m/s
  Vec3<T> a_WJ;  // acceleration of the anchor point, m/s^2
};

std::optional<RobotModel> RobotModel::FromMjModel(const mjModel* m,
                                                  const std::string& site_name,
                                                  std::string* error) {
  SPATULA_DEMAND(m != nullptr && error != nullptr);
  const int site = mj_name2id(m, mjOBJ_SITE, site_name.c_str());
  if (site < 0) {
    *error = "robot model: no site '" + site_name + "' in the model";
    return std::nullopt;
  }
  // The chain from the world to the site's body, top down.
  const std::vector<int> top_down = ChainToSite(m, site);

  RobotModel robot;
  robot.gravity_W_ = ToVec3(m->opt.gravity);
  // Walk the chain: each hinge starts a link; bodies without a joint are
  // merged into the link they ride on. Pose of the current body in frame F:
  // the last jointed link, or the world.
  Eigen::Matrix3d R_acc = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_acc = Eigen::Vector3d::Zero();
  int link = -1;
  int first_moving_index = -1;
  for (size_t k = 0; k < top_down.size(); ++k) {
    const int b = top_down[k];
    const Eigen::Matrix3d R_Fb = R_acc * QuatToMatrix(m->body_quat + 4 * b);
    const Eigen::Vector3d p_Fb = p_acc + R_acc * ToVec3(m->body_pos + 3 * b);
    const int njnt = m->body_jntnum[b];
    if (njnt > 1) {
      *error = "robot model: body '" + BodyName(m, b) + "' has " + std::to_string(njnt) +
               " joints; the arm needs one hinge per link";
      return std::nullopt;
    }
    Eigen::Matrix3d R_body_in_link = R_Fb;
    Eigen::Vector3d p_body_in_link = p_Fb;
    if (njnt == 1) {
      const int j = m->body_jntadr[b];
      if (const std::string why = UnsupportedJoint(m, b, j, link + 1, site_name); !why.empty()) {
        *error = why;
        return std::nullopt;
      }
      ++link;
      if (first_moving_index < 0) first_moving_index = static_cast<int>(k);
      robot.links_[link] = LinkOfHinge(m, b, j, R_Fb, p_Fb);
      R_acc.setIdentity();
      p_acc.setZero();
      R_body_in_link.setIdentity();
      p_body_in_link.setZero();
    } else {
      R_acc = R_Fb;
      p_acc = p_Fb;
    }
    // This body's inertia joins the current link (bodies before link 1 do not move).
    if (link >= 0) MergeBodyInertia(m, b, R_body_in_link, p_body_in_link, &robot.links_[link]);
  }
  if (link != kNumJoints - 1) {
    *error = "robot model: found " + std::to_string(link + 1) +
             " hinge joints between the world and site '" + site_name + "', need 6";
    return std::nullopt;
  }
  // Any body hanging off the moving part of the chain would be missed by RNEA.
  if (const std::string why = BranchOffTheArm(m, top_down, first_moving_index); !why.empty()) {
    *error = why;
    return std::nullopt;
  }
  // The site in the frame of link 6.
  robot.R_L6S_ = R_acc * QuatToMatrix(m->site_quat + 4 * site);
  robot.p_L6S_ = p_acc + R_acc * ToVec3(m->site_pos + 3 * site);
  return robot;
}

JointVec<double> RobotModel::q_min() const {
  JointVec<double> q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = links_[i].q_min_rad;
  return q;
}

JointVec<double> RobotModel::q_max() const {
  JointVec<double> q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = links_[i].q_max_rad;
  return q;
}

template <typename T>
void RobotModel::ForwardPass(const JointVec<T>& q, const JointVec<T>& qd,
                             const JointVec<T>& qdd,
                             std::array<LinkState<T>, kNumJoints>* out) const {
  // Parent of link 1 is the world, at rest. A base acceleration (RNEA's
  // gravity trick) would add the same vector to every a_WJ: BackwardPass adds
  // it there, so that one pass serves the dynamics and the site.
  Mat3<T> R_WP = Mat3<T>::Identity();
  Vec3<T> p_WP = Vec3<T>::Zero();
  Vec3<T> w_P = Vec3<T>::Zero(), alpha_P = Vec3<T>::Zero();
  Vec3<T> p_WJP = Vec3<T>::Zero(), v_JP = Vec3<T>::Zero(), a_JP = Vec3<T>::Zero();
  for (int i = 0; i < kNumJoints; ++i) {
    const LinkParams& L = links_[i];
    LinkState<T>& s = (*out)[i];
    const Mat3<T> R_WB0 = R_WP * L.R_PB.template cast<T>();
    s.R_WB = R_WB0 * AxisAngle<T>(L.axis_B, q[i]);
    // The anchor is fixed in the parent; the hinge turns the link about it.
    s.p_WJ = p_WP + R_WP * (L.p_PB + L.R_PB * L.p_BJ).template cast<T>();
    s.p_WB = s.p_WJ - s.R_WB * L.p_BJ.template cast<T>();
    s.z_W = R_WB0 * L.axis_B.template cast<T>();
    const Vec3<T> r = s.p_WJ - p_WJP;
    s.w_W = w_P + s.z_W * qd[i];
    s.alpha_W = alpha_P + s.z_W * qdd[i] + w_P.cross(s.z_W * qd[i]);
    s.v_WJ = v_JP + w_P.cross(r);
    s.a_WJ = a_JP + alpha_P.cross(r) + w_P.cross(w_P.cross(r));
    R_WP = s.R_WB;
    p_WP = s.p_WB;
    w_P = s.w_W;
    alpha_P = s.alpha_W;
    p_WJP = s.p_WJ;
    v_JP = s.v_WJ;
    a_JP = s.a_WJ;
  }
}

template <typename T>
void RobotModel::SitePose(const JointVec<T>& q, Vec3<T>* p_WS, Mat3<T>* R_WS) const {
  Mat3<T> R_WB = Mat3<T>::Identity();
  Vec3<T> p_WB = Vec3<T>::Zero();
  for (int i = 0; i < kNumJoints; ++i) {
    const LinkParams& L = links_[i];
    const Mat3<T> R_WB0 = R_WB * L.R_PB.template cast<T>();
    const Vec3<T> p_WJ = p_WB + R_WB * (L.p_PB + L.R_PB * L.p_BJ).template cast<T>();
    R_WB = R_WB0 * AxisAngle<T>(L.axis_B, q[i]);
    p_WB = p_WJ - R_WB * L.p_BJ.template cast<T>();
  }
  *p_WS = p_WB + R_WB * p_L6S_.template cast<T>();
  *R_WS = R_WB * R_L6S_.template cast<T>();
}

template <typename T>
SiteMotion<T> RobotModel::SiteKinematics(const JointVec<T>& q, const JointVec<T>& qd,
                                         const JointVec<T>& qdd) const {
  std::array<LinkState<T>, kNumJoints> s;
  ForwardPass<T>(q, qd, qdd, &s);
  return SiteFromLinks<T>(s);
}

template <typename T>
SiteMotion<T> RobotModel::SiteFromLinks(const std::array<LinkState<T>, kNumJoints>& s) const {
  const LinkState<T>& e = s[kNumJoints - 1];
  SiteMotion<T> out;
  out.p_WS = e.p_WB + e.R_WB * p_L6S_.template cast<T>();
  out.R_WS = e.R_WB * R_L6S_.template cast<T>();
  const Vec3<T> r = out.p_WS - e.p_WJ;
  out.w_WS = e.w_W;
  out.alpha_WS = e.alpha_W;
  out.v_WS = e.v_WJ + e.w_W.cross(r);
  out.a_WS = e.a_WJ + e.alpha_W.cross(r) + e.w_W.cross(e.w_W.cross(r));
  return out;
}

template <typename T>
JointVec<T> RobotModel::InverseDynamics(const JointVec<T>& q, const JointVec<T>& qd,
                                        const JointVec<T>& qdd) const {
  std::array<LinkState<T>, kNumJoints> s;
  ForwardPass<T>(q, qd, qdd, &s);
  return BackwardPass<T>(s, qd, qdd, -gravity_W_);
}

template <typename T>
JointVec<T> RobotModel::InverseDynamicsAndSite(const JointVec<T>& q, const JointVec<T>& qd,
                                               const JointVec<T>& qdd, SiteMotion<T>* site) const {
  std::array<LinkState<T>, kNumJoints> s;
  ForwardPass<T>(q, qd, qdd, &s);
  *site = SiteFromLinks<T>(s);
  return BackwardPass<T>(s, qd, qdd, -gravity_W_);
}

template <typename T>
JointVec<T> RobotModel::BackwardPass(const std::array<LinkState<T>, kNumJoints>& s,
                                     const JointVec<T>& qd, const JointVec<T>& qdd,
                                     const Eigen::Vector3d& a_base_W) const {
  // Force and moment (about the joint anchor) that link i-1 exerts on link
  // i, which carries everything beyond it.
  Vec3<T> f_child = Vec3<T>::Zero(), n_child = Vec3<T>::Zero();
  Vec3<T> p_WJ_child = Vec3<T>::Zero();
  JointVec<T> u;
  for (int i = kNumJoints - 1; i >= 0; --i) {
    const LinkParams& L = links_[i];
    const LinkState<T>& si = s[i];
    const Vec3<T> rc = si.p_WB + si.R_WB * L.p_BCm.template cast<T>() - si.p_WJ;
    // The base acceleration comes last, as the forward pass would have carried
    // it; its zero components record nothing on a tape.
    const Vec3<T> a_c =
        si.a_WJ + si.alpha_W.cross(rc) + si.w_W.cross(si.w_W.cross(rc)) + a_base_W.template cast<T>();
    // Euler's equation about the centre of mass, in the link frame (fewer
    // products than forming R I R^T), then back to the world.
    const Mat3<T> R_BW = si.R_WB.transpose();
    const Vec3<T> w_B = R_BW * si.w_W, alpha_B = R_BW * si.alpha_W;
    const Eigen::Matrix3d& I_B = L.I_BCm_B;
    const Vec3<T> n_cm_B = I_B.template cast<T>() * alpha_B + w_B.cross(I_B.template cast<T>() * w_B);
    const Vec3<T> f_own = a_c * T(L.mass_kg);
    Vec3<T> n = si.R_WB * n_cm_B + rc.cross(f_own) + n_child;
    if (i < kNumJoints - 1) n += (p_WJ_child - si.p_WJ).cross(f_child);
    const Vec3<T> f = f_own + f_child;
    u[i] = si.z_W.dot(n) + T(L.armature_kgm2) * qdd[i] + T(L.damping_nms) * qd[i];
    f_child = f;
    n_child = n;
    p_WJ_child = si.p_WJ;
  }
  return u;
}

Eigen::Matrix<double, kNumJoints, kNumJoints> RobotModel::MassMatrix(
    const JointVec<double>& q) const {
  // With zero velocity and no gravity, u = D(q) qdd: unit qdd gives a column.
  Eigen::Matrix<double, kNumJoints, kNumJoints> D;
  const JointVec<double> zero = JointVec<double>::Zero();
  for (int c = 0; c < kNumJoints; ++c) {
    std::array<LinkState<double>, kNumJoints> s;
    ForwardPass<double>(q, zero, JointVec<double>::Unit(c), &s);
    D.col(c) = BackwardPass<double>(s, zero, JointVec<double>::Unit(c), Eigen::Vector3d::Zero());
  }
  return D;
}

Eigen::Matrix<double, 6, kNumJoints> RobotModel::SiteJacobian(const JointVec<double>& q) const {
  Eigen::Matrix<double, 6, kNumJoints> J;
  const JointVec<double> zero = JointVec<double>::Zero();
  for (int c = 0; c < kNumJoints; ++c) {
    const SiteMotion<double> s = SiteKinematics<double>(q, JointVec<double>::Unit(c), zero);
    J.block<3, 1>(0, c) = s.v_WS;
    J.block<3, 1>(3, c) = s.w_WS;
  }
  return J;
}

// The scalars the planner uses.
#define SPATULA_INSTANTIATE(T)                                                      \
  template void RobotModel::SitePose<T>(const JointVec<T>&, Vec3<T>*, Mat3<T>*) const; \
  template SiteMotion<T> RobotModel::SiteKinematics<T>(                             \
      const JointVec<T>&, const JointVec<T>&, const JointVec<T>&) const;            \
  template JointVec<T> RobotModel::InverseDynamics<T>(                              \
      const JointVec<T>&, const JointVec<T>&, const JointVec<T>&) const;            \
  template JointVec<T> RobotModel::InverseDynamicsAndSite<T>(                       \
      const JointVec<T>&, const JointVec<T>&, const JointVec<T>&, SiteMotion<T>*) const;
SPATULA_INSTANTIATE(double)
SPATULA_INSTANTIATE(NodeAutoDiff)
SPATULA_INSTANTIATE(NodeJet)
SPATULA_INSTANTIATE(NodeFwd)
SPATULA_INSTANTIATE(NodeRev)
SPATULA_INSTANTIATE(NodeRevJet)
#undef SPATULA_INSTANTIATE

}  // namespace spatula::planner
