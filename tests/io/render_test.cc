// Figures: ticks, colours, zone outlines, heat field and the SVG itself.
#include "vigil/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "io_test_util.h"
#include "render/axis_ticks.h"
#include "render/colormap.h"
#include "render/heat_field.h"
#include "render/svg_writer.h"
#include "render/zone_outline.h"
#include "vigil/scenario.h"

namespace vigil {
namespace {

using Vec2 = Eigen::Vector2d;

double Area(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

bool InsideConvex(const std::vector<Vec2>& ccw, const Vec2& p, double eps) {
  for (size_t i = 0; i < ccw.size(); ++i) {
    const Vec2 e = ccw[(i + 1) % ccw.size()] - ccw[i];
    const Vec2 d = p - ccw[i];
    if (e.x() * d.y() - e.y() * d.x() < -eps) return false;
  }
  return true;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(AxisTicks, NiceStepsInsideTheRange) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> centre(-100, 100), width(-3, 3);
  for (int trial = 0; trial < 500; ++trial) {
    const double low = centre(rng), high = low + std::pow(10.0, width(rng));
    const auto ticks = internal::NiceTicks(low, high, 6);
    ASSERT_GE(ticks.values.size(), 2u) << low << " " << high;
    EXPECT_LE(ticks.values.size(), 13u);
    const double mantissa =
        ticks.step / std::pow(10.0, std::floor(std::log10(ticks.step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 ||
                std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << ticks.step;
    for (double v : ticks.values) {
      EXPECT_GE(v, low - 1e-9 * ticks.step);
      EXPECT_LE(v, high + 1e-9 * ticks.step);
      const double k = v / ticks.step;
      EXPECT_NEAR(k, std::round(k), 1e-6);
    }
  }
  const auto ten = internal::NiceTicks(0, 10, 5);
  EXPECT_EQ(ten.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
}

TEST(AxisTicks, Labels) {
  EXPECT_EQ(internal::TickLabel(2.5, 0.5), "2.5");
  EXPECT_EQ(internal::TickLabel(10, 2), "10");
  EXPECT_EQ(internal::TickLabel(0.05, 0.01), "0.05");
  EXPECT_EQ(internal::TickLabel(-1e-17, 0.1), "0.0");
}

TEST(Colormap, ViridisEndsAndMonotoneLightness) {
  EXPECT_EQ(internal::Hex(internal::Viridis(0)), "#440154");
  EXPECT_EQ(internal::Hex(internal::Viridis(1)), "#fde725");
  EXPECT_EQ(internal::Hex(internal::Viridis(-3)), "#440154");
  EXPECT_EQ(internal::Hex(internal::Viridis(7)), "#fde725");
  EXPECT_EQ(internal::Hex(internal::Viridis(std::nan(""))), "#440154");
  double previous = -1;
  for (int i = 0; i <= 200; ++i) {
    const double l = internal::Luminance(internal::Viridis(i / 200.0));
    EXPECT_GT(l, previous) << i;
    previous = l;
  }
}

TEST(Colormap, AgentColoursStandApartFromTheMap) {
  for (int a = 0; a < 6; ++a) {
    const internal::Rgb c = internal::AgentColor(a);
    for (int i = 0; i <= 100; ++i) {
      const internal::Rgb v = internal::Viridis(i / 100.0);
      const double d = std::hypot(c.r - v.r, c.g - v.g, c.b - v.b);
      EXPECT_GT(d, 0.3) << "agent " << a << " vs viridis " << i / 100.0;
    }
    for (int b = 0; b < a; ++b) {
      EXPECT_NE(internal::Hex(c), internal::Hex(internal::AgentColor(b)));
    }
  }
}

TEST(ZoneOutline, HullContainsEveryPointAndUsesOnlyThem) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec2> points(30);
    for (Vec2& p : points) p = Vec2(g(rng), g(rng));
    const auto hull = internal::ConvexHull(points);
    ASSERT_GE(hull.size(), 3u);
    EXPECT_GT(Area(hull), 0);  // counter-clockwise
    for (const Vec2& p : points) EXPECT_TRUE(InsideConvex(hull, p, 1e-12));
    for (const Vec2& h : hull) {
      EXPECT_NE(std::find(points.begin(), points.end(), h), points.end());
    }
  }
}

TEST(ZoneOutline, ClipMatchesPointMembershipAndIsIdempotent) {
  const std::vector<Vec2> triangle = {{-1, -1}, {3, 0}, {0, 2.5}};
  const Vec2 low(0, 0), high(2, 2);
  const auto clipped = internal::ClipToBox(triangle, low, high);
  ASSERT_GE(clipped.size(), 3u);
  for (const Vec2& p : clipped) {
    EXPECT_TRUE((p.array() >= low.array() - 1e-12).all());
    EXPECT_TRUE((p.array() <= high.array() + 1e-12).all());
  }
  const auto twice = internal::ClipToBox(clipped, low, high);
  EXPECT_NEAR(Area(twice), Area(clipped), 1e-12);
  // Brute force: sample points are in the clipped polygon iff in both.
  for (double x = -1.05; x < 3.1; x += 0.1) {
    for (double y = -1.05; y < 3.1; y += 0.1) {
      const Vec2 p(x, y);
      const bool both = InsideConvex(triangle, p, 0) &&
                        (p.array() >= low.array()).all() &&
                        (p.array() <= high.array()).all();
      EXPECT_EQ(InsideConvex(clipped, p, 1e-12), both) << x << " " << y;
    }
  }
  EXPECT_TRUE(internal::ClipToBox(triangle, Vec2(5, 5), Vec2(6, 6)).empty());
}

TEST(ZoneOutline, ThreeDimensionalZonesAreProjected) {
  const ConvexZone box =
      ConvexZone::Box(Eigen::Vector3d(1, 3, 0), Eigen::Vector3d(2, 4.5, 1));
  EXPECT_NEAR(Area(internal::ZoneOutline(box, Vec2(-10, -10), Vec2(10, 10))),
              1.5, 1e-9);
  // Octahedron |x| + |y| + |z| < 1 projects onto the diamond of area 2.
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      for (double sz : {-1.0, 1.0}) {
        normals.push_back(Eigen::Vector3d(sx, sy, sz));
        offsets.push_back(1.0);
      }
    }
  }
  const ConvexZone octahedron = ConvexZone::Halfspaces(normals, offsets);
  const auto diamond =
      internal::ZoneOutline(octahedron, Vec2(-10, -10), Vec2(10, 10));
  EXPECT_NEAR(Area(diamond), 2.0, 1e-9);
  // An infinite slab is cut by the figure's box.
  const ConvexZone slab = ConvexZone::Halfspaces(
      {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)}, {1.0, 0.0});
  EXPECT_NEAR(Area(internal::ZoneOutline(slab, Vec2(0, -5), Vec2(4, 5))), 4.0,
              1e-9);
}

TEST(SvgWriter, EscapesAndNumbers) {
  EXPECT_EQ(internal::SvgEscape("a<b & \"c\"'"),
            "a&lt;b &amp; &quot;c&quot;&apos;");
  EXPECT_EQ(internal::SvgNumber(12.5), "12.5");
  EXPECT_EQ(internal::SvgNumber(3.0), "3");
  EXPECT_EQ(internal::SvgNumber(-0.001), "0");
  internal::SvgWriter svg(10, 20);
  svg.Open("g");
  svg.Element("text", {{"x", "1"}}, "<hi>");
  const std::string doc = svg.Finish();
  EXPECT_NE(doc.find("<text x=\"1\">&lt;hi&gt;</text>"), std::string::npos);
  EXPECT_NE(doc.find("</g>"), std::string::npos);
  EXPECT_NE(doc.find("</svg>"), std::string::npos);
}

constexpr char kFigureScenario[] = R"(format: vigil-scenario/1
name: figure
dimension: 2
horizon: 6
max_step: 3
agents:
  - {name: "a<1>", start: [0, 0], goal: [6, 0]}
  - {name: b, start: [0, 4]}
map: {grid: {min: [0, 0], max: [6, 4], spacing: 1}}
obstacles:
  - {name: rock, box: {min: [2, 1], max: [3, 2]}}
  - {name: wedge, polygon: [[4, 3], [5, 3], [5, 4]]}
waypoints: [{name: visit, point: [1, 3], radius: 0.4}]
meetings: [{name: greet, agents: ["a<1>", b], window: [1, 5], distance: 0.5}]
bounds: {min: [0, 0], max: [6, 4]}
)";

TEST(HeatField, RegularGridHoldsTheFinalInformation) {
  const Scenario s = ParseScenario(kFigureScenario, "f.yaml");
  const Trajectory q = s.problem.StraightLine();
  const auto* info = s.problem.information();
  const auto field = internal::ComputeHeatField(*info, q);
  ASSERT_TRUE(field.regular);
  EXPECT_EQ(field.nx, 7);
  EXPECT_EQ(field.ny, 5);
  const auto values = info->FinalInformation(q);
  for (size_t l = 0; l < values.size(); ++l) {
    const auto& c = info->locations()[l];
    EXPECT_EQ(field.At(static_cast<int>(std::lround(c[0])),
                       static_cast<int>(std::lround(c[1]))),
              values[l]);
  }
  EXPECT_EQ(field.min, *std::min_element(values.begin(), values.end()));
  EXPECT_EQ(field.max, *std::max_element(values.begin(), values.end()));
}

TEST(HeatField, ThreeDimensionalColumnsAreAveraged) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 3
horizon: 4
max_step: 2
agents: [{name: d, start: [0, 0, 0], goal: [2, 2, 2]}]
map: {grid: {min: [0, 0, 0], max: [2, 2, 2], spacing: 1}}
)",
                                   "d.yaml");
  const Trajectory q = s.problem.StraightLine();
  const auto* info = s.problem.information();
  const auto field = internal::ComputeHeatField(*info, q);
  EXPECT_TRUE(field.averaged_over_z);
  const auto values = info->FinalInformation(q);
  double sum = 0;
  int n = 0;
  for (size_t l = 0; l < values.size(); ++l) {
    if (info->locations()[l][0] == 1 && info->locations()[l][1] == 2) {
      sum += values[l], ++n;
    }
  }
  ASSERT_EQ(n, 3);
  EXPECT_NEAR(field.At(1, 2), sum / 3, 1e-12);
}

TEST(RenderSvg, DrawsEveryElement) {
  const Scenario s = ParseScenario(kFigureScenario, "f.yaml");
  Trajectory q = s.problem.StraightLine();
  // b comes down to meet a at step 3 (closest there by construction).
  for (int j = 1; j <= 6; ++j) {
    q.position(1, j) = Eigen::Vector2d(j, j == 3 ? 0.2 : 4 - 0.5 * j);
  }
  RenderOptions options;
  options.title = "my figure";
  const std::string svg = RenderSvg(s.problem, q, options);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("my figure"), std::string::npos);
  EXPECT_NE(svg.find(">rock<"), std::string::npos);
  EXPECT_NE(svg.find(">wedge<"), std::string::npos);
  EXPECT_GE(Count(svg, "<polygon"), 4);  // fill + outline per zone
  EXPECT_NE(svg.find(">visit<"), std::string::npos);
  EXPECT_NE(svg.find("greet @ t=3 s"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;1&gt;"), std::string::npos);  // escaped name
  EXPECT_EQ(svg.find("a<1>"), std::string::npos);
  EXPECT_NE(svg.find("final information Y_T"), std::string::npos);
  EXPECT_NE(svg.find("x [m]"), std::string::npos);
  EXPECT_NE(svg.find("free end"), std::string::npos);  // b has no goal
  EXPECT_EQ(Count(svg, "<polyline"), 4);  // halo + colour per agent
  EXPECT_EQ(svg.find("<animate"), std::string::npos);
  options.animate = true;
  const std::string animated = RenderSvg(s.problem, q, options);
  EXPECT_EQ(Count(animated, "<animate "), 4);  // cx and cy per agent
}

TEST(RenderSvg, ThreeDimensionsSayProjected) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 3
horizon: 4
max_step: 2
agents: [{name: d, start: [0, 0, 0], goal: [2, 2, 2]}]
obstacles: [{box: {min: [1, 0, 0.5], max: [1.5, 0.5, 1]}}]
)",
                                   "d.yaml");
  RenderOptions options;
  options.title = "drone";
  const std::string svg =
      RenderSvg(s.problem, s.problem.StraightLine(), options);
  EXPECT_NE(svg.find("projected onto x-y"), std::string::npos);
  EXPECT_NE(svg.find(">obstacle1<"), std::string::npos);
  EXPECT_EQ(svg.find("final information"), std::string::npos);  // no map
}

TEST(RenderSvg, ScatteredLocationsAreDiscs) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 2
horizon: 4
max_step: 2
agents: [{name: a, start: [0, 0], goal: [2, 2]}]
map: {locations: [[0, 2], [1, 1], [2, 0]]}
)",
                                   "s.yaml");
  const Trajectory q = s.problem.StraightLine();
  const auto field = internal::ComputeHeatField(*s.problem.information(), q);
  EXPECT_FALSE(field.regular);
  ASSERT_EQ(field.points.size(), 3u);
  EXPECT_NEAR(field.radius, 0.5 * std::sqrt(2.0), 1e-12);
  const std::string svg = RenderSvg(s.problem, q, {});
  // Three map discs, the agent's start and 3 step dots, the legend's start.
  EXPECT_EQ(Count(svg, "<circle"), 3 + 4 + 1);
  EXPECT_EQ(svg.find("free end"), std::string::npos);
}

TEST(RenderSvg, RsvgReadsTheFigure) {
  if (std::system("rsvg-convert --version >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "rsvg-convert not installed";
  }
  testing::TempDir dir;
  const Scenario s = ParseScenario(kFigureScenario, "f.yaml");
  RenderOptions options;
  options.animate = true;
  const auto svg = dir.Write(
      "f.svg", RenderSvg(s.problem, s.problem.StraightLine(), options));
  const std::string command = "rsvg-convert -o '" +
                              (dir.path() / "f.png").string() + "' '" +
                              svg.string() + "' 2>/dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0);
  EXPECT_GT(std::filesystem::file_size(dir.path() / "f.png"), 1000u);
}

}  // namespace
}  // namespace vigil
