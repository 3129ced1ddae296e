#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planner/robot_model.h"
#include "planner/types.h"

namespace spatula::planner {

/// What a node constraint sees at one collocation node: the joint state and
/// the spatula site's motion computed from it (world frame, SiteMotion).
template <typename T>
struct NodeInput {
  JointVec<T> q, qd, qdd;  ///< rad, rad/s, rad/s^2
  SiteMotion<T> site;
};

/// A vector function of one node's (q, qd, qdd) with bounds lower <= f <= upper,
/// imposed at a set of nodes. Behaviours build their constraints (Constraints
/// 1, 8-15) from these; the transcription differentiates them exactly on a
/// tape (NodeRev). Equality rows have lower == upper.
class NodeConstraint {
 public:
  NodeConstraint(std::string name, std::vector<int> nodes, Eigen::VectorXd lower,
                 Eigen::VectorXd upper)
      : name_(std::move(name)), nodes_(std::move(nodes)), lower_(std::move(lower)),
        upper_(std::move(upper)) {}
  virtual ~NodeConstraint() = default;

  /// Group name for reports, e.g. "friction cone" or "end position".
  const std::string& name() const { return name_; }
  /// Node indices (0..N) where it holds.
  const std::vector<int>& nodes() const { return nodes_; }
  int rows() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Writes rows() values to `out`.
  virtual void Evaluate(const NodeInput<double>& in, double* out) const = 0;
  /// With NodeRev the rows are recorded on the active tape (values carry
  /// the Jacobian; the tape gives the Hessian).
  virtual void Evaluate(const NodeInput<NodeRev>& in, NodeRev* out) const = 0;

 private:
  std::string name_;
  std::vector<int> nodes_;
  Eigen::VectorXd lower_, upper_;
};

/// A NodeConstraint from a generic lambda `f(const NodeInput<T>&, T* out)`.
template <class F>
class NodeConstraintFn final : public NodeConstraint {
 public:
  NodeConstraintFn(std::string name, std::vector<int> nodes, Eigen::VectorXd lower,
                   Eigen::VectorXd upper, F f)
      : NodeConstraint(std::move(name), std::move(nodes), std::move(lower), std::move(upper)),
        f_(std::move(f)) {}
  void Evaluate(const NodeInput<double>& in, double* out) const override { f_(in, out); }
  void Evaluate(const NodeInput<NodeRev>& in, NodeRev* out) const override { f_(in, out); }

 private:
  F f_;
};

template <class F>
std::shared_ptr<const NodeConstraint> MakeNodeConstraint(std::string name, std::vector<int> nodes,
                                                         Eigen::VectorXd lower,
                                                         Eigen::VectorXd upper, F f) {
  return std::make_shared<NodeConstraintFn<F>>(std::move(name), std::move(nodes),
                                               std::move(lower), std::move(upper), std::move(f));
}

}  // namespace spatula::planner
