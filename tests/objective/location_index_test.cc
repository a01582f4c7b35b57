// LocationIndex radius queries against brute force.
#include "objective/location_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace vigil::internal {
namespace {

std::vector<int> BruteForce(const std::vector<double>& coords, int dim,
                            const double* x, double r2) {
  std::vector<int> out;
  for (size_t l = 0; l * dim < coords.size(); ++l) {
    double u = 0.0;
    for (int d = 0; d < dim; ++d) {
      u += (coords[l * dim + d] - x[d]) * (coords[l * dim + d] - x[d]);
    }
    if (u < r2) out.push_back(static_cast<int>(l));
  }
  return out;
}

void CheckQueries(const std::vector<double>& coords, int dim, double radius,
                  double lo, double hi, std::mt19937& rng) {
  const LocationIndex index(coords, dim, radius);
  std::uniform_real_distribution<double> u(lo, hi);
  for (int query = 0; query < 200; ++query) {
    double x[3];
    for (int d = 0; d < dim; ++d) x[d] = u(rng);
    std::vector<int> found;
    index.ForEachWithin(x, radius * radius, [&](int l, double dist2) {
      double v = 0.0;
      for (int d = 0; d < dim; ++d) {
        v += (coords[l * dim + d] - x[d]) * (coords[l * dim + d] - x[d]);
      }
      EXPECT_DOUBLE_EQ(dist2, v);
      found.push_back(l);
    });
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, BruteForce(coords, dim, x, radius * radius));
  }
}

TEST(LocationIndex, MatchesBruteForce) {
  std::mt19937 rng(11);
  for (int dim : {2, 3}) {
    std::uniform_real_distribution<double> u(0.0, 10.0);
    std::vector<double> coords(500 * dim);
    for (double& c : coords) c = u(rng);
    // Queries inside, around and far outside the bounding box.
    CheckQueries(coords, dim, 1.5, -3.0, 13.0, rng);
    CheckQueries(coords, dim, 0.3, -1.0, 11.0, rng);
    CheckQueries(coords, dim, 30.0, -50.0, 60.0, rng);
  }
}

// Few locations spread far apart with a tiny radius: the cell is enlarged
// to bound the grid size, queries stay exact.
TEST(LocationIndex, SparseLocationsEnlargeCells) {
  std::mt19937 rng(12);
  std::vector<double> coords = {0, 0, 1e4, 1e4, 5e3, 2.0, 5e3 + 0.05, 2.0};
  const LocationIndex index(coords, 2, 0.1);
  EXPECT_GT(index.cell(), 0.1);
  const double x[2] = {5e3 + 0.02, 2.0};
  std::vector<int> found;
  index.ForEachWithin(x, 0.01, [&](int l, double) { found.push_back(l); });
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<int>{2, 3}));
  CheckQueries(coords, 2, 100.0, -200.0, 1.1e4, rng);
}

}  // namespace
}  // namespace vigil::internal
