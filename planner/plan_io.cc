#include "planner/plan_io.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "planner/trajectory_json.h"

namespace spatula::planner {
namespace {

using nlohmann::json;

using internal::AddTrajectoryJson;
using internal::TrajectoryFromJson;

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
  doc["planner"] = header.planner;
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
    if (header.planner == "collocation") {
      seg["transcription"] = TranscriptionName(s.transcription);
      seg["linear_solver"] = s.result.kkt_solver_name();
    }
    seg["solve_time_s"] = s.result.solve_time_s;
    seg["cost"] = s.result.cost;
    seg["max_violation"] = s.result.max_violation;
    seg["message"] = s.message;
    if (tr.num_nodes() > 0) {
      AddTrajectoryJson(tr, &seg);
      seg["t"] = json::array();
      for (int i = 0; i < tr.num_nodes(); ++i) seg["t"].push_back(tr.T * i / (tr.num_nodes() - 1));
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
    std::string what;
    if (!TrajectoryFromJson(s, &tr, &what)) return fail(where + what);
    segments->push_back(tr);
    names->push_back(s.value("name", ""));
  }
  return true;
}

}  // namespace spatula::planner
