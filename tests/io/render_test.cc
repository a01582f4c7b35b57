// Figures: ticks, colours, zone outlines, heat field and the SVG itself.
#include "vigil/render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "io_test_util.h"
#include "render/axis_ticks.h"
#include "render/colormap.h"
#include "render/heat_field.h"
#include "render/label_layout.h"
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
  EXPECT_EQ(internal::TickLabel(2e300, 1e300), "2e300");
  EXPECT_EQ(internal::TickLabel(1.5e7, 5e6), "1.5e7");
  EXPECT_EQ(internal::TickLabel(-2.5e-8, 5e-9), "-2.5e-8");
  EXPECT_EQ(internal::TickLabel(0.0, 1e300), "0");
  EXPECT_EQ(internal::TickLabel(1e9 + 2, 1), "1.000000002e9");
}

// Coordinates of 1e300: positive scale, short distinct tick labels.
TEST(AxisTicks, HugeCoordinatesGiveShortDistinctLabels) {
  for (const double scale : {1e-300, 1e-9, 1e7, 1e300}) {
    const internal::Ticks ticks = internal::NiceTicks(1 * scale, 4 * scale, 6);
    ASSERT_GE(ticks.values.size(), 2u) << scale;
    std::vector<std::string> labels;
    for (const double v : ticks.values) {
      labels.push_back(internal::TickLabel(v, ticks.step));
      EXPECT_LE(labels.back().size(), 10u) << labels.back();
      EXPECT_NEAR(std::stod(labels.back()), v, 1e-9 * scale) << labels.back();
    }
    for (size_t i = 1; i < labels.size(); ++i) {
      EXPECT_NE(labels[i], labels[i - 1]);
    }
  }
  EXPECT_TRUE(internal::NiceTicks(-1e308, 1e308, 5).values.empty());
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

// CIELAB (D65) of an sRGB colour, for colour differences (CIE76).
Eigen::Vector3d Lab(const internal::Rgb& c) {
  auto linear = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const Eigen::Vector3d rgb(linear(c.r), linear(c.g), linear(c.b));
  Eigen::Matrix3d to_xyz;
  to_xyz << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192,
      0.9505;
  const Eigen::Vector3d xyz =
      (to_xyz * rgb).cwiseQuotient(Eigen::Vector3d(0.95047, 1.0, 1.08883));
  auto f = [](double t) {
    return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0;
  };
  return {116 * f(xyz.y()) - 16, 500 * (f(xyz.x()) - f(xyz.y())),
          200 * (f(xyz.y()) - f(xyz.z()))};
}

double DeltaE(const internal::Rgb& a, const internal::Rgb& b) {
  return (Lab(a) - Lab(b)).norm();
}

// The colour as seen with a full colour-vision deficiency (Machado, Oliveira
// and Fernandes 2009, severity 1, on linear RGB).
internal::Rgb Simulate(const internal::Rgb& c, const Eigen::Matrix3d& m) {
  auto linear = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  auto gamma = [](double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  };
  const Eigen::Vector3d out =
      m * Eigen::Vector3d(linear(c.r), linear(c.g), linear(c.b));
  return {gamma(out.x()), gamma(out.y()), gamma(out.z())};
}

std::vector<Eigen::Matrix3d> Deficiencies() {
  Eigen::Matrix3d deutan, protan, tritan;
  deutan << 0.367322, 0.860646, -0.227968, 0.280085, 0.672501, 0.047413,
      -0.011820, 0.042940, 0.968881;
  protan << 0.152286, 1.052583, -0.204868, 0.114503, 0.786281, 0.099216,
      -0.003882, -0.048116, 1.051998;
  tritan << 1.255528, -0.076749, -0.178779, -0.078411, 0.930809, 0.147602,
      0.004733, 0.691367, 0.303900;
  return {Eigen::Matrix3d::Identity(), deutan, protan, tritan};
}

// Visible on every part of the heat map: a saturated colour (not white or
// black, which match the map's ends) far from every viridis colour.
TEST(Colormap, AgentColoursStandApartFromTheMap) {
  for (int a = 0; a < 6; ++a) {
    const internal::Rgb c = internal::AgentColor(a);
    EXPECT_GE(Lab(c).tail<2>().norm(), 35.0) << "chroma of agent " << a;
    for (int i = 0; i <= 100; ++i) {
      EXPECT_GE(DeltaE(c, internal::Viridis(i / 100.0)), 30.0)
          << "agent " << a << " vs viridis " << i / 100.0;
    }
  }
}

// Colour-blind safe: agents stay apart as seen with each common deficiency.
TEST(Colormap, AgentColoursStayApartWithColourBlindness) {
  for (const Eigen::Matrix3d& vision : Deficiencies()) {
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < a; ++b) {
        EXPECT_GE(DeltaE(Simulate(internal::AgentColor(a), vision),
                         Simulate(internal::AgentColor(b), vision)),
                  15.0)
            << "agents " << a << " and " << b << ", vision\n"
            << vision;
      }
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

// Whether the segment a-b passes through the open box (sampled finely).
bool SegmentEntersBox(const Vec2& a, const Vec2& b,
                      const internal::PixelBox& box) {
  for (int k = 0; k <= 200; ++k) {
    const Vec2 p = a + (b - a) * (k / 200.0);
    if (p.x() > box.x0 + 1e-9 && p.x() < box.x1 - 1e-9 &&
        p.y() > box.y0 + 1e-9 && p.y() < box.y1 - 1e-9) {
      return true;
    }
  }
  return false;
}

TEST(LabelLayout, LabelsAvoidEachOtherSegmentsAndMarkers) {
  const internal::PixelBox plot{0, 0, 400, 300};
  internal::LabelLayout layout(plot);
  // A path straight through the anchor's right, and a marker to its left.
  layout.AddSegment({100, 154}, {300, 154});
  layout.AddObstacle({60, 140, 95, 160});
  std::vector<internal::PixelBox> placed;
  for (int i = 0; i < 6; ++i) {  // six labels on the same anchor
    const internal::LabelPlacement at = layout.Place(100, 150, 8, 60);
    EXPECT_GE(at.box.x0, plot.x0);
    EXPECT_LE(at.box.x1, plot.x1);
    EXPECT_GE(at.box.y0, plot.y0);
    EXPECT_LE(at.box.y1, plot.y1);
    EXPECT_FALSE(SegmentEntersBox({100, 154}, {300, 154}, at.box)) << i;
    EXPECT_FALSE(at.box.Overlaps({60, 140, 95, 160})) << i;
    for (const internal::PixelBox& other : placed) {
      EXPECT_FALSE(at.box.Overlaps(other)) << i;
    }
    placed.push_back(at.box);
  }
}

TEST(LabelLayout, CentredLabelsKeepTheirPointWhenFree) {
  internal::LabelLayout layout({0, 0, 400, 300});
  const internal::LabelPlacement at = layout.Place(200, 150, 8, 40, true);
  EXPECT_EQ(std::string(at.anchor), "middle");
  EXPECT_DOUBLE_EQ(at.x, 200);
  // The same point again: moved off the first label.
  const internal::LabelPlacement second = layout.Place(200, 150, 8, 40, true);
  EXPECT_FALSE(second.box.Overlaps(at.box));
}

std::string Unescape(std::string text) {
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"&lt;", "<"},
        {"&gt;", ">"},
        {"&quot;", "\""},
        {"&amp;", "&"}}) {
    for (size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at)) {
      text.replace(at, from.size(), to);
      at += to.size();
    }
  }
  return text;
}

// The boxes of the figure's placed labels, from the SVG text.
std::vector<internal::PixelBox> LabelBoxes(const std::string& svg) {
  static const std::regex kLabel(
      R"re(<text class="label" x="([^"]+)" y="([^"]+)" font-size="11" text-anchor="(\w+)"[^>]*>([^<]*)</text>)re");
  std::vector<internal::PixelBox> boxes;
  for (std::sregex_iterator it(svg.begin(), svg.end(), kLabel), end; it != end;
       ++it) {
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    const double w = internal::LabelWidth(Unescape((*it)[4]));
    const std::string anchor = (*it)[3];
    const double x0 = anchor == "start" ? x
                      : anchor == "end" ? x - w
                                        : x - w / 2;
    boxes.push_back({x0, y - 9, x0 + w, y + 3});
  }
  return boxes;
}

// Every agent path of the figure as pixel segments.
std::vector<std::pair<Vec2, Vec2>> PathSegments(const std::string& svg) {
  static const std::regex kPath(R"re(<polyline points="([^"]+)")re");
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (std::sregex_iterator it(svg.begin(), svg.end(), kPath), end; it != end;
       ++it) {
    std::vector<Vec2> points;
    std::stringstream in((*it)[1].str());
    double x, y;
    char comma;
    while (in >> x >> comma >> y) points.push_back({x, y});
    for (size_t i = 1; i < points.size(); ++i) {
      segments.push_back({points[i - 1], points[i]});
    }
  }
  return segments;
}

void ExpectLabelsClear(const std::string& svg, size_t expected_labels) {
  const auto boxes = LabelBoxes(svg);
  ASSERT_EQ(boxes.size(), expected_labels);
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      EXPECT_FALSE(boxes[i].Overlaps(boxes[k])) << "labels " << i << ", " << k;
    }
    for (const auto& [a, b] : PathSegments(svg)) {
      EXPECT_FALSE(SegmentEntersBox(a, b, boxes[i])) << "label " << i;
    }
  }
}

TEST(RenderSvg, LabelsOverlapNeitherPathsNorEachOther) {
  const Scenario s = ParseScenario(kFigureScenario, "f.yaml");
  Trajectory q = s.problem.StraightLine();
  for (int j = 1; j <= 6; ++j) {
    q.position(1, j) = Eigen::Vector2d(j, j == 3 ? 0.2 : 4 - 0.5 * j);
  }
  // Two agents, two zones, a waypoint and a meeting.
  ExpectLabelsClear(RenderSvg(s.problem, q, {}), 6);
}

TEST(RenderSvg, StackedZonesIn3DGetSeparateLabels) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 3
horizon: 4
max_step: 3
agents: [{name: d, start: [0, 0, 0], goal: [6, 4, 0]}]
obstacles:
  - {name: low, box: {min: [2, 2, 1], max: [4, 3, 2]}}
  - {name: high, box: {min: [2, 2, 3], max: [4, 3, 4]}}
)",
                                   "stack.yaml");
  const std::string svg = RenderSvg(s.problem, s.problem.StraightLine(), {});
  ExpectLabelsClear(svg, 3);
}

TEST(RenderSvg, ZonesOverTheWholeViewAreNamedNotHatched) {
  const Scenario s = ParseScenario(R"(format: vigil-scenario/1
dimension: 3
horizon: 4
max_step: 3
agents: [{name: d, start: [0, 0, 1], goal: [6, 4, 1]}]
obstacles:
  - {name: floor, halfspaces: [{normal: [0, 0, 1], offset: 0.2}]}
  - {name: ceiling, halfspaces: [{normal: [0, 0, -1], offset: -5}]}
  - {name: pillar, box: {min: [2, 2, 0], max: [3, 3, 5]}}
)",
                                   "floor.yaml");
  const std::string svg = RenderSvg(s.problem, s.problem.StraightLine(), {});
  EXPECT_EQ(Count(svg, "class=\"zone\""), 1);  // the pillar only
  EXPECT_NE(svg.find(">floor (over all x-y)<"), std::string::npos);
  EXPECT_NE(svg.find(">ceiling (over all x-y)<"), std::string::npos);
  ExpectLabelsClear(svg, 2);  // the agent and the pillar
}

TEST(RenderSvg, HugeCoordinatesKeepAScaleAndShortTicks) {
  Problem problem(2, 4, 1e300);
  problem.AddAgent({"far",
                    Eigen::Vector2d(1e300, 1e300),
                    Eigen::Vector2d(3e300, 2e300),
                    {}});
  const std::string svg = RenderSvg(problem, problem.StraightLine(), {});
  static const std::regex kScale(R"(1 m = ([^ ]+) px)");
  std::smatch scale;
  ASSERT_TRUE(std::regex_search(svg, scale, kScale));
  EXPECT_GT(std::stod(scale[1]), 0.0) << scale[1];
  static const std::regex kText(R"(>([^<]*)</text>)");
  int numbers = 0;
  for (std::sregex_iterator it(svg.begin(), svg.end(), kText), end; it != end;
       ++it) {
    const std::string text = (*it)[1];
    size_t used = 0;
    try {
      std::stod(text, &used);
    } catch (const std::exception&) {
      continue;
    }
    if (used != text.size()) continue;
    ++numbers;
    EXPECT_LE(text.size(), 10u) << text;
  }
  EXPECT_GE(numbers, 4);  // x and y ticks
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
