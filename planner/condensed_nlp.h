#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "planner/bezier.h"
#include "planner/robot_model.h"
#include "planner/segment_nlp.h"

namespace spatula::planner {

/// The condensed transcription of a SegmentSpec: the same task with the joint
/// path itself the Bezier polynomial, q(t) = P(t / T).
///
/// Why it is the same problem: with the output initial conditions of eq. (18)
/// pinned (y(0) = 0, ydot(0) = 0) and the output dynamics of Constraint 7
/// (ydd + 2 eps yd + eps^2 y = 0), the output stays zero, so q = P(t) along
/// the whole segment. The paper's transcription reaches that through 547
/// variables, the collocation defects (eqs. 8-9), the output rows and the
/// dynamics rows (Constraint 2); here the node states follow from the
/// control points directly,
///   q_i = P(s_i),  qd_i = P'(s_i) / T,  qdd_i = P''(s_i) / T^2,  s_i = i / N,
/// the torques are inverse dynamics at those states (implicit in the paper,
/// explicit here), and alpha_0 = q_start, alpha_1 = q_start + T qd_start / 6
/// are fixed by the start state (eq. 18 once more). What remains free are
/// alpha_2..alpha_6 and T: 31 variables.
///
/// Rows: per node i, the torque limits (Constraint 5 on u = ID(q, qd, qdd))
/// and the node constraints, evaluated on the same tapes as the paper's
/// transcription; the speed and acceleration limits (Constraint 4) at every
/// node where they are not fixed by the start or the end; the joint range at
/// the nodes only where the start velocity can carry alpha_1 outside it (the
/// convex hull of control points inside the range keeps P inside it
/// otherwise, and alpha_2..6 are bounded like the paper's); and alpha_6 =
/// alpha_5 when the segment ends at rest. The trajectory is the polynomial
/// itself, so it has no collocation error; the paper's transcription agrees
/// with it to the accuracy of Hermite-Simpson on a degree-6 path (tested).
class CondensedNlp final : public SegmentTranscription {
 public:
  CondensedNlp(const RobotModel& robot, SegmentSpec spec);

  int num_vars() const override { return kNumVars; }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  int jacobian_nonzeros() const override { return static_cast<int>(jac_rows_.size()); }
  int hessian_nonzeros() const override { return kNumVars * (kNumVars + 1) / 2; }
  const SegmentSpec& spec() const override { return nodes_.spec(); }
  const std::vector<RowInfo>& row_info() const override { return rows_; }

  void VariableBounds(double* x_lower, double* x_upper) const override;
  void ConstraintBounds(double* g_lower, double* g_upper) const override;
  void JacobianStructure(int* rows, int* cols) const override;
  void HessianStructure(int* rows, int* cols) const override;

  double Cost(const double* x) override;
  void CostGradient(const double* x, double* grad) override;
  void Constraints(const double* x, double* g) override;
  void JacobianValues(const double* x, double* values) override;
  void HessianValues(const double* x, double sigma, const double* lambda, double* values) override;

  void Pack(const NodeTrajectory& traj, double* x) const override;
  NodeTrajectory Unpack(const double* x) override;
  /// No NLP scaling: Ipopt's gradient-based scaling divides each row by its
  /// largest gradient entry at the start, and here every torque and node
  /// row depends on all 31 variables with gradients of 1e2..1e5, so scaling
  /// distorts the problem (it doubled the iterations). Also kappa_d 0: no
  /// linear damping of the variables and slacks bounded on one side
  /// (Ipopt's default 1e-5), which shortens the condensed flip's tail of
  /// slow solves and leaves the other segments alone.
  std::vector<std::pair<std::string, std::string>> IpoptOptions() const override;

  /// alpha_2..alpha_6 of every joint, and T.
  static constexpr int kNumFree = (kBezierCoeffs - 2) * kNumJoints;
  static constexpr int kNumVars = kNumFree + 1;

  /// Index of control point alpha_k (k = 2..6) of joint j, and of T.
  static int alpha_index(int k, int j) { return kNumJoints * (k - 2) + j; }
  static int T_index() { return kNumFree; }

 private:
  static constexpr int kJetVars = SegmentNlp::kJetVars;
  using HessianMatrix = Eigen::Matrix<double, kNumVars, kNumVars>;
  using NodeVector = Eigen::Matrix<double, kJetVars, 1>;
  using ZVector = Eigen::Matrix<double, kNumVars, 1>;

  // d(q_i, qd_i, qdd_i)/dz at node i, at the point NodePoint last filled in
  // (whose duration is T), has the form J = [D (x) I_6 | t]: state
  // (kind a, joint j) depends on alpha_{m+2} of joint j alone, with the same
  // weight D(a, m) for every joint (the Bernstein basis and its derivatives
  // over T and T^2), and on T through t. The products below use that form:
  // a fifth of the multiplications of the dense 18 x 31 matrix.
  struct NodeStateMap {
    Eigen::Matrix<double, 3, kBezierCoeffs - 2> D;
    NodeVector t;
  };
  NodeStateMap NodeStateJacobianParts(int i, double T) const;
  // J^T v for a node-state vector v.
  static ZVector ApplyTranspose(const NodeStateMap& J, const NodeVector& v);
  // H += J^T N J for a symmetric node matrix N.
  static void AddCongruence(const NodeStateMap& J, const Eigen::Matrix<double, kJetVars, kJetVars>& N,
                            HessianMatrix* H);

  struct NodeBlock {
    int first_row = 0;  // the node rows (torques, then node constraints)
    int num_node_rows = 0;
    // (kind: 0 q, 1 qd, 2 qdd; joint; row) of the state-limit rows here.
    std::vector<std::array<int, 3>> state_rows;
  };

  // The paper-layout point of z: node states (q, qd, qdd) filled in, u zero.
  const std::vector<double>& NodePoint(const double* z);
  void Evaluate(const double* z, bool with_derivatives);
  double StateValue(int i, int kind, int j) const;

  SegmentNlp nodes_;  // evaluates the node rows on its tapes
  std::vector<BernsteinBasis> basis_;
  std::vector<NodeBlock> blocks_;
  std::vector<RowInfo> rows_;
  std::vector<double> g_lower_, g_upper_;
  int end_rest_row_ = -1;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<double> x_paper_;  // scratch of NodePoint
  std::vector<double> z_cached_;
  // Node states at the cached z: row i = (q, qd, qdd).
  std::vector<Eigen::Matrix<double, kJetVars, 1>> state_;
  // At the cached z, per node: S1_j = sum_k alpha_kj B'_k(s_i) and S2_j the
  // same with B'', alpha_1 taken as q_start (its T qd_start / 6 part apart):
  // qd = S1 / T + ..., qdd = S2 / T^2 + ... (entries j and 6 + j).
  std::vector<std::array<double, 2 * kNumJoints>> sums_;
};

}  // namespace spatula::planner
