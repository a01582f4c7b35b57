// Figures of audits: the reach-set ellipse against sampled reach sets, and
// the SVG elements for reach sets and protected zones.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "render/reach_ellipse.h"
#include "vigil/audit.h"
#include "vigil/render.h"

namespace vigil {
namespace {

using internal::Ellipse2;
using internal::ReachEllipse;

// (x - c) in the ellipse's own axes, scaled: <= 1 inside.
double EllipseLevel(const Ellipse2& e, const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = x - e.centre;
  const double u = std::cos(e.angle) * d.x() + std::sin(e.angle) * d.y();
  const double v = -std::sin(e.angle) * d.x() + std::cos(e.angle) * d.y();
  return std::hypot(u / e.rx, v / e.ry);
}

// Support function of the ellipse in direction (cos phi, sin phi).
double Support(const Ellipse2& e, double phi) {
  return std::hypot(e.rx * std::cos(phi - e.angle),
                    e.ry * std::sin(phi - e.angle));
}

TEST(ReachEllipse, TwoDimensionalBoundaryHasTheBudgetAsFocalSum) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-5, 5), extra(0.01, 4);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d p1(coordinate(rng), coordinate(rng));
    const Eigen::Vector2d p2(coordinate(rng), coordinate(rng));
    const double budget = (p2 - p1).norm() + extra(rng);
    const Ellipse2 e = ReachEllipse(p1, p2, budget);
    EXPECT_NEAR(e.rx, budget / 2, 1e-12);
    for (int k = 0; k < 16; ++k) {
      const double t = 2 * std::numbers::pi * k / 16;
      const Eigen::Vector2d boundary =
          e.centre +
          e.rx * std::cos(t) *
              Eigen::Vector2d(std::cos(e.angle), std::sin(e.angle)) +
          e.ry * std::sin(t) *
              Eigen::Vector2d(-std::sin(e.angle), std::cos(e.angle));
      EXPECT_NEAR((boundary - p1).norm() + (boundary - p2).norm(), budget,
                  1e-9);
    }
  }
}

TEST(ReachEllipse, CoincidentFociGiveTheBall) {
  const Eigen::Vector2d p(1, 2);
  const Ellipse2 e = ReachEllipse(p, p, 6.0);
  EXPECT_DOUBLE_EQ(e.rx, 3.0);
  EXPECT_DOUBLE_EQ(e.ry, 3.0);
  EXPECT_EQ(e.centre, p);
}

TEST(ReachEllipse, ShortBudgetCollapsesToTheSegment) {
  const Ellipse2 e =
      ReachEllipse(Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), 3.0);
  EXPECT_DOUBLE_EQ(e.rx, 2.0);
  EXPECT_DOUBLE_EQ(e.ry, 0.0);
}

// The x-y shadow of a sampled spheroid: inside the ellipse, and touching
// it in every direction.
TEST(ReachEllipse, ThreeDimensionalShadowMatchesSampledSpheroid) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-3, 3), extra(0.1, 3);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector3d p1(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d p2(coordinate(rng), coordinate(rng), coordinate(rng));
    const double budget = (p2 - p1).norm() + extra(rng);
    const Ellipse2 e = ReachEllipse(p1, p2, budget);
    // Spheroid surface: centre + a cos(s) u + b sin(s) (cos(r) n1 + sin(r) n2).
    const Eigen::Vector3d c = 0.5 * (p1 + p2), u = (p2 - p1).normalized();
    const Eigen::Vector3d n1 = u.unitOrthogonal(), n2 = u.cross(n1);
    const double a = budget / 2, f = (p2 - p1).norm() / 2;
    const double b = std::sqrt(a * a - f * f);
    std::vector<Eigen::Vector2d> shadow;
    const int n = 200;
    for (int i = 0; i <= n; ++i) {
      const double s = std::numbers::pi * i / n;
      for (int j = 0; j < n; ++j) {
        const double r = 2 * std::numbers::pi * j / n;
        const Eigen::Vector3d x =
            c + a * std::cos(s) * u +
            b * std::sin(s) * (std::cos(r) * n1 + std::sin(r) * n2);
        ASSERT_NEAR((x - p1).norm() + (x - p2).norm(), budget, 1e-9);
        shadow.push_back(x.head<2>());
      }
    }
    for (const Eigen::Vector2d& x : shadow) {
      ASSERT_LE(EllipseLevel(e, x), 1.0 + 1e-9) << trial;
    }
    for (int k = 0; k < 12; ++k) {
      const double phi = 2 * std::numbers::pi * k / 12;
      const Eigen::Vector2d d(std::cos(phi), std::sin(phi));
      double reach = -1e300;
      for (const Eigen::Vector2d& x : shadow) {
        reach = std::max(reach, d.dot(x - e.centre));
      }
      EXPECT_NEAR(reach, Support(e, phi), 2e-3 * a) << trial << " " << k;
    }
  }
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// Two agents past two zones, one of them protected.
Problem TwoAgents() {
  Problem problem(2, 10, 1.0);
  problem.AddAgent({"a", Eigen::Vector2d(0, 0), Eigen::Vector2d(8, 0), {}});
  problem.AddAgent({"b", Eigen::Vector2d(0, 3), Eigen::Vector2d(8, 3), {}});
  // The figure's extent comes from bounds and paths, not from zones.
  problem.AddBounds("bounds", Eigen::Vector2d(-1, -4), Eigen::Vector2d(9, 7));
  problem.AddZone(
      "vault", ConvexZone::Box(Eigen::Vector2d(3, -3), Eigen::Vector2d(5, -2)));
  problem.AddZone(
      "rock", ConvexZone::Box(Eigen::Vector2d(3, 5), Eigen::Vector2d(5, 6)));
  return problem;
}

TEST(RenderAudit, ReachSetsAndProtectedZonesAreDrawn) {
  const Problem problem = TwoAgents();
  const Trajectory q = problem.StraightLine();
  RenderOptions options;
  options.protected_zones = {"vault"};
  AuditReport audit;
  audit.secure = false;
  audit.observed_steps = {{0, 10}, {10}};
  // The same closed gap for two zones is drawn once; one open gap.
  audit.breaches = {{0, 0, 10, "vault", 2.0},
                    {0, 0, 10, "vault2", 1.0},
                    {1, -1, 10, "vault", 0.5}};
  options.audit = audit;
  const std::string svg = RenderSvg(problem, q, options);
  EXPECT_EQ(Count(svg, "<ellipse class=\"reach-set\""), 1);
  EXPECT_EQ(Count(svg, "<ellipse class=\"reach-set open-gap\""), 1);
  EXPECT_EQ(Count(svg, "class=\"protected-zone\""), 1);
  EXPECT_EQ(Count(svg, "class=\"zone\""), 1);
  EXPECT_NE(svg.find("vault (protected)"), std::string::npos);
  EXPECT_NE(svg.find("reach set (unseen)"), std::string::npos);
  EXPECT_NE(svg.find("protected zone"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"observed\""), 3);  // 2 foci + 1 centre
}

TEST(RenderAudit, ClosedGapEllipseHasTheBudgetAsMajorAxis) {
  const Problem problem = TwoAgents();
  const Trajectory q = problem.StraightLine();
  RenderOptions options;
  AuditReport audit;
  audit.secure = false;
  audit.observed_steps = {{0, 10}, {}};
  audit.breaches = {{0, 0, 10, "vault", 2.0}};
  options.audit = audit;
  const std::string svg = RenderSvg(problem, q, options);
  // Scale from the comment "1 m = S px"; rx = budget / 2 = 5 m.
  const size_t at = svg.find("1 m = ");
  ASSERT_NE(at, std::string::npos);
  const double scale = std::stod(svg.substr(at + 6));
  const size_t rx = svg.find("rx=\"", svg.find("class=\"reach-set\""));
  ASSERT_NE(rx, std::string::npos);
  EXPECT_NEAR(std::stod(svg.substr(rx + 4)), 5.0 * scale, 0.05);
}

TEST(RenderAudit, NothingExtraWithoutAuditOrProtectedZones) {
  const Problem problem = TwoAgents();
  const std::string svg = RenderSvg(problem, problem.StraightLine(), {});
  EXPECT_EQ(svg.find("reach-set"), std::string::npos);
  EXPECT_EQ(svg.find("protected"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"zone\""), 2);
}

// The box (x0, y0, x1, y1 in pixels, 11 px font) of the one label that
// starts with `prefix`.
std::vector<std::array<double, 4>> LabelBoxes(const std::string& svg,
                                              const std::string& prefix) {
  std::vector<std::array<double, 4>> boxes;
  for (size_t at = svg.find(">" + prefix); at != std::string::npos;
       at = svg.find(">" + prefix, at + 1)) {
    const size_t open = svg.rfind("<text", at);
    const double x = std::stod(svg.substr(svg.find(" x=\"", open) + 4));
    const double y = std::stod(svg.substr(svg.find(" y=\"", open) + 4));
    const size_t anchor = svg.find("text-anchor=\"", open) + 13;
    const double width =
        6.5 * static_cast<double>(svg.find("</text>", at) - (at + 1));
    const double x0 = svg.compare(anchor, 5, "start") == 0 ? x
                      : svg.compare(anchor, 3, "end") == 0 ? x - width
                                                           : x - width / 2;
    boxes.push_back({x0, y - 9, x0 + width, y + 3});
  }
  return boxes;
}

TEST(RenderAudit, LabelsOfNearbyMeetingsDoNotOverprint) {
  Problem problem = TwoAgents();
  // Three meetings at the same steps: their markers coincide.
  for (const char* name : {"m1", "m2", "m3"}) {
    problem.AddMeeting(name, 0, 1, {4, 6}, 0.5);
  }
  const std::string svg = RenderSvg(problem, problem.StraightLine(), {});
  std::vector<std::array<double, 4>> boxes;
  for (const char* label : {"m1 @", "m2 @", "m3 @"}) {
    const auto found = LabelBoxes(svg, label);
    ASSERT_EQ(found.size(), 1u) << label;
    boxes.push_back(found[0]);
  }
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const bool apart =
          boxes[i][2] <= boxes[j][0] || boxes[j][2] <= boxes[i][0] ||
          boxes[i][3] <= boxes[j][1] || boxes[j][3] <= boxes[i][1];
      EXPECT_TRUE(apart) << i << " " << j;
    }
  }
}

}  // namespace
}  // namespace vigil
