// The q-step's damping rules: Nielsen's update on acceptance, doubling
// growth on rejection, the bounds and the per-q-step start cap.
#include "solver/levenberg_marquardt_damping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vigil::internal {
namespace {

LevenbergMarquardtDamping::Options Options(double initial) {
  LevenbergMarquardtDamping::Options options;
  options.initial = initial;
  return options;
}

TEST(LevenbergMarquardtDamping, AcceptsOnlyAPositiveShareOfThePrediction) {
  const LevenbergMarquardtDamping damping(Options(1.0));
  EXPECT_TRUE(damping.Accepts(0.5, 1.0));
  EXPECT_TRUE(damping.Accepts(2e-3, 1.0));
  EXPECT_FALSE(damping.Accepts(1e-3, 1.0));  // strictly above 1e-3 pred
  EXPECT_FALSE(damping.Accepts(-1.0, 1.0));
  EXPECT_FALSE(damping.Accepts(1.0, 0.0));  // no predicted decrease
  EXPECT_FALSE(damping.Accepts(1.0, -1.0));
}

TEST(LevenbergMarquardtDamping, GainRatioSetsTheDecrease) {
  // gain 1: the model is exact, lambda / 3 (the largest decrease).
  LevenbergMarquardtDamping exact(Options(0.9));
  exact.Accept(1.0);
  EXPECT_DOUBLE_EQ(exact.lambda(), 0.3);
  // gain 0.5: 1 - 0^3 = 1, lambda unchanged.
  LevenbergMarquardtDamping half(Options(0.9));
  half.Accept(0.5);
  EXPECT_DOUBLE_EQ(half.lambda(), 0.9);
  // gain 0.25: 1 - (-0.5)^3 = 1.125, a poor model raises lambda.
  LevenbergMarquardtDamping poor(Options(0.8));
  poor.Accept(0.25);
  EXPECT_DOUBLE_EQ(poor.lambda(), 0.8 * 1.125);
  // gain 0.8: 1 - 0.6^3 = 0.784.
  LevenbergMarquardtDamping good(Options(1.0));
  good.Accept(0.8);
  EXPECT_NEAR(good.lambda(), 0.784, 1e-15);
}

TEST(LevenbergMarquardtDamping, ARejectionRaisesLambdaAtLeastToTheFloor) {
  LevenbergMarquardtDamping::Options options = Options(1e-9);
  options.reject_floor = 1e-3;
  LevenbergMarquardtDamping damping(options);
  damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e-3);
  damping.Reject();  // growth 4 from the floor
  EXPECT_DOUBLE_EQ(damping.lambda(), 4e-3);
}

TEST(LevenbergMarquardtDamping, RejectionsDoubleTheGrowthUntilAnAcceptance) {
  LevenbergMarquardtDamping damping(Options(1e-3));
  damping.StartStep();
  damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 2e-3);
  damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 8e-3);
  damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 64e-3);
  damping.Accept(0.5);  // unchanged, and the growth restarts at 2
  damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 128e-3);
  damping.StartStep();
  damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 256e-3);
}

TEST(LevenbergMarquardtDamping, NotPositiveDefiniteMultipliesByTen) {
  LevenbergMarquardtDamping damping(Options(1e-5));
  damping.NotPositiveDefinite();
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e-4);
  damping.NotPositiveDefinite();
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e-3);
  damping.Reject();  // the growth is untouched: still 2
  EXPECT_DOUBLE_EQ(damping.lambda(), 2e-3);
}

TEST(LevenbergMarquardtDamping, StaysWithinItsBoundsAndStartsAtMostAtTheCap) {
  LevenbergMarquardtDamping damping(Options(1e11));
  for (int i = 0; i < 10; ++i) damping.Reject();
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e12);
  damping.NotPositiveDefinite();
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e12);
  damping.StartQStep();
  EXPECT_DOUBLE_EQ(damping.lambda(), 1.0);
  for (int i = 0; i < 40; ++i) damping.Accept(1.0);
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e-12);
  damping.StartQStep();  // below the cap: kept
  EXPECT_DOUBLE_EQ(damping.lambda(), 1e-12);
  const LevenbergMarquardtDamping clamped(Options(1e20));
  EXPECT_DOUBLE_EQ(clamped.lambda(), 1e12);
}

}  // namespace
}  // namespace vigil::internal
