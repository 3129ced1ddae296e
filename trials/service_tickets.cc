#include "trials/service_tickets.h"

#include <algorithm>
#include <optional>

#include "trials/ticket_matching.h"

namespace spatula::trials {
namespace {

// Shift times within this of a moment are at it, s.
constexpr double kTimeEpsS = 1e-9;

}  // namespace

ServiceTickets::ServiceTickets(const ServiceOptions& options, double told_grill_height_m)
    : o_(options), told_grill_height_m_(told_grill_height_m), tickets_(options.burgers.size()) {}

void ServiceTickets::Read(double now_s) {
  for (size_t k = 0; k < tickets_.size(); ++k) {
    Ticket& t = tickets_[k];
    if (t.state == Ticket::kNotYet && o_.burgers[k].at_s <= now_s + kTimeEpsS) {
      t.state = Ticket::kSide1;
      t.p_W = o_.burgers[k].location_W;
      t.p_W.z() = told_grill_height_m_;
    }
  }
}

void ServiceTickets::Locate(const std::vector<Eigen::Vector2d>& seen_xy_W, const std::vector<bool>& seen_seared) {
  std::vector<std::optional<Eigen::Vector2d>> waiting(tickets_.size());
  for (size_t k = 0; k < tickets_.size(); ++k) {
    if (tickets_[k].waiting() || tickets_[k].state == Ticket::kLost) waiting[k] = tickets_[k].p_W.head<2>();
    tickets_[k].located = false;
  }
  const std::vector<int> match = MatchDetectionsToTickets(seen_xy_W, waiting);
  for (size_t k = 0; k < tickets_.size(); ++k) {
    if (match[k] < 0) continue;
    Ticket& t = tickets_[k];
    t.located = true;
    t.p_W = Eigen::Vector3d(seen_xy_W[match[k]].x(), seen_xy_W[match[k]].y(), told_grill_height_m_);
    t.seared_up = seen_seared[match[k]];
  }
}

std::vector<int> ServiceTickets::OtherTickets(int burger) const {
  std::vector<int> others;
  for (size_t k = 0; k < tickets_.size(); ++k) {
    if (static_cast<int>(k) != burger && tickets_[k].located) others.push_back(static_cast<int>(k));
  }
  return others;
}

std::vector<Eigen::Vector2d> ServiceTickets::OthersOf(int burger) const {
  std::vector<Eigen::Vector2d> others;
  for (const int k : OtherTickets(burger)) others.push_back(tickets_[k].p_W.head<2>());
  return others;
}

std::vector<PendingTask> ServiceTickets::Pending() const {
  std::vector<PendingTask> out;
  for (size_t k = 0; k < tickets_.size(); ++k) {
    const Ticket& t = tickets_[k];
    PendingTask p;
    p.burger = static_cast<int>(k);
    if (!t.blocked.empty()) continue;
    if (t.state == Ticket::kSide1) {
      p.kind = ServiceTaskKind::kFlip;
      p.due_s = o_.burgers[k].at_s + o_.cook_side1_s;
      p.lead_s = flip_lead_s_;
      p.duration_s = flip_duration_s_;
    } else if (t.state == Ticket::kSide2) {
      p.kind = ServiceTaskKind::kTransfer;
      p.due_s = t.side2_since_s + o_.cook_side2_s;
      p.lead_s = transfer_lead_s_;
      p.duration_s = transfer_duration_s_;
    } else {
      continue;
    }
    out.push_back(p);
  }
  return out;
}

void ServiceTickets::Unblock() {
  for (Ticket& t : tickets_) t.blocked.clear();
}

double ServiceTickets::NextPutDown() const {
  double next = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < tickets_.size(); ++k) {
    if (tickets_[k].state == Ticket::kNotYet) next = std::min(next, o_.burgers[k].at_s);
  }
  return next;
}

void ServiceTickets::Expect(ServiceTaskKind kind, double lead_s, double duration_s) {
  if (kind == ServiceTaskKind::kFlip) {
    flip_lead_s_ = lead_s, flip_duration_s_ = duration_s;
  } else {
    transfer_lead_s_ = lead_s, transfer_duration_s_ = duration_s;
  }
}

}  // namespace spatula::trials
