#pragma once

#include <array>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "common/joints.h"
#include "sim/judges.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/service_kitchen.h"
#include "trials/service.h"

namespace spatula::trials {

/// The truth of one patty over a shift.
struct ShiftPatty {
  sim::ServiceBurgerIds ids;
  sim::KitchenLayout layout;  ///< the kitchen's, with this patty as its burger
  sim::BurgerSpec spec;       ///< the patty as drawn
  Eigen::Vector3d true_location_W = Eigen::Vector3d::Zero();  ///< where it is put down (bottom centre), m, world
  bool down = false;  ///< put on the grill
  /// Grill contact with side 1 down (its body z up) and side 2 down: first
  /// and last contact times, shift time, s (NaN: never).
  std::array<double, 2> first_s = {std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::quiet_NaN()};
  std::array<double, 2> last_s = first_s;
  bool touching = false;  ///< touched the grill at the last step
  int side_down = 0;      ///< 0: side 1 down, 1: side 2
  int collisions = 0;     ///< collisions it was part of
};

/// A collision the shift world saw: anything of the robot touching a patty
/// other than the running task's, or two patties touching.
struct ShiftCollision {
  double t_s = 0;    ///< shift time, s
  std::string line;  ///< "blade touches burger2 at t = 31.25 s"
};

/// The simulated kitchen of a shift (the truth): one patty body per
/// ServiceBurger, put down when its time comes and taken from the tray when
/// served, the grill contacts that cook them, and every collision. Between
/// tasks the arm holds at home; the world is stepped while anything moves
/// and skipped ahead while all rests.
class ShiftWorld {
 public:
  /// The shift's world from `kitchen_xml` (the text of the kitchen model at
  /// `model_path`, one patty): a patty per options.burgers, the shift's
  /// world perturbation, each patty as drawn. `q_home` and `u_home` (rad,
  /// N m) hold the arm at home (the robot's feed-forward). Null with a
  /// message on failure.
  static std::unique_ptr<ShiftWorld> Make(const std::string& kitchen_xml, const std::string& model_path,
                                          const ServiceOptions& options, const JointVec<double>& q_home,
                                          const JointVec<double>& u_home, std::string* error);

  double now() const { return data_->time; }
  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const sim::KitchenLayout& layout() const { return layout_; }
  const std::vector<ShiftPatty>& patties() const { return patties_; }
  const sim::TrayTop& tray() const { return tray_; }
  /// Collisions so far, all of them.
  int collisions() const { return collisions_; }
  /// The arm's joint angles now, rad.
  JointVec<double> ArmAngles() const;

  /// Puts down every patty whose time has come, and takes away every served
  /// one from the tray (to its parking spot); true if it did either.
  bool PutDownDue();
  /// After every step of `d` (this world's data): patties put down, grill
  /// contacts (the cooking) and collisions. True if it changed the state.
  bool AfterStep(mjData* d);
  /// The arm held at home until `t_s`: stepped while anything moves, then
  /// skipped ahead, stopping for each patty put down or served.
  void IdleUntil(double t_s);
  /// Steps the world with the arm held at home until `t_s`.
  void Hold(double t_s);
  /// Patty `k` is taken away at `t_s` if it then lies on the tray.
  void ServeAt(int k, double t_s) { served_at_s_[k] = t_s; }

  /// A task for patty `k` starts: the judges watch it (its numerics are the
  /// model's burger's), and each collision from now is booked once for the
  /// task; the robot touching patty `k` is no collision.
  void BeginTask(int k);
  /// The collisions booked during the running task so far.
  const std::vector<ShiftCollision>& task_collisions() const { return task_collisions_; }
  /// The task ends: the collisions booked during it.
  std::vector<ShiftCollision> EndTask();

 private:
  ShiftWorld(const ServiceOptions& options, const JointVec<double>& q_home, const JointVec<double>& u_home)
      : o_(options), q_home_(q_home), u_home_(u_home) {}
  bool Setup(const std::string& kitchen_xml, const std::string& model_path, std::string* error);
  bool AtRest() const;
  void Skip(double t_s);
  void BookContact(const mjContact& c, double t, std::vector<bool>* on_grill);
  void Collide(int k, const std::string& what, double t, int also = -1);

  const ServiceOptions& o_;
  const JointVec<double> q_home_, u_home_;
  sim::ModelPtr model_;
  sim::DataPtr data_;
  sim::KitchenLayout layout_;
  sim::TrayTop tray_;
  std::vector<ShiftPatty> patties_;
  std::vector<int> body_to_patty_;  // -1: not a patty
  std::vector<bool> robot_body_;
  std::vector<double> served_at_s_;
  int active_ = -1;  // the patty the running task handles
  bool in_task_ = false;
  std::set<std::string> seen_collisions_;
  std::vector<ShiftCollision> task_collisions_;
  int collisions_ = 0;
};

}  // namespace spatula::trials
