// Term lists (order and stencils) of the built-in constraints, and the
// constructors' checks.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "vigil/constraints.h"
#include "vigil/trajectory.h"

namespace vigil {
namespace {

void ExpectStencil(const StencilFunction& f, int t,
                   std::vector<PositionRef> expected, int rows) {
  const auto stencil = f.term_stencil(t);
  ASSERT_EQ(stencil.size(), expected.size()) << "term " << t;
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(stencil[i], expected[i]) << "term " << t << " position " << i;
  }
  EXPECT_EQ(f.term_rows(t), rows) << "term " << t;
}

TEST(ConstructorTest, TravelTermsCoverEveryStep) {
  TravelBoundConstraint c("travel", 3, 2, 4, 0.5);
  ASSERT_EQ(c.num_terms(), 4);
  EXPECT_EQ(c.num_rows(), 12);
  for (int j = 1; j <= 4; ++j) ExpectStencil(c, j - 1, {{2, j - 1}, {2, j}}, 3);
}

TEST(ConstructorTest, ZoneTermsAreAgentMajor) {
  const ConvexZone zone =
      ConvexZone::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  ZoneConstraint segments("z", zone, 2, 3, {0.0, true, ZoneOptions::kAllTerms});
  ASSERT_EQ(segments.num_terms(), 6);
  ExpectStencil(segments, 0, {{0, 0}, {0, 1}}, 1);
  ExpectStencil(segments, 5, {{1, 2}, {1, 3}}, 1);
  ZoneConstraint positions("z", zone, 2, 3,
                           {0.0, false, ZoneOptions::kAllTerms});
  ASSERT_EQ(positions.num_terms(), 8);
  ExpectStencil(positions, 4, {{1, 0}}, 1);
  // The default gives small problems every term and large ones the broad
  // phase, whose terms come from UpdateTerms only.
  ZoneConstraint small("z", zone, 2, 3);
  EXPECT_FALSE(small.broad_phase());
  EXPECT_EQ(small.num_terms(), 6);
  const long long limit = ZoneOptions().all_terms_up_to;
  ZoneConstraint at_limit("z", zone, 1, static_cast<int>(limit));
  EXPECT_FALSE(at_limit.broad_phase());
  EXPECT_EQ(at_limit.num_terms(), limit);
  ZoneConstraint above("z", zone, 1, static_cast<int>(limit) + 1);
  EXPECT_TRUE(above.broad_phase());
  EXPECT_EQ(above.num_terms(), 0);
  ZoneConstraint forced("z", zone, 2, 3, {0.0, true, ZoneOptions::kBroadPhase});
  EXPECT_TRUE(forced.broad_phase());
  EXPECT_EQ(forced.num_terms(), 0);
  EXPECT_THROW(ZoneConstraint("z", ConvexZone(), 1, 1), std::invalid_argument);
}

TEST(ConstructorTest, WaypointTermsPerAgentAndSegment) {
  WaypointConstraint c("w", Eigen::Vector2d(0, 0), 1.0, {2, 4}, {3, 1});
  ASSERT_EQ(c.num_terms(), 4);
  ExpectStencil(c, 0, {{3, 2}, {3, 3}}, 1);
  ExpectStencil(c, 1, {{3, 3}, {3, 4}}, 1);
  ExpectStencil(c, 2, {{1, 2}, {1, 3}}, 1);
  WaypointConstraint none("w", Eigen::Vector2d(0, 0), 1.0, {2, 4}, {});
  EXPECT_EQ(none.num_rows(), 0);
  none.Project(nullptr, nullptr);  // nothing to project, must not crash
}

TEST(ConstructorTest, MeetingTermsPerStep) {
  MeetingConstraint c("m", 2, 0, 3, {1, 3}, 0.5);
  ASSERT_EQ(c.num_terms(), 3);
  for (int j = 1; j <= 3; ++j) ExpectStencil(c, j - 1, {{0, j}, {3, j}}, 2);
}

TEST(ConstructorTest, BoundsTermsPerPosition) {
  BoundsConstraint c("b", Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), 2,
                     2);
  ASSERT_EQ(c.num_terms(), 6);
  ExpectStencil(c, 3, {{1, 0}}, 3);
}

TEST(ConstructorTest, RejectsUnsupportedDimensions) {
  EXPECT_THROW(TravelBoundConstraint("t", 4, 0, 2, 1.0), std::invalid_argument);
  EXPECT_THROW(MeetingConstraint("m", 1, 0, 1, {0, 1}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(
      WaypointConstraint("w", Eigen::VectorXd::Zero(4), 1.0, {0, 1}, {0}),
      std::invalid_argument);
  EXPECT_THROW(BoundsConstraint("b", Eigen::Vector2d(0, 0),
                                Eigen::Vector3d(1, 1, 1), 1, 1),
               std::invalid_argument);
  EXPECT_THROW(SeparationConstraint("s", 2, 0.0, 2, 3, {1.0, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(SeparationConstraint("s", 2, 1.0, 2, 3, {1.0}),
               std::invalid_argument);
}

TEST(ConstructorTest, RejectsBadParameters) {
  const Eigen::Vector2d zero(0, 0);
  EXPECT_THROW(TravelBoundConstraint("t", 2, 0, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(TravelBoundConstraint("t", 2, 0, 2, NAN), std::invalid_argument);
  EXPECT_THROW(WaypointConstraint("w", zero, -1.0, {0, 1}, {0}),
               std::invalid_argument);
  EXPECT_THROW(WaypointConstraint("w", zero, 1.0, {2, 1}, {0}),
               std::invalid_argument);
  EXPECT_THROW(MeetingConstraint("m", 2, 0, 1, {-1, 1}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(MeetingConstraint("m", 2, 0, 1, {0, 1}, -0.5),
               std::invalid_argument);
  EXPECT_THROW(ZoneConstraint("z", ConvexZone::Box(zero, Eigen::Vector2d(1, 1)),
                              1, 1, {-0.1, true}),
               std::invalid_argument);
  EXPECT_THROW(
      BoundsConstraint("b", Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), 1, 1),
      std::invalid_argument);
}

TEST(ConstructorTest, SeparationRejectsMismatchedTrajectory) {
  SeparationConstraint c("s", 2, 1.0, 2, 3, {1.0, 1.0});
  EXPECT_THROW(c.UpdateTerms(Trajectory(3, 3, 2)), std::invalid_argument);
  EXPECT_THROW(c.UpdateTerms(Trajectory(2, 3, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace vigil
