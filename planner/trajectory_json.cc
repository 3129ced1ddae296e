#include "planner/trajectory_json.h"

namespace spatula::planner::internal {

using nlohmann::json;

json MatrixJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

bool MatrixFromJson(const json& j, int cols, Eigen::MatrixXd* m) {
  if (!j.is_array()) return false;
  m->resize(static_cast<int>(j.size()), cols);
  for (size_t r = 0; r < j.size(); ++r) {
    if (!j[r].is_array() || static_cast<int>(j[r].size()) != cols) return false;
    for (int c = 0; c < cols; ++c) {
      if (!j[r][c].is_number()) return false;
      (*m)(static_cast<int>(r), c) = j[r][c].get<double>();
    }
  }
  return true;
}

void AddTrajectoryJson(const NodeTrajectory& tr, json* j) {
  (*j)["T"] = tr.T;
  (*j)["q"] = MatrixJson(tr.q);
  (*j)["qd"] = MatrixJson(tr.qd);
  (*j)["qdd"] = MatrixJson(tr.qdd);
  (*j)["u"] = MatrixJson(tr.u);
  (*j)["alpha"] = MatrixJson(tr.alpha);
}

bool TrajectoryFromJson(const json& j, NodeTrajectory* tr, std::string* what) {
  Eigen::MatrixXd q, qd, qdd, u, alpha;
  auto fail = [what](const char* text) {
    *what = text;
    return false;
  };
  if (!j.contains("T") || !j["T"].is_number()) return fail(".T missing or not a number");
  if (!MatrixFromJson(j.value("q", json()), kNumJoints, &q)) return fail(".q is not an n x 6 array");
  if (!MatrixFromJson(j.value("qd", json()), kNumJoints, &qd) || qd.rows() != q.rows()) {
    return fail(".qd is not an n x 6 array");
  }
  if (!MatrixFromJson(j.value("qdd", json()), kNumJoints, &qdd) || qdd.rows() != q.rows()) {
    return fail(".qdd is not an n x 6 array");
  }
  if (!MatrixFromJson(j.value("u", json()), kNumJoints, &u) || u.rows() != q.rows()) {
    return fail(".u is not an n x 6 array");
  }
  if (!MatrixFromJson(j.value("alpha", json()), kNumJoints, &alpha) || alpha.rows() != kBezierCoeffs) {
    return fail(".alpha is not a 7 x 6 array");
  }
  tr->q = q;
  tr->qd = qd;
  tr->qdd = qdd;
  tr->u = u;
  tr->alpha = alpha;
  tr->T = j["T"].get<double>();
  return true;
}

}  // namespace spatula::planner::internal
