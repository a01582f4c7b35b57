// The footprint K G(u) and its taper band.
#include "objective/sensor_footprint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vigil::internal {
namespace {

TEST(SensorFootprint, ExactGaussianWithoutRange) {
  const SensorFootprint fp(1.3, 2.0, std::nullopt);
  EXPECT_FALSE(fp.has_range());
  for (double u : {0.0, 0.5, 4.0, 100.0}) {
    double dg;
    const double expected = 2.0 * std::exp(-u / (2 * 1.69));
    EXPECT_NEAR(fp.Value(u, &dg), expected, 1e-14 * expected);
    EXPECT_NEAR(dg, -expected / (2 * 1.69), 1e-14 * expected);
  }
}

TEST(SensorFootprint, TaperEndsAtBandEdges) {
  const double r = 2.0;
  const SensorFootprint fp(1.0, 1.5, r);
  double dg, ddg;
  const double a = 0.64 * r * r;
  // Untouched at the band start; zero with zero slopes at the range.
  EXPECT_DOUBLE_EQ(fp.Value(a, &dg, &ddg), 1.5 * std::exp(-a / 2));
  EXPECT_EQ(fp.Value(r * r, &dg, &ddg), 0.0);
  EXPECT_EQ(dg, 0.0);
  EXPECT_EQ(ddg, 0.0);
  EXPECT_GT(fp.Value(0.99 * r * r, &dg), 0.0);
}

// Value, first and second derivatives against central differences, inside,
// in the band and across both band edges (C2 means the one-sided limits
// agree, so central differences straddling an edge still match to O(h);
// a C1-only taper would be off by ~0.2 in the second derivative there).
TEST(SensorFootprint, DerivativesMatchFiniteDifferences) {
  const double r = 2.0;
  const SensorFootprint fp(0.8, 1.2, r);
  const double h = 1e-6;
  for (double u : {0.3, 1.0, 0.64 * r * r, 2.7, 3.1, 3.5, 3.9, r * r}) {
    SCOPED_TRACE(u);
    double dg, ddg, dgp, dgm, ddg_unused;
    fp.Value(u, &dg, &ddg);
    const double gp = fp.Value(u + h, &dgp, &ddg_unused);
    const double gm = fp.Value(u - h, &dgm, &ddg_unused);
    EXPECT_NEAR(dg, (gp - gm) / (2 * h), 1e-8);
    EXPECT_NEAR(ddg, (dgp - dgm) / (2 * h), 1e-5);
    double dg_first;
    fp.Value(u, &dg_first);
    EXPECT_EQ(dg_first, dg);
  }
}

// The reverse passes derive K G and its derivatives from the Gaussian the
// forward pass stored: bit for bit the direct values, inside the band,
// across it and without a range.
TEST(SensorFootprint, FromGaussianIsTheDirectValueBitForBit) {
  const double r = 2.0;
  for (const SensorFootprint& fp : {SensorFootprint(0.8, 1.2, r),
                                    SensorFootprint(1.3, 2.0, std::nullopt)}) {
    for (double u : {0.0, 0.3, 1.0, 0.64 * r * r, 2.7, 3.1, 3.5, 3.9, 3.999}) {
      SCOPED_TRACE(u);
      const double e = fp.Gaussian(u);
      double dg, ddg, dg_from, ddg_from, dg_first;
      const double g = fp.Value(u, &dg, &ddg);
      EXPECT_EQ(fp.FromGaussian(u, e, &dg_from, &ddg_from), g);
      EXPECT_EQ(dg_from, dg);
      EXPECT_EQ(ddg_from, ddg);
      EXPECT_EQ(fp.FromGaussian(u, e, &dg_first), g);
      EXPECT_EQ(dg_first, dg);
    }
  }
}

}  // namespace
}  // namespace vigil::internal
