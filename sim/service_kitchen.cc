#include "sim/service_kitchen.h"

#include <regex>
#include <sstream>

namespace spatula::sim {

Eigen::Vector3d ParkingSpot(int k) {
  // Counter top z = 0, x in [-0.40, 1.20]; the overhead camera sees x >= 0.24
  // and the arm never reaches behind its base. 12 cm apart: no two touch.
  return Eigen::Vector3d(-0.30, -0.70 + 0.12 * k, 0.0);
}

namespace {

std::string BurgerName(int k) { return k == 0 ? std::string(kBurgerBodyName) : kBurgerBodyName + std::to_string(k + 1); }

}  // namespace

std::string KitchenXmlWithBurgers(const std::string& xml, int count, std::string* error) {
  if (count < 1 || count > kMaxServiceBurgers) {
    *error = "a service kitchen holds 1 to " + std::to_string(kMaxServiceBurgers) + " patties, not " +
             std::to_string(count);
    return "";
  }
  // The patty's body: from its opening tag to the first closing </body>
  // after it (the patty has no child bodies).
  const std::string open = std::string("<body name=\"") + kBurgerBodyName + "\"";
  const size_t begin = xml.find(open);
  const size_t close = begin == std::string::npos ? begin : xml.find("</body>", begin);
  if (begin == std::string::npos || close == std::string::npos || xml.find(open, begin + 1) != std::string::npos) {
    *error = std::string("the kitchen model needs exactly one body named '") + kBurgerBodyName + "'";
    return "";
  }
  const size_t end = close + std::string("</body>").size();
  const std::string body = xml.substr(begin, end - begin);
  const std::regex pos_attr(R"re(^(<body name="[^"]*")\s+pos="[^"]*")re");
  if (!std::regex_search(body, pos_attr)) {
    *error = std::string("the body '") + kBurgerBodyName + "' needs a pos attribute right after its name";
    return "";
  }
  // Its body origin half the nominal thickness above the parking spot; a
  // patty drawn thicker or thinner settles onto the counter in a few steps.
  constexpr double kHalfThicknessM = 0.0075;
  std::string bodies;
  std::ostringstream key_tail;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d p = ParkingSpot(k);
    std::ostringstream pos;
    pos << "$1 pos=\"" << p.x() << " " << p.y() << " " << p.z() + kHalfThicknessM << "\"";
    std::string copy = std::regex_replace(body, pos_attr, pos.str(), std::regex_constants::format_first_only);
    if (k > 0) {
      // Every name of the copy: burger -> burgerK (burger_free -> burgerK_free).
      copy = std::regex_replace(copy, std::regex(std::string("name=\"") + kBurgerBodyName),
                                "name=\"" + BurgerName(k));
    }
    bodies += copy + "\n";
    if (k > 0) key_tail << "  " << p.x() << " " << p.y() << " " << p.z() + kHalfThicknessM << " 1 0 0 0";
  }
  std::string out = xml.substr(0, begin) + bodies + xml.substr(end);
  // Room for every patty's contacts: one resting patty makes 20-30 (core
  // and rim, multiccd), and MuJoCo 2.2's default buffer of 100 drops the
  // rest, letting patties fall through the counter.
  if (out.find("<size") == std::string::npos) {
    const size_t root = out.find("<mujoco");
    const size_t root_end = root == std::string::npos ? root : out.find('>', root);
    if (root_end == std::string::npos) {
      *error = "the kitchen model has no <mujoco> element";
      return "";
    }
    const int ncon = 100 * (count + 1);
    out.insert(root_end + 1, "\n  <size nconmax=\"" + std::to_string(ncon) + "\" njmax=\"" +
                                 std::to_string(4 * ncon) + "\"/>");
  }
  // The home keyframe: the first patty parked too, the others appended.
  const std::regex home(std::string(R"re(<key name=")re") + kHomeKeyName + R"re("\s+qpos="([^"]*)")re");
  std::smatch m;
  if (!std::regex_search(out, m, home)) {
    *error = std::string("the kitchen model needs a keyframe '") + kHomeKeyName + "' with a qpos";
    return "";
  }
  std::istringstream values(m[1].str());
  std::vector<std::string> q;
  for (std::string v; values >> v;) q.push_back(v);
  if (q.size() != kNumArmJoints + 7) {
    *error = std::string("the keyframe '") + kHomeKeyName + "' should hold the arm and one patty (" +
             std::to_string(kNumArmJoints + 7) + " values), not " + std::to_string(q.size());
    return "";
  }
  std::ostringstream qpos;
  for (int i = 0; i < kNumArmJoints; ++i) qpos << q[i] << " ";
  const Eigen::Vector3d p0 = ParkingSpot(0);
  qpos << " " << p0.x() << " " << p0.y() << " " << p0.z() + kHalfThicknessM << " 1 0 0 0" << key_tail.str();
  out = out.substr(0, m.position(1)) + qpos.str() + out.substr(m.position(1) + m.length(1));
  return out;
}

bool FindServiceBurgers(const mjModel* model, int count, std::vector<ServiceBurgerIds>* ids, std::string* error) {
  ids->clear();
  for (int k = 0; k < count; ++k) {
    const std::string name = BurgerName(k);
    ServiceBurgerIds id;
    id.body_id = mj_name2id(model, mjOBJ_BODY, name.c_str());
    id.joint_id = mj_name2id(model, mjOBJ_JOINT, (name + "_free").c_str());
    if (id.body_id < 0 || id.joint_id < 0 || model->jnt_type[id.joint_id] != mjJNT_FREE) {
      *error = "the service kitchen has no patty '" + name + "' with a free joint '" + name + "_free'";
      return false;
    }
    ids->push_back(id);
  }
  return true;
}

KitchenLayout LayoutForBurger(const KitchenLayout& layout, const ServiceBurgerIds& ids) {
  KitchenLayout out = layout;
  out.burger_body_id = ids.body_id;
  out.burger_joint_id = ids.joint_id;
  return out;
}

}  // namespace spatula::sim
