#include "planner/segment_nlp.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "common/demand.h"

namespace spatula::planner {

bool SegmentSpec::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (num_nodes < 3 || (num_nodes - 1) % 2 != 0) {
    msg << name << ": num_nodes = " << num_nodes << " must be odd and >= 3 (N even)";
  } else if (!(t_min_s > 0) || !(t_max_s >= t_min_s)) {
    msg << name << ": time bounds [" << t_min_s << ", " << t_max_s << "] s must satisfy 0 < min <= max";
  } else if (!(epsilon > 0)) {
    msg << name << ": epsilon = " << epsilon << " must be > 0";
  } else if (!q_start.allFinite() || !qd_start.allFinite()) {
    msg << name << ": start state is not finite";
  } else {
    for (int j = 0; j < kNumJoints; ++j) {
      if (q_start[j] < q_lower[j] - 1e-9 || q_start[j] > q_upper[j] + 1e-9) {
        msg << name << ": start q[" << j << "] = " << q_start[j] << " rad is outside ["
            << q_lower[j] << ", " << q_upper[j] << "]";
        break;
      }
    }
    for (const auto& c : constraints) {
      for (int node : c->nodes()) {
        if (node < 0 || node >= num_nodes) {
          msg << name << ": constraint '" << c->name() << "' at node " << node
              << " outside 0.." << num_nodes - 1;
          break;
        }
      }
    }
  }
  *error = msg.str();
  return error->empty();
}

SegmentNlp::SegmentNlp(const RobotModel& robot, SegmentSpec spec)
    : robot_(robot), spec_(std::move(spec)) {
  std::string error;
  SPATULA_DEMAND(spec_.IsValid(&error));
  const int n = spec_.num_nodes;
  const int N = n - 1;
  num_intervals_ = N / 2;
  alpha_offset_ = kNodeVars * n;
  num_vars_ = alpha_offset_ + kBezierCoeffs * kNumJoints + 1;
  for (int i = 0; i < n; ++i) basis_.push_back(EvaluateBernstein(static_cast<double>(i) / N));

  // Constraint rows and their bounds.
  auto add_rows = [this](int count, const std::string& group, int node, double lo, double hi) {
    for (int r = 0; r < count; ++r) {
      rows_.push_back({group, node});
      g_lower_.push_back(lo);
      g_upper_.push_back(hi);
    }
  };
  for (int i = 0; i < n; ++i) add_rows(kNumJoints, "dynamics (eq. 7)", i, 0, 0);
  collocation_row_ = static_cast<int>(rows_.size());
  for (int k = 0; k < num_intervals_; ++k) {
    add_rows(2 * kNumJoints, "collocation defect (eq. 8)", 2 * k + 1, 0, 0);
    add_rows(2 * kNumJoints, "collocation Simpson (eq. 8)", 2 * k + 1, 0, 0);
  }
  output_row_ = static_cast<int>(rows_.size());
  for (int i = 0; i < n; ++i) add_rows(kNumJoints, "output dynamics (eq. 18)", i, 0, 0);
  initial_row_ = static_cast<int>(rows_.size());
  add_rows(2 * kNumJoints, "output initial conditions (eq. 18)", 0, 0, 0);
  node_constraint_row_ = static_cast<int>(rows_.size());
  node_constraints_.assign(n, {});
  for (int c = 0; c < static_cast<int>(spec_.constraints.size()); ++c) {
    const NodeConstraint& con = *spec_.constraints[c];
    for (int node : con.nodes()) {
      node_constraints_[node].push_back({c, static_cast<int>(rows_.size())});
      for (int r = 0; r < con.rows(); ++r) {
        rows_.push_back({con.name(), node});
        g_lower_.push_back(con.lower()[r]);
        g_upper_.push_back(con.upper()[r]);
      }
    }
  }

  EmitJacobian(nullptr, nullptr);  // records the Jacobian structure

  // Hessian structure: a dense lower block per node over (q, qd, qdd), the u
  // diagonal (cost), and the T row against every qd, qdd, alpha and T itself.
  // These entries are distinct (the node blocks are disjoint, and none holds
  // u or T), so each gets its own slot; the check after the loops holds the
  // layout to that. (A map from (row, column) to slot was 9 % of a warm plan.)
  auto slot = [&](int r, int c) {
    if (r < c) std::swap(r, c);
    hess_rows_.push_back(r);
    hess_cols_.push_back(c);
    return static_cast<int>(hess_rows_.size()) - 1;
  };
  node_hess_slot_.assign(n, std::vector<int>(NodeJet::kPacked));
  u_diag_slot_.assign(n * kNumJoints, -1);
  t_row_slot_.assign(num_vars_, -1);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < kJetVars; ++a) {
      for (int b = 0; b <= a; ++b) {
        node_hess_slot_[i][NodeJet::Packed(a, b)] = slot(kNodeVars * i + a, kNodeVars * i + b);
      }
    }
    for (int j = 0; j < kNumJoints; ++j) u_diag_slot_[i * kNumJoints + j] = slot(u_index(i, j), u_index(i, j));
    for (int j = 0; j < kNumJoints; ++j) {
      t_row_slot_[qd_index(i, j)] = slot(T_index(), qd_index(i, j));
      t_row_slot_[qdd_index(i, j)] = slot(T_index(), qdd_index(i, j));
    }
  }
  for (int v = alpha_offset_; v < num_vars_; ++v) t_row_slot_[v] = slot(T_index(), v);
  std::vector<long long> keys(hess_rows_.size());
  for (size_t k = 0; k < keys.size(); ++k) keys[k] = static_cast<long long>(hess_rows_[k]) * num_vars_ + hess_cols_[k];
  std::sort(keys.begin(), keys.end());
  SPATULA_DEMAND(std::adjacent_find(keys.begin(), keys.end()) == keys.end());
}

Eigen::VectorXd SegmentNlp::NodeTimes(double T) const {
  return Eigen::VectorXd::LinSpaced(spec_.num_nodes, 0.0, T);
}

void SegmentNlp::VariableBounds(double* lo, double* hi) const {
  const int n = spec_.num_nodes;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kNumJoints; ++j) {
      lo[q_index(i, j)] = spec_.q_lower[j];
      hi[q_index(i, j)] = spec_.q_upper[j];
      lo[qd_index(i, j)] = -spec_.qd_limit[j];
      hi[qd_index(i, j)] = spec_.qd_limit[j];
      lo[qdd_index(i, j)] = -spec_.qdd_limit[j];
      hi[qdd_index(i, j)] = spec_.qdd_limit[j];
      lo[u_index(i, j)] = -spec_.u_limit[j];
      hi[u_index(i, j)] = spec_.u_limit[j];
    }
  }
  // Constraint 16 (and 9, 10): the start state is given.
  for (int j = 0; j < kNumJoints; ++j) {
    lo[q_index(0, j)] = hi[q_index(0, j)] = spec_.q_start[j];
    lo[qd_index(0, j)] = hi[qd_index(0, j)] = spec_.qd_start[j];
    if (spec_.end_at_rest) lo[qd_index(n - 1, j)] = hi[qd_index(n - 1, j)] = 0;
    if (spec_.fix_end_q) lo[q_index(n - 1, j)] = hi[q_index(n - 1, j)] = spec_.q_end[j];
  }
  // Bezier control points inside the joint range keep P(t) inside it too
  // (convex hull property); alpha_0 may sit anywhere q_0 is.
  for (int k = 0; k < kBezierCoeffs; ++k) {
    for (int j = 0; j < kNumJoints; ++j) {
      lo[alpha_index(k, j)] = spec_.q_lower[j];
      hi[alpha_index(k, j)] = spec_.q_upper[j];
    }
  }
  lo[T_index()] = spec_.t_min_s;
  hi[T_index()] = spec_.t_max_s;
}

void SegmentNlp::ConstraintBounds(double* lo, double* hi) const {
  std::copy(g_lower_.begin(), g_lower_.end(), lo);
  std::copy(g_upper_.begin(), g_upper_.end(), hi);
}

void SegmentNlp::JacobianStructure(int* rows, int* cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
}

void SegmentNlp::HessianStructure(int* rows, int* cols) const {
  std::copy(hess_rows_.begin(), hess_rows_.end(), rows);
  std::copy(hess_cols_.begin(), hess_cols_.end(), cols);
}

double SegmentNlp::Cost(const double* x) {
  double sum = 0, speed = 0;
  for (int i = 0; i < spec_.num_nodes; ++i) {
    for (int j = 0; j < kNumJoints; ++j) {
      sum += x[u_index(i, j)] * x[u_index(i, j)];
      speed += x[qd_index(i, j)] * x[qd_index(i, j)];
    }
  }
  return spec_.torque_weight * sum + spec_.velocity_weight * speed + spec_.time_weight * x[T_index()];
}

void SegmentNlp::CostGradient(const double* x, double* grad) {
  std::fill(grad, grad + num_vars_, 0.0);
  for (int i = 0; i < spec_.num_nodes; ++i) {
    for (int j = 0; j < kNumJoints; ++j) {
      grad[u_index(i, j)] = 2 * spec_.torque_weight * x[u_index(i, j)];
      grad[qd_index(i, j)] = 2 * spec_.velocity_weight * x[qd_index(i, j)];
    }
  }
  grad[T_index()] = spec_.time_weight;
}

void SegmentNlp::EvaluateNodes(const double* x, bool with_derivatives) {
  const bool same_x = !cached_x_.empty() && std::equal(cached_x_.begin(), cached_x_.end(), x);
  if (same_x && (cached_derivatives_ || !with_derivatives)) return;
  cached_x_.assign(x, x + num_vars_);
  cached_derivatives_ = with_derivatives;
  const int n = spec_.num_nodes;
  node_grads_.resize(n);
  node_values_.resize(n);
  tapes_.resize(n);
  tangents_.resize(n);
  output_ids_.resize(n);
  input_ids_.resize(n);
  for (int i = 0; i < n; ++i) {
    int count = kNumJoints;
    for (const auto& [c, row] : node_constraints_[i]) count += spec_.constraints[c]->rows();
    std::vector<double>& values = node_values_[i];
    values.resize(count);
    if (with_derivatives) {
      HessianTape<kJetVars>& tape = tapes_[i];
      tape.Clear();
      ScopedHessianTape<kJetVars> scope(&tape);
      NodeInput<NodeRev> in;
      for (int j = 0; j < kNumJoints; ++j) {
        in.q[j] = NodeRev::Input(x[q_index(i, j)], j);
        in.qd[j] = NodeRev::Input(x[qd_index(i, j)], kNumJoints + j);
        in.qdd[j] = NodeRev::Input(x[qdd_index(i, j)], 2 * kNumJoints + j);
        input_ids_[i][j] = in.q[j].id;
        input_ids_[i][kNumJoints + j] = in.qd[j].id;
        input_ids_[i][2 * kNumJoints + j] = in.qdd[j].id;
      }
      std::vector<NodeRev> rows(count);
      const JointVec<NodeRev> u = node_constraints_[i].empty()
                                      ? robot_.InverseDynamics<NodeRev>(in.q, in.qd, in.qdd)
                                      : robot_.InverseDynamicsAndSite<NodeRev>(in.q, in.qd, in.qdd, &in.site);
      for (int j = 0; j < kNumJoints; ++j) rows[j] = u[j];
      if (!node_constraints_[i].empty()) {
        int offset = kNumJoints;
        for (const auto& [c, row] : node_constraints_[i]) {
          spec_.constraints[c]->Evaluate(in, rows.data() + offset);
          offset += spec_.constraints[c]->rows();
        }
      }
      // The Jacobian rows are the outputs' tangents.
      std::vector<double>& tangent = tangents_[i];
      tape.Forward(&tangent);
      node_grads_[i].resize(count);
      output_ids_[i].resize(count);
      for (int r = 0; r < count; ++r) {
        values[r] = rows[r].v;
        const int id = rows[r].id;
        output_ids_[i][r] = id;
        if (id < 0) {
          node_grads_[i][r].setZero();
        } else {
          node_grads_[i][r] = Eigen::Map<const NodeFwd::Grad>(tangent.data() + static_cast<size_t>(id) * kJetVars);
        }
      }
    } else {
      NodeInput<double> in;
      for (int j = 0; j < kNumJoints; ++j) {
        in.q[j] = x[q_index(i, j)];
        in.qd[j] = x[qd_index(i, j)];
        in.qdd[j] = x[qdd_index(i, j)];
      }
      const JointVec<double> u = node_constraints_[i].empty()
                                     ? robot_.InverseDynamics<double>(in.q, in.qd, in.qdd)
                                     : robot_.InverseDynamicsAndSite<double>(in.q, in.qd, in.qdd, &in.site);
      for (int j = 0; j < kNumJoints; ++j) values[j] = u[j];
      if (!node_constraints_[i].empty()) {
        int offset = kNumJoints;
        for (const auto& [c, row] : node_constraints_[i]) {
          spec_.constraints[c]->Evaluate(in, values.data() + offset);
          offset += spec_.constraints[c]->rows();
        }
      }
    }
  }
}

void SegmentNlp::Constraints(const double* x, double* g) {
  EvaluateNodes(x, /*with_derivatives=*/false);
  const int n = spec_.num_nodes;
  const double T = x[T_index()];
  const double h = 2.0 * T / (n - 1);  // interval length t_{i+1} - t_{i-1}
  int row = 0;
  // Constraint 2: D qdd + C qd + G - u = 0.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kNumJoints; ++j) g[row++] = node_values_[i][j] - x[u_index(i, j)];
  }
  // Constraint 3: x = (q, qd), xdot = (qd, qdd).
  auto xs = [&](int node, int c) { return x[x_index(node, c)]; };
  auto xd = [&](int node, int c) { return x[xdot_index(node, c)]; };
  for (int k = 0; k < num_intervals_; ++k) {
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    for (int c = 0; c < 2 * kNumJoints; ++c) {
      g[row++] = xs(m, c) - 0.5 * (xs(a, c) + xs(b, c)) - h * (xd(a, c) - xd(b, c)) / 8;
    }
    for (int c = 0; c < 2 * kNumJoints; ++c) {
      g[row++] = xs(b, c) - xs(a, c) - h / 6 * (xd(a, c) + 4 * xd(m, c) + xd(b, c));
    }
  }
  // Constraint 7: ydd + 2 eps yd + eps^2 y = 0 with y = q - P(t).
  const double eps = spec_.epsilon;
  for (int i = 0; i < n; ++i) {
    const BernsteinBasis& B = basis_[i];
    for (int j = 0; j < kNumJoints; ++j) {
      double P = 0, dP = 0, ddP = 0;
      for (int k = 0; k < kBezierCoeffs; ++k) {
        const double a_kj = x[alpha_index(k, j)];
        P += a_kj * B.b[k];
        dP += a_kj * B.db[k];
        ddP += a_kj * B.ddb[k];
      }
      g[row++] = x[qdd_index(i, j)] - ddP / (T * T) +
                 2 * eps * (x[qd_index(i, j)] - dP / T) + eps * eps * (x[q_index(i, j)] - P);
    }
  }
  // y(q_0, 0) = 0 and, times T, ydot(0) = 0: 6 (alpha_1 - alpha_0) - T qd_0 = 0.
  for (int j = 0; j < kNumJoints; ++j) g[row++] = x[alpha_index(0, j)] - x[q_index(0, j)];
  for (int j = 0; j < kNumJoints; ++j) {
    g[row++] = kBezierDegree * (x[alpha_index(1, j)] - x[alpha_index(0, j)]) - T * x[qd_index(0, j)];
  }
  // Behaviour constraints.
  for (int i = 0; i < n; ++i) {
    int offset = kNumJoints;
    for (const auto& [c, first] : node_constraints_[i]) {
      for (int r = 0; r < spec_.constraints[c]->rows(); ++r) g[first + r] = node_values_[i][offset + r];
      offset += spec_.constraints[c]->rows();
    }
  }
  SPATULA_DEMAND(row == node_constraint_row_);
}

void SegmentNlp::EmitJacobian(const double* x, double* values) {
  // With values == nullptr this records the structure into jac_rows_/jac_cols_.
  const bool structure = values == nullptr;
  if (structure) {
    jac_rows_.clear();
    jac_cols_.clear();
  }
  int nz = 0;
  auto emit = [&](int row, int col, double value) {
    if (structure) {
      jac_rows_.push_back(row);
      jac_cols_.push_back(col);
    } else {
      values[nz] = value;
    }
    ++nz;
  };
  const int n = spec_.num_nodes;
  const double T = structure ? 1.0 : x[T_index()];
  const double dh_dT = 2.0 / (n - 1);
  const double h = dh_dT * T;
  auto val = [&](int index) { return structure ? 0.0 : x[index]; };
  int row = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kNumJoints; ++j, ++row) {
      for (int v = 0; v < kJetVars; ++v) {
        emit(row, kNodeVars * i + v, structure ? 0.0 : node_grads_[i][j][v]);
      }
      emit(row, u_index(i, j), -1.0);
    }
  }
  for (int k = 0; k < num_intervals_; ++k) {
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    for (int c = 0; c < 2 * kNumJoints; ++c, ++row) {
      emit(row, x_index(m, c), 1.0);
      emit(row, x_index(a, c), -0.5);
      emit(row, x_index(b, c), -0.5);
      emit(row, xdot_index(a, c), -h / 8);
      emit(row, xdot_index(b, c), h / 8);
      emit(row, T_index(), -dh_dT * (val(xdot_index(a, c)) - val(xdot_index(b, c))) / 8);
    }
    for (int c = 0; c < 2 * kNumJoints; ++c, ++row) {
      emit(row, x_index(b, c), 1.0);
      emit(row, x_index(a, c), -1.0);
      emit(row, xdot_index(a, c), -h / 6);
      emit(row, xdot_index(m, c), -4 * h / 6);
      emit(row, xdot_index(b, c), -h / 6);
      emit(row, T_index(),
           -dh_dT / 6 * (val(xdot_index(a, c)) + 4 * val(xdot_index(m, c)) + val(xdot_index(b, c))));
    }
  }
  const double eps = spec_.epsilon;
  for (int i = 0; i < n; ++i) {
    const BernsteinBasis& B = basis_[i];
    for (int j = 0; j < kNumJoints; ++j, ++row) {
      emit(row, q_index(i, j), eps * eps);
      emit(row, qd_index(i, j), 2 * eps);
      emit(row, qdd_index(i, j), 1.0);
      double dP = 0, ddP = 0;
      for (int k = 0; k < kBezierCoeffs; ++k) {
        emit(row, alpha_index(k, j), -(B.ddb[k] / (T * T) + 2 * eps * B.db[k] / T + eps * eps * B.b[k]));
        dP += val(alpha_index(k, j)) * B.db[k];
        ddP += val(alpha_index(k, j)) * B.ddb[k];
      }
      emit(row, T_index(), 2 * ddP / (T * T * T) + 2 * eps * dP / (T * T));
    }
  }
  for (int j = 0; j < kNumJoints; ++j, ++row) {
    emit(row, alpha_index(0, j), 1.0);
    emit(row, q_index(0, j), -1.0);
  }
  for (int j = 0; j < kNumJoints; ++j, ++row) {
    emit(row, alpha_index(1, j), kBezierDegree);
    emit(row, alpha_index(0, j), -kBezierDegree);
    emit(row, qd_index(0, j), -T);
    emit(row, T_index(), -val(qd_index(0, j)));
  }
  for (int i = 0; i < n; ++i) {
    int offset = kNumJoints;
    for (const auto& [c, first] : node_constraints_[i]) {
      for (int r = 0; r < spec_.constraints[c]->rows(); ++r) {
        for (int v = 0; v < kJetVars; ++v) {
          emit(first + r, kNodeVars * i + v, structure ? 0.0 : node_grads_[i][offset + r][v]);
        }
      }
      offset += spec_.constraints[c]->rows();
    }
  }
}

void SegmentNlp::JacobianValues(const double* x, double* values) {
  EvaluateNodes(x, /*with_derivatives=*/true);
  EmitJacobian(x, values);
}

void SegmentNlp::HessianValues(const double* x, double sigma, const double* lambda, double* values) {
  EvaluateNodes(x, /*with_derivatives=*/true);
  std::fill(values, values + hess_rows_.size(), 0.0);
  const int n = spec_.num_nodes;
  const double T = x[T_index()];
  // Cost.
  for (int i = 0; i < n * kNumJoints; ++i) values[u_diag_slot_[i]] += sigma * 2 * spec_.torque_weight;
  if (spec_.velocity_weight != 0) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < kNumJoints; ++j) {
        values[node_hess_slot_[i][NodeJet::Packed(kNumJoints + j, kNumJoints + j)]] += sigma * 2 * spec_.velocity_weight;
      }
    }
  }
  // Node blocks: the Hessian of sum_r lambda_r f_r(q_i, qd_i, qdd_i) over the
  // dynamics and behaviour rows, by sweeping each node's tape back with the
  // multipliers (forward-over-reverse).
  std::vector<double> weights;
  for (int i = 0; i < n; ++i) {
    weights.assign(node_values_[i].size(), 0.0);
    for (int j = 0; j < kNumJoints; ++j) weights[j] = lambda[kNumJoints * i + j];
    int offset = kNumJoints;
    for (const auto& [c, first] : node_constraints_[i]) {
      for (int r = 0; r < spec_.constraints[c]->rows(); ++r) weights[offset + r] = lambda[first + r];
      offset += spec_.constraints[c]->rows();
    }
    SweepNodeTape(i, weights.data());
    // The two halves of a mixed partial agree to round-off; average them.
    for (int a = 0; a < kJetVars; ++a) {
      for (int b = 0; b <= a; ++b) {
        values[node_hess_slot_[i][NodeJet::Packed(a, b)]] += 0.5 * (NodeHessianEntry(i, a, b) + NodeHessianEntry(i, b, a));
      }
    }
  }
  // Collocation: h = 2T/N multiplies xdot, so each row is bilinear in (T, xdot).
  const double dh_dT = 2.0 / (n - 1);
  int row = collocation_row_;
  for (int k = 0; k < num_intervals_; ++k) {
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    for (int c = 0; c < 2 * kNumJoints; ++c, ++row) {
      values[t_row_slot_[xdot_index(a, c)]] += lambda[row] * (-dh_dT / 8);
      values[t_row_slot_[xdot_index(b, c)]] += lambda[row] * (dh_dT / 8);
    }
    for (int c = 0; c < 2 * kNumJoints; ++c, ++row) {
      values[t_row_slot_[xdot_index(a, c)]] += lambda[row] * (-dh_dT / 6);
      values[t_row_slot_[xdot_index(m, c)]] += lambda[row] * (-4 * dh_dT / 6);
      values[t_row_slot_[xdot_index(b, c)]] += lambda[row] * (-dh_dT / 6);
    }
  }
  // Outputs: P' / T and P'' / T^2.
  const double eps = spec_.epsilon;
  const int t_slot = t_row_slot_[T_index()];
  for (int i = 0; i < n; ++i) {
    const BernsteinBasis& B = basis_[i];
    for (int j = 0; j < kNumJoints; ++j, ++row) {
      double dP = 0, ddP = 0;
      for (int k = 0; k < kBezierCoeffs; ++k) {
        const double a_kj = x[alpha_index(k, j)];
        dP += a_kj * B.db[k];
        ddP += a_kj * B.ddb[k];
        values[t_row_slot_[alpha_index(k, j)]] +=
            lambda[row] * (2 * B.ddb[k] / (T * T * T) + 2 * eps * B.db[k] / (T * T));
      }
      values[t_slot] += lambda[row] * (-6 * ddP / (T * T * T * T) - 4 * eps * dP / (T * T * T));
    }
  }
  // ydot(0) row: -T qd_0.
  row += kNumJoints;
  for (int j = 0; j < kNumJoints; ++j, ++row) values[t_row_slot_[qd_index(0, j)]] += -lambda[row];
  SPATULA_DEMAND(row == node_constraint_row_);
}

void SegmentNlp::SweepNodeTape(int i, const double* weights) {
  const HessianTape<kJetVars>& tape = tapes_[i];
  adjoint_.assign(tape.size(), 0.0);
  for (int r = 0; r < static_cast<int>(output_ids_[i].size()); ++r) {
    const int id = output_ids_[i][r];
    if (id >= 0) adjoint_[id] += weights[r];
  }
  tape.Reverse(tangents_[i], &adjoint_, &adjoint_tangent_, &touched_);
}

double SegmentNlp::NodeHessianEntry(int i, int a, int b) const {
  const int id = input_ids_[i][a];
  return touched_[id] ? adjoint_tangent_[static_cast<size_t>(id) * kJetVars + b] : 0.0;
}

void SegmentNlp::NodeHessian(int i, const double* weights, NodeHessianMatrix* hessian) {
  SPATULA_DEMAND(cached_derivatives_);
  SweepNodeTape(i, weights);
  for (int a = 0; a < kJetVars; ++a) {
    for (int b = 0; b <= a; ++b) {
      const double h = 0.5 * (NodeHessianEntry(i, a, b) + NodeHessianEntry(i, b, a));
      (*hessian)(a, b) = h;
      (*hessian)(b, a) = h;
    }
  }
}

void SegmentNlp::Pack(const NodeTrajectory& traj, double* x) const {
  SPATULA_DEMAND(traj.num_nodes() == spec_.num_nodes);
  for (int i = 0; i < spec_.num_nodes; ++i) {
    for (int j = 0; j < kNumJoints; ++j) {
      x[q_index(i, j)] = traj.q(i, j);
      x[qd_index(i, j)] = traj.qd(i, j);
      x[qdd_index(i, j)] = traj.qdd(i, j);
      x[u_index(i, j)] = traj.u(i, j);
    }
  }
  for (int k = 0; k < kBezierCoeffs; ++k) {
    for (int j = 0; j < kNumJoints; ++j) x[alpha_index(k, j)] = traj.alpha(k, j);
  }
  x[T_index()] = traj.T;
}

NodeTrajectory SegmentNlp::Unpack(const double* x) {
  const int n = spec_.num_nodes;
  NodeTrajectory traj;
  traj.q.resize(n, kNumJoints);
  traj.qd.resize(n, kNumJoints);
  traj.qdd.resize(n, kNumJoints);
  traj.u.resize(n, kNumJoints);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kNumJoints; ++j) {
      traj.q(i, j) = x[q_index(i, j)];
      traj.qd(i, j) = x[qd_index(i, j)];
      traj.qdd(i, j) = x[qdd_index(i, j)];
      traj.u(i, j) = x[u_index(i, j)];
    }
  }
  for (int k = 0; k < kBezierCoeffs; ++k) {
    for (int j = 0; j < kNumJoints; ++j) traj.alpha(k, j) = x[alpha_index(k, j)];
  }
  traj.T = x[T_index()];
  return traj;
}

}  // namespace spatula::planner
