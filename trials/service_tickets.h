#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trials/service.h"
#include "trials/service_scheduler.h"

namespace spatula::trials {

/// What the robot knows of one patty: its ticket (when and where the cook
/// put it down) and where its camera last saw it.
struct Ticket {
  enum State { kNotYet, kSide1, kSide2, kDone, kLost };
  State state = kNotYet;
  /// Last located bottom centre, m, world (z the told grill height).
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  /// When the robot's flip landed it, by the plan, shift time, s.
  double side2_since_s = std::numeric_limits<double>::quiet_NaN();
  int flip_attempts = 0, transfer_attempts = 0;
  /// Why its task is not run now (its planned blade would touch another
  /// patty); empty: not blocked. A blocked ticket has no pending task until
  /// the grill changes (ServiceTickets::Unblock).
  std::string blocked;
  bool located = false;    ///< found by the camera's last look
  bool seared_up = false;  ///< its seared face up at that look
  /// On the grill, a task still to do.
  bool waiting() const { return state == kSide1 || state == kSide2; }
};

/// The robot's record of a shift's patties, one ticket each, and what it
/// expects a task of each kind to take: from these the tasks it must do.
class ServiceTickets {
 public:
  /// The tickets of `options.burgers`; the grill is told to lie at
  /// `told_grill_height_m` (m, world).
  ServiceTickets(const ServiceOptions& options, double told_grill_height_m);

  int size() const { return static_cast<int>(tickets_.size()); }
  Ticket& operator[](int k) { return tickets_[k]; }
  const Ticket& operator[](int k) const { return tickets_[k]; }

  /// New tickets: the patties the cook has put down by `now_s` (the robot
  /// is told when, and where the cook means them to lie).
  void Read(double now_s);
  /// One look of the camera: the patties seen over the grill, bottom centre
  /// (m, world x-y) and whether seared side up, matched to the waiting
  /// tickets and the lost ones (a lost patty may still lie on the grill, in
  /// the others' way) by where each was last seen (MatchDetectionsToTickets).
  void Locate(const std::vector<Eigen::Vector2d>& seen_xy_W, const std::vector<bool>& seen_seared);
  /// The tickets of the located patties other than `burger`, in order.
  std::vector<int> OtherTickets(int burger) const;
  /// Where the camera last saw them (OtherTickets' order), m, world x-y.
  std::vector<Eigen::Vector2d> OthersOf(int burger) const;
  /// The tasks to do: a flip due cook_side1_s after the put-down, a
  /// transfer cook_side2_s after the flip landed, each expected to take
  /// what the last of its kind took (before any: a guess).
  std::vector<PendingTask> Pending() const;
  /// The grill changed (a task ran): blocked tickets are pending again.
  void Unblock();
  /// The next put-down still to come, shift time, s (infinite: none).
  double NextPutDown() const;
  /// A task of `kind` has been planned to take `lead_s` to lift-off and
  /// `duration_s` in all, s: the next ones are expected to.
  void Expect(ServiceTaskKind kind, double lead_s, double duration_s);

 private:
  const ServiceOptions& o_;
  const double told_grill_height_m_;
  std::vector<Ticket> tickets_;
  // What a task is expected to take before one of its kind has been
  // planned: lead (motion start to lift-off) and arm time, s (bench
  // medians: go_to 0.89 + scoop 0.35; a pickup-and-flip moves 3.2 s, a
  // transfer 4.1-4.5 s).
  double flip_lead_s_ = 1.25, flip_duration_s_ = 3.5;
  double transfer_lead_s_ = 1.25, transfer_duration_s_ = 4.3;
};

}  // namespace spatula::trials
