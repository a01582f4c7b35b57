#include "vigil/trajectory.h"

#include <gtest/gtest.h>

namespace vigil {
namespace {

TEST(TrajectoryTest, LayoutIsAgentMajorThenStepThenCoordinate) {
  Trajectory q(3, 4, 2);
  ASSERT_EQ(q.data().size(), 3u * 5u * 2u);
  for (int a = 0; a < 3; ++a) {
    for (int j = 0; j <= 4; ++j) {
      q.at(a, j)[0] = 100 * a + 10 * j;
      q.at(a, j)[1] = 100 * a + 10 * j + 1;
    }
  }
  // The documented formula: data[(a * (T + 1) + j) * m + c].
  for (int a = 0; a < 3; ++a) {
    for (int j = 0; j <= 4; ++j) {
      for (int c = 0; c < 2; ++c) {
        EXPECT_EQ(q.data()[(a * 5 + j) * 2 + c], 100 * a + 10 * j + c);
      }
    }
  }
  EXPECT_EQ(q.position(2, 3)(1), 231);
}

TEST(TrajectoryTest, SameShapeComparesAllThreeSizes) {
  EXPECT_TRUE(Trajectory(2, 3, 2).SameShape(Trajectory(2, 3, 2)));
  EXPECT_FALSE(Trajectory(2, 3, 2).SameShape(Trajectory(2, 3, 3)));
  EXPECT_FALSE(Trajectory(2, 3, 2).SameShape(Trajectory(2, 4, 2)));
  EXPECT_FALSE(Trajectory(2, 3, 2).SameShape(Trajectory(3, 3, 2)));
}

}  // namespace
}  // namespace vigil
