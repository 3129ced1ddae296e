#include "planner/plan_io.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

namespace spatula::planner {
namespace {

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

}  // namespace

bool WritePlanJson(const std::string& path, const PlanFileHeader& header, const Plan& plan,
                   std::string* error) {
  json doc;
  doc["model"] = header.model;
  doc["joint_names"] = header.joint_names;
  doc["site"] = header.site;
  doc["mu"] = header.mu;
  doc["cone"] = header.cone;
  doc["behavior"] = header.behavior;
  if (!header.burger.empty()) doc["burger"] = header.burger;
  doc["success"] = plan.success;
  doc["message"] = plan.message;
  doc["total_solve_time_s"] = plan.total_solve_time_s;
  doc["segments"] = json::array();
  for (const PlannedSegment& s : plan.segments) {
    const NodeTrajectory& tr = s.result.trajectory;
    json seg;
    seg["name"] = s.name;
    seg["status"] = s.result.status_name;
    seg["success"] = s.result.success;
    seg["iterations"] = s.result.iterations;
    seg["attempts"] = s.attempts;
    seg["solve_time_s"] = s.result.solve_time_s;
    seg["cost"] = s.result.cost;
    seg["max_violation"] = s.result.max_violation;
    seg["message"] = s.message;
    if (tr.num_nodes() > 0) {
      seg["T"] = tr.T;
      seg["t"] = json::array();
      for (int i = 0; i < tr.num_nodes(); ++i) seg["t"].push_back(tr.T * i / (tr.num_nodes() - 1));
      seg["q"] = MatrixJson(tr.q);
      seg["qd"] = MatrixJson(tr.qd);
      seg["qdd"] = MatrixJson(tr.qdd);
      seg["u"] = MatrixJson(tr.u);
      seg["alpha"] = MatrixJson(tr.alpha);
    }
    doc["segments"].push_back(seg);
  }
  return WriteFileAtomically(path, doc.dump(1) + "\n", error);
}

bool ReadPlanJson(const std::string& path, PlanFileHeader* header, std::vector<NodeTrajectory>* segments,
                  std::vector<std::string>* names, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "plan " + path + ": cannot open";
    return false;
  }
  json doc;
  try {
    in >> doc;
  } catch (const json::exception& e) {
    *error = "plan " + path + ": " + e.what();
    return false;
  }
  auto fail = [&](const std::string& what) {
    *error = "plan " + path + ": " + what;
    return false;
  };
  if (!doc.contains("segments") || !doc["segments"].is_array()) return fail("missing array \"segments\"");
  header->model = doc.value("model", "");
  header->site = doc.value("site", "");
  header->mu = doc.value("mu", 0.0);
  header->behavior = doc.value("behavior", "");
  if (doc.contains("joint_names")) header->joint_names = doc["joint_names"].get<std::vector<std::string>>();
  segments->clear();
  names->clear();
  for (size_t k = 0; k < doc["segments"].size(); ++k) {
    const json& s = doc["segments"][k];
    const std::string where = "segments[" + std::to_string(k) + "]";
    NodeTrajectory tr;
    Eigen::MatrixXd q, qd, qdd, u, alpha;
    if (!s.contains("T") || !s["T"].is_number()) return fail(where + ".T missing or not a number");
    if (!MatrixFromJson(s.value("q", json()), kNumJoints, &q)) return fail(where + ".q is not an n x 6 array");
    if (!MatrixFromJson(s.value("qd", json()), kNumJoints, &qd) || qd.rows() != q.rows())
      return fail(where + ".qd is not an n x 6 array");
    if (!MatrixFromJson(s.value("qdd", json()), kNumJoints, &qdd) || qdd.rows() != q.rows())
      return fail(where + ".qdd is not an n x 6 array");
    if (!MatrixFromJson(s.value("u", json()), kNumJoints, &u) || u.rows() != q.rows())
      return fail(where + ".u is not an n x 6 array");
    if (!MatrixFromJson(s.value("alpha", json()), kNumJoints, &alpha) || alpha.rows() != kBezierCoeffs)
      return fail(where + ".alpha is not a 7 x 6 array");
    tr.q = q;
    tr.qd = qd;
    tr.qdd = qdd;
    tr.u = u;
    tr.alpha = alpha;
    tr.T = s["T"].get<double>();
    segments->push_back(tr);
    names->push_back(s.value("name", ""));
  }
  return true;
}

}  // namespace spatula::planner
