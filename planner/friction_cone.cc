#include "planner/friction_cone.h"

#include <algorithm>
#include <array>

namespace spatula::planner {

bool ParseConeModel(const std::string& name, ConeModel* model) {
  if (name == "physical") *model = ConeModel::kPhysical;
  else if (name == "pyramid") *model = ConeModel::kPyramid;
  else if (name == "paper") *model = ConeModel::kPaperEq20;
  else return false;
  return true;
}

const char* ConeModelName(ConeModel model) {
  switch (model) {
    case ConeModel::kPhysical: return "physical";
    case ConeModel::kPyramid: return "pyramid";
    case ConeModel::kPaperEq20: return "paper";
  }
  return "?";
}

double ContactForceAngle(const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& a_WS,
                         const Eigen::Vector3d& g_W) {
  const Eigen::Vector3d f = a_WS - g_W;
  const double norm = f.norm();
  if (norm == 0) return 0;  // free fall: no force needed, nothing slips
  return std::acos(std::clamp(R_WS.col(2).dot(f) / norm, -1.0, 1.0));
}

bool InsideFrictionCone(ConeModel model, double mu, const Eigen::Matrix3d& R_WS,
                        const Eigen::Vector3d& a_WS, const Eigen::Vector3d& g_W,
                        double tolerance) {
  std::array<double, 5> rows{};
  FrictionConeRows<double>(model, mu, R_WS, a_WS, g_W, rows.data());
  const int n = ConeRowCount(model);
  return std::all_of(rows.begin(), rows.begin() + n,
                     [tolerance](double r) { return r >= -tolerance; });
}

}  // namespace spatula::planner
