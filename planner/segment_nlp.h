#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "common/node_trajectory.h"
#include "planner/bezier.h"
#include "planner/node_constraint.h"
#include "planner/robot_model.h"
#include "planner/types.h"

namespace spatula::planner {

/// Joint trajectory sampled at the collocation nodes, row i = node i.
using spatula::NodeTrajectory;

/// One sub-behaviour's NLP (eq. 28): everything but the behaviour-specific
/// node constraints is common (Constraints 2-7, 16).
struct SegmentSpec {
  std::string name;
  int num_nodes = 21;  ///< N + 1; N must be even (Hermite-Simpson intervals)
  JointVec<double> q_start = JointVec<double>::Zero();   ///< Constraint 16, rad
  JointVec<double> qd_start = JointVec<double>::Zero();  ///< Constraint 16, rad/s
  double t_min_s = 0.2, t_max_s = 3.0;  ///< Constraint 6
  double epsilon = 10.0;  ///< output convergence rate of Constraint 7, 1/s
  double torque_weight = 1.0;  ///< cost weight on sum of u_i^2 (eq. 6)
  double time_weight = 0.0;    ///< optional cost weight on T, (N m)^2 / s
  /// Optional cost weight on each joint's speed squared at every node,
  /// (N m s / rad)^2: sum_i sum_j w_j qd_ij^2 beside the torque term.
  double velocity_weight = 0.0;
  /// Constraint 4 and 5 bounds.
  JointVec<double> q_lower, q_upper, qd_limit, qdd_limit, u_limit;
  bool end_at_rest = false;  ///< qd_N = 0
  bool fix_end_q = false;    ///< q_N = q_end (Constraint 15)
  JointVec<double> q_end = JointVec<double>::Zero();
  std::vector<std::shared_ptr<const NodeConstraint>> constraints;

  bool IsValid(std::string* error) const;
};

/// What one constraint row is, for reports ("friction cone at node 7").
struct RowInfo {
  std::string group;
  int node = -1;  ///< -1 when the row is not tied to one node
};

/// What Ipopt needs of a segment's NLP, whichever transcription of the
/// SegmentSpec it is: sizes, bounds, values and exact sparse first and second
/// derivatives, and the mapping to and from the node trajectory.
class SegmentTranscription {
 public:
  virtual ~SegmentTranscription() = default;
  virtual int num_vars() const = 0;
  virtual int num_constraints() const = 0;
  virtual int jacobian_nonzeros() const = 0;
  virtual int hessian_nonzeros() const = 0;
  virtual const SegmentSpec& spec() const = 0;
  virtual const std::vector<RowInfo>& row_info() const = 0;

  virtual void VariableBounds(double* x_lower, double* x_upper) const = 0;
  virtual void ConstraintBounds(double* g_lower, double* g_upper) const = 0;
  virtual void JacobianStructure(int* rows, int* cols) const = 0;
  /// Lower triangle (row >= col).
  virtual void HessianStructure(int* rows, int* cols) const = 0;

  virtual double Cost(const double* x) = 0;
  virtual void CostGradient(const double* x, double* grad) = 0;
  virtual void Constraints(const double* x, double* g) = 0;
  virtual void JacobianValues(const double* x, double* values) = 0;
  /// sigma * Hessian(cost) + sum_r lambda_r Hessian(g_r), lower triangle.
  virtual void HessianValues(const double* x, double sigma, const double* lambda, double* values) = 0;

  virtual void Pack(const NodeTrajectory& traj, double* x) const = 0;
  virtual NodeTrajectory Unpack(const double* x) = 0;

  /// Ipopt options this transcription is solved with, set after
  /// BaseIpoptOptions and before a warm start's and the caller's.
  virtual std::vector<std::pair<std::string, std::string>> IpoptOptions() const { return {}; }
};

/// The paper's transcription of a SegmentSpec into an NLP with exact sparse
/// first and second derivatives. Variables, per node i: (q_i, qd_i, qdd_i, u_i), then
/// alpha (7 x 6, row-major by coefficient), then T: 21*24 + 42 + 1 = 547.
/// Constraint rows, in order: dynamics (eq. 7) per node; Hermite-Simpson per
/// interval (eqs. 8-9: the midpoint defect, then Simpson's rule); outputs
/// (eq. 18) per node; y(0) = 0 and ydot(0) = 0; then the node constraints.
class SegmentNlp final : public SegmentTranscription {
 public:
  SegmentNlp(const RobotModel& robot, SegmentSpec spec);

  int num_vars() const override { return num_vars_; }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  int jacobian_nonzeros() const override { return static_cast<int>(jac_rows_.size()); }
  int hessian_nonzeros() const override { return static_cast<int>(hess_rows_.size()); }
  const SegmentSpec& spec() const override { return spec_; }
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

  /// Node times t_i = i T / N for duration T.
  Eigen::VectorXd NodeTimes(double T) const;

  int q_index(int node, int j) const { return kNodeVars * node + j; }
  int qd_index(int node, int j) const { return kNodeVars * node + kNumJoints + j; }
  int qdd_index(int node, int j) const { return kNodeVars * node + 2 * kNumJoints + j; }
  int u_index(int node, int j) const { return kNodeVars * node + 3 * kNumJoints + j; }
  int alpha_index(int k, int j) const { return alpha_offset_ + kNumJoints * k + j; }
  int T_index() const { return num_vars_ - 1; }
  /// Component c (0..11) of the collocated state x = (q, qd) at a node, and
  /// of its derivative xdot = (qd, qdd): the indices eqs. (8)-(9) work on.
  int x_index(int node, int c) const {
    return c < kNumJoints ? q_index(node, c) : qd_index(node, c - kNumJoints);
  }
  int xdot_index(int node, int c) const {
    return c < kNumJoints ? qd_index(node, c) : qdd_index(node, c - kNumJoints);
  }

  // Node-level results, shared with the condensed transcription, which
  // evaluates the same rows at the nodes of its own trajectory.
  static constexpr int kJetVars = 3 * kNumJoints;
  using NodeHessianMatrix = Eigen::Matrix<double, kJetVars, kJetVars>;
  /// Evaluates every node's rows at `x` (cached: a no-op when `x` is unchanged).
  void EvaluateNodeRows(const double* x, bool with_derivatives) { EvaluateNodes(x, with_derivatives); }
  /// Node i's rows: the 6 inverse-dynamics torques, then its node
  /// constraints' rows in the order of node_constraints(i).
  const std::vector<double>& node_values(int i) const { return node_values_[i]; }
  /// Their gradients with respect to (q_i, qd_i, qdd_i); after derivatives.
  const std::vector<NodeFwd::Grad>& node_gradients(int i) const { return node_grads_[i]; }
  /// (constraint index, first row of the NLP) per node constraint at node i.
  const std::vector<std::pair<int, int>>& node_constraints(int i) const { return node_constraints_[i]; }
  /// sum_r weights[r] Hessian(row r of node i) over (q_i, qd_i, qdd_i), full
  /// symmetric; after derivatives.
  void NodeHessian(int i, const double* weights, NodeHessianMatrix* hessian);

 private:
  static constexpr int kNodeVars = 4 * kNumJoints;
  // Sweeps node i's tape back from `weights` on its rows into adjoint_ and
  // adjoint_tangent_.
  void SweepNodeTape(int i, const double* weights);
  // Hessian entry (a, b) of node i after SweepNodeTape(i, ...).
  double NodeHessianEntry(int i, int a, int b) const;

  // The dynamics and node-constraint rows at every node for the point `x`:
  // values only (doubles, cheap: line-search trial points) or with exact
  // gradients. With derivatives each node's rows are recorded on its tape
  // (NodeRev, planner/hessian_tape.h): its forward tangents are the Jacobian
  // rows, and HessianValues sweeps the tapes back with Ipopt's multipliers.
  // Recomputed only when x changes or derivatives are asked for.
  void EvaluateNodes(const double* x, bool with_derivatives);
  // Emits the Jacobian in one fixed order: structure when `values` is null.
  void EmitJacobian(const double* x, double* values);

  const RobotModel& robot_;
  SegmentSpec spec_;
  int num_vars_ = 0;
  int alpha_offset_ = 0;
  int num_intervals_ = 0;
  std::vector<BernsteinBasis> basis_;  // per node at s_i = i/N
  std::vector<RowInfo> rows_;
  std::vector<double> g_lower_, g_upper_;
  int collocation_row_ = 0, output_row_ = 0, initial_row_ = 0, node_constraint_row_ = 0;
  // Node constraints active at each node: (constraint index, first row).
  std::vector<std::vector<std::pair<int, int>>> node_constraints_;

  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<std::vector<int>> node_hess_slot_;  // per node, packed 18x18 -> slot
  std::vector<int> t_row_slot_;                   // (T, var) slot per var, -1 if none
  std::vector<int> u_diag_slot_;                  // per node*6+j

  // Cache of the node jets.
  std::vector<double> cached_x_;
  bool cached_derivatives_ = false;
  // Per node: the 6 dynamics rows, then the node constraints' rows.
  std::vector<std::vector<double>> node_values_;
  std::vector<std::vector<NodeFwd::Grad>> node_grads_;  // d row / d (q, qd, qdd)
  std::vector<HessianTape<kJetVars>> tapes_;            // per node
  std::vector<std::vector<double>> tangents_;           // per node: its tape's forward tangents
  std::vector<double> adjoint_, adjoint_tangent_;       // scratch: one tape's reverse sweep
  std::vector<char> touched_;                           // which rows of adjoint_tangent_ it set
  std::vector<std::vector<int>> output_ids_;            // per node and row: tape entry, -1 if constant
  std::vector<std::array<int, 3 * kNumJoints>> input_ids_;  // per node: tape entries of (q, qd, qdd)
};

}  // namespace spatula::planner
