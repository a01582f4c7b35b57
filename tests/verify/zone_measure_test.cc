// The zone measure's broad phase (a grid over the plan's segments) reports
// exactly what measuring every agent's every segment (or position) reports:
// the same depth, agent and step, on random zones and plans, 2-D and 3-D,
// with clustered, spread, long and coincident segments.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "verify/zone_penetration.h"
#include "vigil/constraints.h"
#include "vigil/problem.h"
#include "vigil/verifier.h"

namespace vigil {
namespace {

std::string Name(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

struct Worst {
  double depth = 0.0;
  int agent = -1, step = -1;
};

// Every unit, agent-major, the first of equal depths kept.
Worst BruteForce(const Trajectory& q, const ConvexZone& zone, double margin,
                 bool segments) {
  internal::ZonePenetration measure(zone.normals(), zone.offsets(), margin);
  Worst worst;
  for (int a = 0; a < q.num_agents(); ++a) {
    const int last = segments ? q.horizon() - 1 : q.horizon();
    for (int j = 0; j <= last; ++j) {
      const double depth =
          segments ? measure.Segment(q.at(a, j), q.at(a, j + 1)).distance
                   : measure.Point(q.at(a, j));
      if (depth > worst.depth) worst = {depth, a, j};
    }
  }
  return worst;
}

// A random convex zone: a box, or (2-D) a rotated polygon, or a few
// half-spaces that may leave it unbounded.
ConvexZone RandomZone(int dim, double size, std::mt19937* rng) {
  std::uniform_real_distribution<double> where(-size, size);
  std::uniform_real_distribution<double> width(0.05, 0.4 * size);
  std::uniform_int_distribution<int> kind(0, 2);
  switch (kind(*rng)) {
    case 0: {
      Eigen::VectorXd lo(dim), hi(dim);
      for (int i = 0; i < dim; ++i) {
        lo[i] = where(*rng);
        hi[i] = lo[i] + width(*rng);
      }
      return ConvexZone::Box(lo, hi);
    }
    case 1:
      if (dim == 2) {
        const Eigen::Vector2d c(where(*rng), where(*rng));
        const double r = width(*rng), phase = where(*rng);
        std::vector<Eigen::Vector2d> vertices;
        for (int k = 0; k < 5; ++k) {
          const double t = phase + 2.0 * M_PI * k / 5.0;
          vertices.push_back(c + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
        }
        return ConvexZone::Polygon(vertices);
      }
      [[fallthrough]];
    default: {
      std::normal_distribution<double> normal(0.0, 1.0);
      std::uniform_int_distribution<int> faces(1, 4);
      std::vector<Eigen::VectorXd> normals;
      std::vector<double> offsets;
      const int k = faces(*rng);
      for (int f = 0; f < k; ++f) {
        Eigen::VectorXd n(dim);
        for (int i = 0; i < dim; ++i) n[i] = normal(*rng);
        normals.push_back(n);
        offsets.push_back(where(*rng) * n.norm() * 0.5 - 0.3 * size * n.norm());
      }
      return ConvexZone::Halfspaces(normals, offsets);
    }
  }
}

// Random walks; some agents parked on one point, some with long jumps.
Trajectory RandomPlan(int agents, int horizon, int dim, double size,
                      std::mt19937* rng) {
  Trajectory q(agents, horizon, dim);
  std::uniform_real_distribution<double> where(-size, size);
  std::normal_distribution<double> step(0.0, 0.05 * size);
  std::uniform_int_distribution<int> kind(0, 9);
  for (int a = 0; a < agents; ++a) {
    const int k = kind(*rng);
    for (int i = 0; i < dim; ++i) q.at(a, 0)[i] = where(*rng);
    for (int j = 1; j <= horizon; ++j) {
      for (int i = 0; i < dim; ++i) {
        const double prev = q.at(a, j - 1)[i];
        q.at(a, j)[i] = k == 0   ? prev                // parked
                        : k == 1 ? where(*rng) * 3.0   // long jumps
                                 : prev + step(*rng);  // a walk
      }
    }
  }
  return q;
}

constexpr int kZonesPerCase = 30;

// Checks every zone row; returns how many zones the plan enters.
int ExpectSameAsBruteForce(int dim, bool segments, unsigned seed) {
  std::mt19937 rng(seed);
  const int agents = 12, horizon = 40;
  const double size = 10.0;
  Problem problem(dim, horizon, 100.0);
  const Trajectory q = RandomPlan(agents, horizon, dim, size, &rng);
  for (int a = 0; a < agents; ++a) {
    problem.AddAgent({Name("a", a),
                      Eigen::Map<const Eigen::VectorXd>(q.at(a, 0), dim),
                      std::nullopt, std::nullopt});
  }
  std::uniform_real_distribution<double> margin(0.0, 1.0);
  std::vector<ConvexZone> zones;
  std::vector<double> margins;
  for (int z = 0; z < kZonesPerCase; ++z) {
    zones.push_back(RandomZone(dim, size, &rng));
    margins.push_back(z % 3 == 0 ? 0.0 : margin(rng));
    ZoneOptions options;
    options.margin = margins.back();
    options.segments = segments;
    problem.AddConstraint(std::make_unique<ZoneConstraint>(
        Name("zone", z), zones.back(), agents, horizon, options));
  }
  const VerificationReport report = Verify(problem, q);
  int entered = 0;
  for (int z = 0; z < static_cast<int>(zones.size()); ++z) {
    const Worst expected = BruteForce(q, zones[z], margins[z], segments);
    const ConstraintViolation* row = nullptr;
    for (const auto& r : report.constraints) {
      if (r.name == Name("zone", z)) row = &r;
    }
    if (row == nullptr) {
      ADD_FAILURE() << "no row for zone " << z;
      continue;
    }
    EXPECT_EQ(0, std::memcmp(&row->violation, &expected.depth, sizeof(double)))
        << "zone " << z << ": " << row->violation << " vs " << expected.depth;
    EXPECT_EQ(row->agent, expected.agent) << "zone " << z;
    EXPECT_EQ(row->step, expected.step) << "zone " << z;
    entered += expected.agent >= 0;
  }
  return entered;
}

// Over the seeds, zones entered and zones missed both occur.
void ExpectBothOutcomes(int entered, int cases) {
  EXPECT_GT(entered, 0);
  EXPECT_LT(entered, cases * kZonesPerCase);
}

TEST(ZoneMeasure, SegmentsMatchTheBruteForce2d) {
  int entered = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    entered += ExpectSameAsBruteForce(2, true, seed);
  }
  ExpectBothOutcomes(entered, 8);
}

TEST(ZoneMeasure, SegmentsMatchTheBruteForce3d) {
  int entered = 0;
  for (unsigned seed = 11; seed <= 18; ++seed) {
    entered += ExpectSameAsBruteForce(3, true, seed);
  }
  ExpectBothOutcomes(entered, 8);
}

TEST(ZoneMeasure, PositionsMatchTheBruteForce) {
  int entered = 0;
  for (unsigned seed = 21; seed <= 26; ++seed) {
    entered += ExpectSameAsBruteForce(2, false, seed);
    entered += ExpectSameAsBruteForce(3, false, seed + 100);
  }
  ExpectBothOutcomes(entered, 12);
}

// Every agent on one point (a grid of one cell) inside and outside a zone.
TEST(ZoneMeasure, CoincidentPositions) {
  Problem problem(2, 3, 1.0);
  Trajectory q(3, 3, 2);
  for (double& v : q.data()) v = 0.5;
  for (int a = 0; a < 3; ++a) {
    problem.AddAgent(
        {Name("a", a), Eigen::Vector2d(0.5, 0.5), std::nullopt, std::nullopt});
  }
  problem.AddConstraint(std::make_unique<ZoneConstraint>(
      "in", ConvexZone::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), 3,
      3));
  problem.AddConstraint(std::make_unique<ZoneConstraint>(
      "out", ConvexZone::Box(Eigen::Vector2d(2, 2), Eigen::Vector2d(3, 3)), 3,
      3));
  const VerificationReport report = Verify(problem, q);
  for (const auto& row : report.constraints) {
    if (row.name == "in") {
      EXPECT_DOUBLE_EQ(row.violation, 0.5);
      EXPECT_EQ(row.agent, 0);
      EXPECT_EQ(row.step, 0);
    }
    if (row.name == "out") {
      EXPECT_EQ(row.violation, 0.0);
      EXPECT_EQ(row.agent, -1);
    }
  }
}

}  // namespace
}  // namespace vigil
