#include "planner/condensed_nlp.h"

#include <algorithm>
#include <cmath>

#include "common/demand.h"

namespace spatula::planner {

namespace {
constexpr int kQ = 0, kQd = 1, kQdd = 2;  // StateRow kinds, as offsets of 6 in the node state
}  // namespace

std::vector<std::pair<std::string, std::string>> CondensedNlp::IpoptOptions() const {
  return {{"nlp_scaling_method", "none"}, {"kappa_d", "0"}};
}

CondensedNlp::CondensedNlp(const RobotModel& robot, SegmentSpec spec) : nodes_(robot, std::move(spec)) {
  const SegmentSpec& sp = nodes_.spec();
  const int n = sp.num_nodes;
  const int N = n - 1;
  for (int i = 0; i < n; ++i) basis_.push_back(EvaluateBernstein(static_cast<double>(i) / N));
  // alpha_1 = q_start + T qd_start / 6 is linear in T: inside the range at
  // both time bounds means inside it for every T, and then P stays inside.
  std::array<bool, kNumJoints> range_rows{};
  for (int j = 0; j < kNumJoints; ++j) {
    for (double T : {sp.t_min_s, sp.t_max_s}) {
      const double a1 = sp.q_start[j] + T * sp.qd_start[j] / kBezierDegree;
      if (a1 < sp.q_lower[j] || a1 > sp.q_upper[j]) range_rows[j] = true;
    }
  }
  auto add_row = [this](const std::string& group, int node, double lo, double hi) {
    rows_.push_back({group, node});
    g_lower_.push_back(lo);
    g_upper_.push_back(hi);
    return static_cast<int>(rows_.size()) - 1;
  };
  const std::vector<RowInfo>& paper_rows = nodes_.row_info();
  blocks_.resize(n);
  for (int i = 0; i < n; ++i) {
    NodeBlock& block = blocks_[i];
    block.first_row = static_cast<int>(rows_.size());
    for (int j = 0; j < kNumJoints; ++j) add_row("torque limit (Constraint 5)", i, -sp.u_limit[j], sp.u_limit[j]);
    for (const auto& [c, first] : nodes_.node_constraints(i)) {
      const NodeConstraint& con = *sp.constraints[c];
      for (int r = 0; r < con.rows(); ++r) add_row(paper_rows[first + r].group, i, con.lower()[r], con.upper()[r]);
    }
    block.num_node_rows = static_cast<int>(rows_.size()) - block.first_row;
    for (int j = 0; j < kNumJoints; ++j) {
      if (range_rows[j] && i > 0 && i < N) {
        block.state_rows.push_back({kQ, j, add_row("joint range (Constraint 4)", i, sp.q_lower[j], sp.q_upper[j])});
      }
    }
    for (int j = 0; j < kNumJoints; ++j) {
      if (i > 0 && !(i == N && sp.end_at_rest)) {
        block.state_rows.push_back(
            {kQd, j, add_row("joint speed limit (Constraint 4)", i, -sp.qd_limit[j], sp.qd_limit[j])});
      }
    }
    for (int j = 0; j < kNumJoints; ++j) {
      block.state_rows.push_back(
          {kQdd, j, add_row("joint acceleration limit (Constraint 4)", i, -sp.qdd_limit[j], sp.qdd_limit[j])});
    }
  }
  if (sp.end_at_rest) {
    end_rest_row_ = static_cast<int>(rows_.size());
    for (int j = 0; j < kNumJoints; ++j) add_row("at rest at the end (alpha_6 = alpha_5)", N, 0, 0);
  }

  // Jacobian structure, in the order JacobianValues emits.
  for (int i = 0; i < n; ++i) {
    const NodeBlock& block = blocks_[i];
    for (int r = 0; r < block.num_node_rows; ++r) {
      for (int v = 0; v < kNumVars; ++v) {
        jac_rows_.push_back(block.first_row + r);
        jac_cols_.push_back(v);
      }
    }
    for (const auto& [kind, j, row] : block.state_rows) {
      for (int k = 2; k < kBezierCoeffs; ++k) {
        jac_rows_.push_back(row);
        jac_cols_.push_back(alpha_index(k, j));
      }
      jac_rows_.push_back(row);
      jac_cols_.push_back(T_index());
    }
  }
  if (end_rest_row_ >= 0) {
    for (int j = 0; j < kNumJoints; ++j) {
      jac_rows_.push_back(end_rest_row_ + j);
      jac_cols_.push_back(alpha_index(kBezierDegree, j));
      jac_rows_.push_back(end_rest_row_ + j);
      jac_cols_.push_back(alpha_index(kBezierDegree - 1, j));
    }
  }
  x_paper_.assign(nodes_.num_vars(), 0.0);
  state_.resize(n);
  sums_.resize(n);
}

void CondensedNlp::VariableBounds(double* lo, double* hi) const {
  const SegmentSpec& sp = nodes_.spec();
  for (int k = 2; k < kBezierCoeffs; ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      lo[alpha_index(k, j)] = sp.q_lower[j];
      hi[alpha_index(k, j)] = sp.q_upper[j];
    }
  }
  // Constraint 15: q_N = P(1) = alpha_6.
  if (sp.fix_end_q) {
    for (int j = 0; j < kNumJoints; ++j) lo[alpha_index(kBezierDegree, j)] = hi[alpha_index(kBezierDegree, j)] = sp.q_end[j];
  }
  lo[T_index()] = sp.t_min_s;
  hi[T_index()] = sp.t_max_s;
}

void CondensedNlp::ConstraintBounds(double* lo, double* hi) const {
  std::copy(g_lower_.begin(), g_lower_.end(), lo);
  std::copy(g_upper_.begin(), g_upper_.end(), hi);
}

void CondensedNlp::JacobianStructure(int* rows, int* cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
}

void CondensedNlp::HessianStructure(int* rows, int* cols) const {
  int nz = 0;
  for (int r = 0; r < kNumVars; ++r) {
    for (int c = 0; c <= r; ++c, ++nz) {
      rows[nz] = r;
      cols[nz] = c;
    }
  }
}

const std::vector<double>& CondensedNlp::NodePoint(const double* z) {
  const SegmentSpec& sp = nodes_.spec();
  const double T = z[T_index()];
  for (int i = 0; i < sp.num_nodes; ++i) {
    const BernsteinBasis& B = basis_[i];
    for (int j = 0; j < kNumJoints; ++j) {
      const double q0 = sp.q_start[j], v = sp.qd_start[j];
      double s0 = q0 * (B.b[0] + B.b[1]), s1 = q0 * (B.db[0] + B.db[1]), s2 = q0 * (B.ddb[0] + B.ddb[1]);
      for (int k = 2; k < kBezierCoeffs; ++k) {
        const double a = z[alpha_index(k, j)];
        s0 += a * B.b[k];
        s1 += a * B.db[k];
        s2 += a * B.ddb[k];
      }
      // alpha_1 = q_start + T qd_start / 6.
      sums_[i][j] = s1;
      sums_[i][kNumJoints + j] = s2;
      state_[i][j] = s0 + T * v * B.b[1] / kBezierDegree;
      state_[i][kNumJoints + j] = s1 / T + v * B.db[1] / kBezierDegree;
      state_[i][2 * kNumJoints + j] = s2 / (T * T) + v * B.ddb[1] / (kBezierDegree * T);
      x_paper_[nodes_.q_index(i, j)] = state_[i][j];
      x_paper_[nodes_.qd_index(i, j)] = state_[i][kNumJoints + j];
      x_paper_[nodes_.qdd_index(i, j)] = state_[i][2 * kNumJoints + j];
    }
  }
  return x_paper_;
}

void CondensedNlp::Evaluate(const double* z, bool with_derivatives) {
  if (z_cached_.empty() || !std::equal(z_cached_.begin(), z_cached_.end(), z)) {
    z_cached_.assign(z, z + kNumVars);
    NodePoint(z);
  }
  nodes_.EvaluateNodeRows(x_paper_.data(), with_derivatives);
}

CondensedNlp::NodeStateMap CondensedNlp::NodeStateJacobianParts(int i, double T) const {
  const SegmentSpec& sp = nodes_.spec();
  const BernsteinBasis& B = basis_[i];
  NodeStateMap J;
  for (int m = 0; m < kBezierCoeffs - 2; ++m) {
    J.D(0, m) = B.b[m + 2];
    J.D(1, m) = B.db[m + 2] / T;
    J.D(2, m) = B.ddb[m + 2] / (T * T);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const double v = sp.qd_start[j];
    J.t[j] = v * B.b[1] / kBezierDegree;
    J.t[kNumJoints + j] = -sums_[i][j] / (T * T);
    J.t[2 * kNumJoints + j] = -2 * sums_[i][kNumJoints + j] / (T * T * T) - v * B.ddb[1] / (kBezierDegree * T * T);
  }
  return J;
}

CondensedNlp::ZVector CondensedNlp::ApplyTranspose(const NodeStateMap& J, const NodeVector& v) {
  ZVector out;
  // alpha_index(m + 2, j) = 6 m + j: block m of out is sum_a D(a, m) v_a.
  for (int m = 0; m < kBezierCoeffs - 2; ++m) {
    out.segment<kNumJoints>(kNumJoints * m) = J.D(0, m) * v.segment<kNumJoints>(0) +
                                               J.D(1, m) * v.segment<kNumJoints>(kNumJoints) +
                                               J.D(2, m) * v.segment<kNumJoints>(2 * kNumJoints);
  }
  out[T_index()] = J.t.dot(v);
  return out;
}

void CondensedNlp::AddCongruence(const NodeStateMap& J, const Eigen::Matrix<double, kJetVars, kJetVars>& N,
                                 HessianMatrix* H) {
  constexpr int kM = kBezierCoeffs - 2, n6 = kNumJoints;
  using Block = Eigen::Matrix<double, kNumJoints, kNumJoints>;
  // P_(a, m') = sum_b N_ab D(b, m'): the 6 x 6 blocks of N (D (x) I).
  Block P[3][kM];
  for (int a = 0; a < 3; ++a) {
    for (int mp = 0; mp < kM; ++mp) {
      P[a][mp] = J.D(0, mp) * N.block<n6, n6>(n6 * a, 0) + J.D(1, mp) * N.block<n6, n6>(n6 * a, n6) +
                 J.D(2, mp) * N.block<n6, n6>(n6 * a, 2 * n6);
    }
  }
  // alpha-alpha: block (m, m') = sum_a D(a, m) P_(a, m').
  for (int m = 0; m < kM; ++m) {
    for (int mp = 0; mp < kM; ++mp) {
      H->block<n6, n6>(n6 * m, n6 * mp) += J.D(0, m) * P[0][mp] + J.D(1, m) * P[1][mp] + J.D(2, m) * P[2][mp];
    }
  }
  // The T row and column: J^T N t, and t^T N t.
  const NodeVector Nt = N * J.t;
  const ZVector c = ApplyTranspose(J, Nt);
  H->col(T_index()).head<kNumFree>() += c.head<kNumFree>();
  H->row(T_index()).head<kNumFree>() += c.head<kNumFree>().transpose();
  (*H)(T_index(), T_index()) += c[T_index()];
}

double CondensedNlp::Cost(const double* z) {
  Evaluate(z, /*with_derivatives=*/false);
  const SegmentSpec& sp = nodes_.spec();
  double torque = 0, speed = 0;
  for (int i = 0; i < sp.num_nodes; ++i) {
    const std::vector<double>& u = nodes_.node_values(i);
    for (int j = 0; j < kNumJoints; ++j) {
      torque += u[j] * u[j];
      speed += state_[i][kNumJoints + j] * state_[i][kNumJoints + j];
    }
  }
  return sp.torque_weight * torque + sp.velocity_weight * speed + sp.time_weight * z[T_index()];
}

void CondensedNlp::CostGradient(const double* z, double* grad) {
  Evaluate(z, /*with_derivatives=*/true);
  const SegmentSpec& sp = nodes_.spec();
  Eigen::Map<Eigen::Matrix<double, kNumVars, 1>> g(grad);
  g.setZero();
  for (int i = 0; i < sp.num_nodes; ++i) {
    const std::vector<double>& u = nodes_.node_values(i);
    const std::vector<NodeFwd::Grad>& du = nodes_.node_gradients(i);
    Eigen::Matrix<double, kJetVars, 1> gx = Eigen::Matrix<double, kJetVars, 1>::Zero();
    for (int j = 0; j < kNumJoints; ++j) {
      gx += 2 * sp.torque_weight * u[j] * du[j];
      gx[kNumJoints + j] += 2 * sp.velocity_weight * state_[i][kNumJoints + j];
    }
    g += ApplyTranspose(NodeStateJacobianParts(i, z[T_index()]), gx);
  }
  g[T_index()] += sp.time_weight;
}

double CondensedNlp::StateValue(int i, int kind, int j) const { return state_[i][kNumJoints * kind + j]; }

void CondensedNlp::Constraints(const double* z, double* g) {
  Evaluate(z, /*with_derivatives=*/false);
  const SegmentSpec& sp = nodes_.spec();
  for (int i = 0; i < sp.num_nodes; ++i) {
    const NodeBlock& block = blocks_[i];
    const std::vector<double>& values = nodes_.node_values(i);
    std::copy(values.begin(), values.begin() + block.num_node_rows, g + block.first_row);
    for (const auto& [kind, j, row] : block.state_rows) g[row] = StateValue(i, kind, j);
  }
  if (end_rest_row_ >= 0) {
    for (int j = 0; j < kNumJoints; ++j) {
      g[end_rest_row_ + j] = z[alpha_index(kBezierDegree, j)] - z[alpha_index(kBezierDegree - 1, j)];
    }
  }
}

void CondensedNlp::JacobianValues(const double* z, double* values) {
  Evaluate(z, /*with_derivatives=*/true);
  const SegmentSpec& sp = nodes_.spec();
  int nz = 0;
  for (int i = 0; i < sp.num_nodes; ++i) {
    const NodeBlock& block = blocks_[i];
    const NodeStateMap J = NodeStateJacobianParts(i, z[T_index()]);
    const std::vector<NodeFwd::Grad>& grads = nodes_.node_gradients(i);
    for (int r = 0; r < block.num_node_rows; ++r) {
      Eigen::Map<ZVector>(values + nz) = ApplyTranspose(J, grads[r]);
      nz += kNumVars;
    }
    for (const auto& [kind, j, row] : block.state_rows) {
      const int x_row = kNumJoints * kind + j;
      for (int k = 2; k < kBezierCoeffs; ++k) values[nz++] = J.D(kind, k - 2);
      values[nz++] = J.t[x_row];
    }
  }
  if (end_rest_row_ >= 0) {
    for (int j = 0; j < kNumJoints; ++j) {
      values[nz++] = 1.0;
      values[nz++] = -1.0;
    }
  }
  SPATULA_DEMAND(nz == jacobian_nonzeros());
}

void CondensedNlp::HessianValues(const double* z, double sigma, const double* lambda, double* values) {
  Evaluate(z, /*with_derivatives=*/true);
  const SegmentSpec& sp = nodes_.spec();
  const double T = z[T_index()];
  HessianMatrix H = HessianMatrix::Zero();
  std::vector<double> weights;
  SegmentNlp::NodeHessianMatrix node_hessian;
  for (int i = 0; i < sp.num_nodes; ++i) {
    const NodeBlock& block = blocks_[i];
    const std::vector<double>& u = nodes_.node_values(i);
    const std::vector<NodeFwd::Grad>& grads = nodes_.node_gradients(i);
    // Weights of the node rows' second derivatives: the multipliers, and the
    // cost's sigma w_u sum u_j^2 through u_j's own curvature.
    weights.assign(lambda + block.first_row, lambda + block.first_row + block.num_node_rows);
    for (int j = 0; j < kNumJoints; ++j) weights[j] += 2 * sigma * sp.torque_weight * u[j];
    nodes_.NodeHessian(i, weights.data(), &node_hessian);
    // The cost's Gauss-Newton part and its speed term, exact.
    Eigen::Matrix<double, kJetVars, 1> first_order = Eigen::Matrix<double, kJetVars, 1>::Zero();
    for (int r = 0; r < block.num_node_rows; ++r) first_order += weights[r] * grads[r];
    for (int j = 0; j < kNumJoints; ++j) {
      node_hessian += (2 * sigma * sp.torque_weight) * grads[j] * grads[j].transpose();
      node_hessian(kNumJoints + j, kNumJoints + j) += 2 * sigma * sp.velocity_weight;
      first_order[kNumJoints + j] += 2 * sigma * sp.velocity_weight * state_[i][kNumJoints + j];
    }
    for (const auto& [kind, j, row] : block.state_rows) first_order[kNumJoints * kind + j] += lambda[row];
    AddCongruence(NodeStateJacobianParts(i, z[T_index()]), node_hessian, &H);
    // The node states' own curvature in T: qd = S1 / T + ..., qdd = S2 / T^2 + ...
    const BernsteinBasis& B = basis_[i];
    for (int j = 0; j < kNumJoints; ++j) {
      const double v = sp.qd_start[j];
      const double s1 = sums_[i][j], s2 = sums_[i][kNumJoints + j];
      const double e_qd = first_order[kNumJoints + j], e_qdd = first_order[2 * kNumJoints + j];
      H(T_index(), T_index()) += e_qd * 2 * s1 / (T * T * T) +
                                 e_qdd * (6 * s2 / (T * T * T * T) + v * B.ddb[1] / (3 * T * T * T));
      for (int k = 2; k < kBezierCoeffs; ++k) {
        const double h = e_qd * (-B.db[k] / (T * T)) + e_qdd * (-2 * B.ddb[k] / (T * T * T));
        H(T_index(), alpha_index(k, j)) += h;
        H(alpha_index(k, j), T_index()) += h;
      }
    }
  }
  int nz = 0;
  for (int r = 0; r < kNumVars; ++r) {
    for (int c = 0; c <= r; ++c) values[nz++] = H(r, c);
  }
}

void CondensedNlp::Pack(const NodeTrajectory& traj, double* z) const {
  SPATULA_DEMAND(traj.num_nodes() == nodes_.spec().num_nodes);
  for (int k = 2; k < kBezierCoeffs; ++k) {
    for (int j = 0; j < kNumJoints; ++j) z[alpha_index(k, j)] = traj.alpha(k, j);
  }
  z[T_index()] = traj.T;
}

NodeTrajectory CondensedNlp::Unpack(const double* z) {
  Evaluate(z, /*with_derivatives=*/false);
  const SegmentSpec& sp = nodes_.spec();
  const int n = sp.num_nodes;
  NodeTrajectory traj;
  traj.q.resize(n, kNumJoints);
  traj.qd.resize(n, kNumJoints);
  traj.qdd.resize(n, kNumJoints);
  traj.u.resize(n, kNumJoints);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kNumJoints; ++j) {
      traj.q(i, j) = state_[i][j];
      traj.qd(i, j) = state_[i][kNumJoints + j];
      traj.qdd(i, j) = state_[i][2 * kNumJoints + j];
      traj.u(i, j) = nodes_.node_values(i)[j];
    }
  }
  const double T = z[T_index()];
  for (int j = 0; j < kNumJoints; ++j) {
    traj.alpha(0, j) = sp.q_start[j];
    traj.alpha(1, j) = sp.q_start[j] + T * sp.qd_start[j] / kBezierDegree;
    for (int k = 2; k < kBezierCoeffs; ++k) traj.alpha(k, j) = z[alpha_index(k, j)];
  }
  traj.T = T;
  return traj;
}

}  // namespace spatula::planner
