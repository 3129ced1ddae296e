#include "trials/service_tickets.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

// Two patties: one put down at 0 s, one at 6 s; 12 s + 8 s cook times.
ServiceOptions TwoPatties() {
  ServiceOptions o;
  o.cook_side1_s = 12;
  o.cook_side2_s = 8;
  ServiceBurger a, b;
  a.location_W = Eigen::Vector3d(0.70, -0.15, 0.072);
  b.at_s = 6;
  b.location_W = Eigen::Vector3d(0.82, -0.40, 0.072);
  o.burgers = {a, b};
  return o;
}

constexpr double kToldGrillM = 0.075;

TEST(ServiceTicketsTest, APattyPutDownIsAFlipDueWhenItsFirstSideIsDone) {
  const ServiceOptions o = TwoPatties();
  ServiceTickets tickets(o, kToldGrillM);
  EXPECT_TRUE(tickets.Pending().empty());
  EXPECT_EQ(tickets.NextPutDown(), 0.0);
  tickets.Read(1.0);
  ASSERT_EQ(tickets.Pending().size(), 1u);
  const PendingTask flip = tickets.Pending()[0];
  EXPECT_EQ(flip.kind, ServiceTaskKind::kFlip);
  EXPECT_EQ(flip.burger, 0);
  EXPECT_DOUBLE_EQ(flip.due_s, 12.0);
  // Where the cook means it to lie, at the grill height the robot is told.
  EXPECT_DOUBLE_EQ(tickets[0].p_W.z(), kToldGrillM);
  EXPECT_EQ(tickets.NextPutDown(), 6.0);
  tickets.Read(6.0);
  EXPECT_EQ(tickets.Pending().size(), 2u);
  EXPECT_TRUE(std::isinf(tickets.NextPutDown()));
}

TEST(ServiceTicketsTest, AFlippedPattyIsATransferDueWhenItsSecondSideIsDone) {
  const ServiceOptions o = TwoPatties();
  ServiceTickets tickets(o, kToldGrillM);
  tickets.Read(0.0);
  tickets[0].state = Ticket::kSide2;
  tickets[0].side2_since_s = 13.5;
  tickets.Expect(ServiceTaskKind::kTransfer, 1.1, 4.6);
  ASSERT_EQ(tickets.Pending().size(), 1u);
  const PendingTask transfer = tickets.Pending()[0];
  EXPECT_EQ(transfer.kind, ServiceTaskKind::kTransfer);
  EXPECT_DOUBLE_EQ(transfer.due_s, 21.5);
  EXPECT_DOUBLE_EQ(transfer.lead_s, 1.1);
  EXPECT_DOUBLE_EQ(transfer.duration_s, 4.6);
  tickets[0].state = Ticket::kDone;
  EXPECT_TRUE(tickets.Pending().empty());
}

// A look moves each waiting ticket to its detection; one not seen is not
// located, and is no other patty's neighbour.
TEST(ServiceTicketsTest, ALookLocatesTheWaitingPattiesWhereTheCameraSawThem) {
  const ServiceOptions o = TwoPatties();
  ServiceTickets tickets(o, kToldGrillM);
  tickets.Read(6.0);
  tickets.Locate({{0.83, -0.41}, {0.71, -0.14}}, {false, true});
  EXPECT_TRUE(tickets[0].located);
  EXPECT_TRUE(tickets[0].seared_up);
  EXPECT_DOUBLE_EQ(tickets[0].p_W.x(), 0.71);
  EXPECT_DOUBLE_EQ(tickets[0].p_W.z(), kToldGrillM);
  EXPECT_TRUE(tickets[1].located);
  EXPECT_FALSE(tickets[1].seared_up);
  ASSERT_EQ(tickets.OthersOf(0).size(), 1u);
  EXPECT_DOUBLE_EQ(tickets.OthersOf(0)[0].x(), 0.83);
  tickets.Locate({{0.71, -0.14}}, {true});
  EXPECT_FALSE(tickets[1].located);
  EXPECT_TRUE(tickets.OthersOf(0).empty());
}

}  // namespace
}  // namespace spatula::trials
