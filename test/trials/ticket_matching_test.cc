#include "trials/ticket_matching.h"

#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

using Tickets = std::vector<std::optional<Eigen::Vector2d>>;

TEST(TicketMatchingTest, EachTicketTakesTheDetectionNearItsLastSighting) {
  const std::vector<Eigen::Vector2d> seen = {{0.80, -0.10}, {0.60, 0.20}, {0.70, -0.40}};
  const Tickets tickets = {Eigen::Vector2d(0.61, 0.18), Eigen::Vector2d(0.71, -0.42), Eigen::Vector2d(0.79, -0.08)};
  EXPECT_EQ(MatchDetectionsToTickets(seen, tickets), (std::vector<int>{1, 2, 0}));
}

// Greedy nearest first: the ticket listed first would take the detection
// between the two, but the other ticket is nearer to it and wins it; the
// first then takes what is left within the radius.
TEST(TicketMatchingTest, TheNearestPairIsMatchedFirst) {
  const std::vector<Eigen::Vector2d> seen = {{0.70, 0.00}, {0.64, 0.00}};
  const Tickets tickets = {Eigen::Vector2d(0.66, 0.00), Eigen::Vector2d(0.69, 0.00)};
  EXPECT_EQ(MatchDetectionsToTickets(seen, tickets), (std::vector<int>{1, 0}));
}

TEST(TicketMatchingTest, NothingBeyondTheRadiusAndNoTicketNotWaiting) {
  const std::vector<Eigen::Vector2d> seen = {{0.70, 0.00}, {0.50, 0.30}};
  // Ticket 0 moved 10 cm (beyond kMatchRadiusM), ticket 1 is not on the
  // grill (done or not yet down) though a patty lies where it was.
  const Tickets tickets = {Eigen::Vector2d(0.70, 0.10), std::nullopt};
  ASSERT_GT(0.10, kMatchRadiusM);
  EXPECT_EQ(MatchDetectionsToTickets(seen, tickets), (std::vector<int>{-1, -1}));
  // Within the radius it matches.
  EXPECT_EQ(MatchDetectionsToTickets(seen, {Eigen::Vector2d(0.70, 0.08), std::nullopt}), (std::vector<int>{0, -1}));
}

TEST(TicketMatchingTest, ADetectionIsMatchedToOneTicketAtMost) {
  const std::vector<Eigen::Vector2d> seen = {{0.70, 0.00}};
  const Tickets tickets = {Eigen::Vector2d(0.70, 0.01), Eigen::Vector2d(0.70, -0.01)};
  const std::vector<int> match = MatchDetectionsToTickets(seen, tickets);
  EXPECT_EQ(match, (std::vector<int>{0, -1}));  // equally near: the lower ticket
  EXPECT_EQ(MatchDetectionsToTickets({}, tickets), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace spatula::trials
