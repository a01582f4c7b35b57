// RenderSvg: the plan figure (see vigil/render.h for what it shows).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <tuple>
#include <variant>

#include "constraints/builtin_kind.h"
#include "render/axis_ticks.h"
#include "render/colormap.h"
#include "render/heat_field.h"
#include "render/label_layout.h"
#include "render/reach_ellipse.h"
#include "render/svg_writer.h"
#include "render/zone_outline.h"
#include "vigil/constraints.h"
#include "vigil/information_objective.h"
#include "vigil/render.h"

namespace vigil {
namespace {

using internal::Hex;
using internal::Rgb;
using internal::SvgAttributes;
using internal::SvgJoin;
using internal::SvgNumber;
using internal::SvgWriter;
using Vec2 = Eigen::Vector2d;

constexpr double kLeft = 64, kBottom = 52, kRight = 16;
constexpr double kBarGap = 22, kBarWidth = 16, kBarLabels = 64;
constexpr double kLegendWidth = 150;
const char* const kZoneFill = "#9a9a9a";
const char* const kProtectedFill = "#d62728";
const char* const kProtectedInk = "#7a0000";
const char* const kInk = "#1a1a1a";

Vec2 XY(const double* p) { return {p[0], p[1]}; }

// Outline of a path: dark, except around (near-)black paths.
const char* Halo(const Rgb& colour) {
  return internal::Luminance(colour) < 0.05 ? "#ffffff" : kInk;
}

std::string Format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

// World (metres) to pixels, y up, equal scale on both axes.
struct Frame {
  Vec2 low, high;  // world extent
  double scale = 1, left = 0, top = 0;
  double width() const { return (high.x() - low.x()) * scale; }
  double height() const { return (high.y() - low.y()) * scale; }
  double X(double x) const { return left + (x - low.x()) * scale; }
  double Y(double y) const { return top + (high.y() - y) * scale; }
  std::string Points(const std::vector<Vec2>& points) const {
    std::string out;
    for (const Vec2& p : points) {
      if (!out.empty()) out += ' ';
      out.append(SvgNumber(X(p.x()))).append(",").append(SvgNumber(Y(p.y())));
    }
    return out;
  }
};

// What is drawn, gathered from the problem once.
struct Scene {
  const BoundsConstraint* bounds = nullptr;
  std::vector<const ZoneConstraint*> zones;
  std::vector<const WaypointConstraint*> waypoints;
  std::vector<const MeetingConstraint*> meetings;
  std::optional<internal::HeatField> heat;
  bool any_free_end = false, any_goal = false;
  std::vector<std::string> protected_zones;
  bool any_protected = false, any_forbidden_only = false;
  const AuditReport* audit = nullptr;
  bool IsProtected(const std::string& zone) const {
    return std::find(protected_zones.begin(), protected_zones.end(), zone) !=
           protected_zones.end();
  }
};

// Every kind has an AddToScene overload (a kind without one does not
// compile), so a new kind is given a drawing or left out here explicitly.
// Travel bounds, separation and reach sets are seen in the paths and the
// audit's marks.
void AddToScene(const Constraint& c, const BoundsSpec&, Scene* scene) {
  scene->bounds = internal::KindIf<BoundsSpec>(c);
}
void AddToScene(const Constraint& c, const ZoneSpec&, Scene* scene) {
  scene->zones.push_back(internal::KindIf<ZoneSpec>(c));
  const bool guarded = scene->IsProtected(c.name());
  scene->any_protected |= guarded;
  scene->any_forbidden_only |= !guarded;
}
void AddToScene(const Constraint& c, const WaypointSpec&, Scene* scene) {
  scene->waypoints.push_back(internal::KindIf<WaypointSpec>(c));
}
void AddToScene(const Constraint& c, const MeetingSpec&, Scene* scene) {
  scene->meetings.push_back(internal::KindIf<MeetingSpec>(c));
}
void AddToScene(const Constraint&, const TravelBoundSpec&, Scene*) {}
void AddToScene(const Constraint&, const SeparationSpec&, Scene*) {}
void AddToScene(const Constraint&, const ReachSetSpec&, Scene*) {}

Scene Gather(const Problem& problem, const Trajectory& q,
             const RenderOptions& options) {
  Scene scene;
  scene.protected_zones = options.protected_zones;
  if (options.audit) scene.audit = &*options.audit;
  for (int c = 0; c < problem.num_constraints(); ++c) {
    const Constraint& constraint = problem.constraint(c);
    if (constraint.spec() == nullptr) continue;  // a user's: not drawn
    std::visit([&](const auto& spec) { AddToScene(constraint, spec, &scene); },
               *constraint.spec());
  }
  if (const InformationObjective* info = problem.information()) {
    scene.heat = internal::ComputeHeatField(*info, q);
  }
  for (const Agent& a : problem.agents()) {
    scene.any_free_end |= !a.goal;
    scene.any_goal |= a.goal.has_value();
  }
  return scene;
}

// Bounds, map, paths and waypoints, with a small margin.
std::pair<Vec2, Vec2> Extent(const Scene& scene, const Trajectory& q) {
  Vec2 low = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 high = -low;
  auto add = [&](const Vec2& p, double r = 0.0) {
    low = low.cwiseMin(p - Vec2::Constant(r));
    high = high.cwiseMax(p + Vec2::Constant(r));
  };
  if (scene.bounds) {
    add(scene.bounds->min().head<2>());
    add(scene.bounds->max().head<2>());
  }
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 0; j <= q.horizon(); ++j) add(XY(q.at(a, j)));
  }
  for (const auto* w : scene.waypoints) add(w->point().head<2>(), w->radius());
  if (scene.heat && scene.heat->regular) {
    const auto& h = *scene.heat;
    add({h.x0, h.y0});
    add({h.x0 + (h.nx - 1) * h.spacing, h.y0 + (h.ny - 1) * h.spacing});
  } else if (scene.heat) {
    for (const Vec2& p : scene.heat->points) add(p, scene.heat->radius);
  }
  const double span = std::max({high.x() - low.x(), high.y() - low.y(), 1.0});
  const Vec2 pad = Vec2::Constant(0.03 * span);
  return {low - pad, high + pad};
}

std::string AgentLabel(const Problem& problem, const std::vector<int>& agents) {
  if (static_cast<int>(agents.size()) == problem.num_agents()) return "";
  std::string out;
  for (int a : agents) out += (out.empty() ? "" : ",") + problem.agent(a).name;
  return SvgJoin({" (", out, ")"});
}

void DrawHeatMap(const internal::HeatField& heat, const Frame& frame,
                 SvgWriter* svg) {
  const double span = std::max(heat.max - heat.min, 1e-12);
  // 128 colour levels: invisible banding, long runs to merge.
  auto colour = [&](double v) {
    return Hex(
        internal::Viridis(std::round(127 * (v - heat.min) / span) / 127));
  };
  svg->Open("g",
            {{"shape-rendering", "crispEdges"}, {"clip-path", "url(#plot)"}});
  if (!heat.regular) {
    // Scattered locations: discs of half the nearest-neighbour distance.
    svg->Close();
    svg->Open("g", {{"clip-path", "url(#plot)"}});
    for (size_t i = 0; i < heat.values.size(); ++i) {
      if (!std::isfinite(heat.values[i])) continue;
      svg->Element("circle", {{"cx", SvgNumber(frame.X(heat.points[i].x()))},
                              {"cy", SvgNumber(frame.Y(heat.points[i].y()))},
                              {"r", SvgNumber(heat.radius * frame.scale)},
                              {"fill", colour(heat.values[i])}});
    }
    svg->Close();
    return;
  }
  if (heat.nx < 2 || heat.ny < 2) {  // a row or column: one cell per point
    for (size_t i = 0; i < heat.values.size(); ++i) {
      if (!std::isfinite(heat.values[i])) continue;
      const double r = 0.5 * heat.spacing;
      const Vec2 p(heat.x0 + (i % heat.nx) * heat.spacing,
                   heat.y0 + (i / heat.nx) * heat.spacing);
      svg->Element("rect", {{"x", SvgNumber(frame.X(p.x() - r))},
                            {"y", SvgNumber(frame.Y(p.y() + r))},
                            {"width", SvgNumber(2 * r * frame.scale + 0.5)},
                            {"height", SvgNumber(2 * r * frame.scale + 0.5)},
                            {"fill", colour(heat.values[i])}});
    }
    svg->Close();
    return;
  }
  // Bilinear interpolation on sub-cells of about 10 px; equal neighbours in
  // a row are merged into one rectangle.
  const int sub = std::clamp(
      static_cast<int>(std::ceil(heat.spacing * frame.scale / 10.0)), 1, 8);
  const int cols = (heat.nx - 1) * sub, rows = (heat.ny - 1) * sub;
  const double cell = heat.spacing / sub;
  auto value = [&](double u, double v) {  // u, v in grid units
    const int i = std::min(static_cast<int>(u), heat.nx - 2);
    const int j = std::min(static_cast<int>(v), heat.ny - 2);
    const double s = u - i, t = v - j;
    return (1 - s) * (1 - t) * heat.At(i, j) + s * (1 - t) * heat.At(i + 1, j) +
           (1 - s) * t * heat.At(i, j + 1) + s * t * heat.At(i + 1, j + 1);
  };
  for (int r = 0; r < rows; ++r) {
    const double v = (r + 0.5) / sub;
    int start = 0;
    std::string run = colour(value(0.5 / sub, v));
    for (int c = 1; c <= cols; ++c) {
      const std::string next =
          c < cols ? colour(value((c + 0.5) / sub, v)) : std::string();
      if (next == run) continue;
      const double x = heat.x0 + start * cell, y = heat.y0 + (r + 1) * cell;
      svg->Element(
          "rect", {{"x", SvgNumber(frame.X(x))},
                   {"y", SvgNumber(frame.Y(y))},
                   {"width", SvgNumber((c - start) * cell * frame.scale + 0.5)},
                   {"height", SvgNumber(cell * frame.scale + 0.5)},
                   {"fill", run}});
      start = c;
      run = next;
    }
  }
  svg->Close();
}

void DrawColourBar(const internal::HeatField& heat, const Frame& frame,
                   SvgWriter* svg) {
  const double x = frame.left + frame.width() + kBarGap;
  const double top = frame.top, height = frame.height();
  const int steps = 64;
  svg->Open("g", {{"shape-rendering", "crispEdges"}});
  for (int i = 0; i < steps; ++i) {
    svg->Element("rect",
                 {{"x", SvgNumber(x)},
                  {"y", SvgNumber(top + height * (steps - 1 - i) / steps)},
                  {"width", SvgNumber(kBarWidth)},
                  {"height", SvgNumber(height / steps + 0.5)},
                  {"fill", Hex(internal::Viridis((i + 0.5) / steps))}});
  }
  svg->Close();
  svg->Element("rect", {{"x", SvgNumber(x)},
                        {"y", SvgNumber(top)},
                        {"width", SvgNumber(kBarWidth)},
                        {"height", SvgNumber(height)},
                        {"fill", "none"},
                        {"stroke", kInk}});
  const double span = heat.max - heat.min;
  const internal::Ticks ticks = internal::NiceTicks(heat.min, heat.max, 5);
  for (double v : ticks.values) {
    const double y = span > 0 ? top + height * (1 - (v - heat.min) / span)
                              : top + height / 2;
    svg->Element("line", {{"x1", SvgNumber(x + kBarWidth)},
                          {"x2", SvgNumber(x + kBarWidth + 4)},
                          {"y1", SvgNumber(y)},
                          {"y2", SvgNumber(y)},
                          {"stroke", kInk}});
    svg->Element("text",
                 {{"x", SvgNumber(x + kBarWidth + 7)},
                  {"y", SvgNumber(y + 4)},
                  {"font-size", "11"}},
                 internal::TickLabel(v, ticks.step));
  }
  const double lx = x + kBarWidth + kBarLabels - 14, ly = top + height / 2;
  svg->Element("text",
               {{"transform", SvgJoin({"translate(", SvgNumber(lx), ",",
                                       SvgNumber(ly), ") rotate(-90)"})},
                {"text-anchor", "middle"},
                {"font-size", "12"}},
               heat.averaged_over_z ? "final information Y_T (mean over z)"
                                    : "final information Y_T");
}

void DrawAxes(const Frame& frame, SvgWriter* svg) {
  svg->Element("rect", {{"x", SvgNumber(frame.left)},
                        {"y", SvgNumber(frame.top)},
                        {"width", SvgNumber(frame.width())},
                        {"height", SvgNumber(frame.height())},
                        {"fill", "none"},
                        {"stroke", kInk}});
  const double bottom = frame.top + frame.height();
  const auto xt = internal::NiceTicks(frame.low.x(), frame.high.x(),
                                      std::max(2, int(frame.width() / 70)));
  for (double v : xt.values) {
    const double x = frame.X(v);
    svg->Element("line", {{"x1", SvgNumber(x)},
                          {"x2", SvgNumber(x)},
                          {"y1", SvgNumber(bottom)},
                          {"y2", SvgNumber(bottom + 5)},
                          {"stroke", kInk}});
    svg->Element("text",
                 {{"x", SvgNumber(x)},
                  {"y", SvgNumber(bottom + 18)},
                  {"text-anchor", "middle"},
                  {"font-size", "11"}},
                 internal::TickLabel(v, xt.step));
  }
  const auto yt = internal::NiceTicks(frame.low.y(), frame.high.y(),
                                      std::max(2, int(frame.height() / 70)));
  for (double v : yt.values) {
    const double y = frame.Y(v);
    svg->Element("line", {{"x1", SvgNumber(frame.left - 5)},
                          {"x2", SvgNumber(frame.left)},
                          {"y1", SvgNumber(y)},
                          {"y2", SvgNumber(y)},
                          {"stroke", kInk}});
    svg->Element("text",
                 {{"x", SvgNumber(frame.left - 8)},
                  {"y", SvgNumber(y + 4)},
                  {"text-anchor", "end"},
                  {"font-size", "11"}},
                 internal::TickLabel(v, yt.step));
  }
  svg->Element("text",
               {{"x", SvgNumber(frame.left + frame.width() / 2)},
                {"y", SvgNumber(bottom + 38)},
                {"text-anchor", "middle"},
                {"font-size", "13"}},
               "x [m]");
  svg->Element(
      "text",
      {{"transform",
        SvgJoin({"translate(", SvgNumber(frame.left - 44), ",",
                 SvgNumber(frame.top + frame.height() / 2), ") rotate(-90)"})},
       {"text-anchor", "middle"},
       {"font-size", "13"}},
      "y [m]");
}

// A label to place once every mark is drawn: `text` near the pixel (x, y),
// at least `offset` away; `centred` labels (zones) prefer the point itself.
struct LabelRequest {
  double x, y, offset;
  std::string text;
  bool centred = false;
};

// Text with a light halo so that it reads over the heat map.
void Label(SvgWriter* svg, const internal::LabelPlacement& at,
           const std::string& text) {
  svg->Element("text",
               {{"class", "label"},
                {"x", SvgNumber(at.x)},
                {"y", SvgNumber(at.y)},
                {"font-size", "11"},
                {"text-anchor", at.anchor},
                {"fill", kInk},
                {"stroke", "#ffffff"},
                {"stroke-width", "3"},
                {"stroke-opacity", "0.85"},
                {"paint-order", "stroke"}},
               text);
}

// The plot in pixels, with every path segment and marker as an obstacle.
internal::LabelLayout LayoutFor(const Scene& scene, const Trajectory& q,
                                const Frame& frame) {
  internal::LabelLayout layout({frame.left, frame.top,
                                frame.left + frame.width(),
                                frame.top + frame.height()});
  auto pixel = [&](const double* p) {
    return Vec2(frame.X(p[0]), frame.Y(p[1]));
  };
  auto marker = [&](const Vec2& p, double r) {
    layout.AddObstacle({p.x() - r, p.y() - r, p.x() + r, p.y() + r});
  };
  for (int a = 0; a < q.num_agents(); ++a) {
    for (int j = 1; j <= q.horizon(); ++j) {
      layout.AddSegment(pixel(q.at(a, j - 1)), pixel(q.at(a, j)));
    }
    marker(pixel(q.at(a, 0)), 7);
    marker(pixel(q.at(a, q.horizon())), 6.5);
  }
  for (const WaypointConstraint* w : scene.waypoints) {
    marker({frame.X(w->point()[0]), frame.Y(w->point()[1])}, 4);
  }
  return layout;
}

// Places the labels in order (each avoiding the ones before) and draws them
// above everything else.
void DrawLabels(const std::vector<LabelRequest>& requests,
                internal::LabelLayout* layout, SvgWriter* svg) {
  svg->Open("g", {{"id", "labels"}});
  for (const LabelRequest& r : requests) {
    Label(svg,
          layout->Place(r.x, r.y, r.offset, internal::LabelWidth(r.text),
                        r.centred),
          r.text);
  }
  svg->Close();
}

double PolygonArea(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::abs(twice);
}

// Zones whose x-y outline covers the whole plot (in 3-D, a floor or a
// ceiling: a zone that bounds z only) are not drawn, since hatching the
// whole plot hides everything; the legend names them.  Returns their names.
std::vector<std::string> DrawZones(const Scene& scene, const Frame& frame,
                                   std::vector<LabelRequest>* labels,
                                   SvgWriter* svg) {
  std::vector<std::string> everywhere;
  const double plot_area =
      (frame.high.x() - frame.low.x()) * (frame.high.y() - frame.low.y());
  for (const ZoneConstraint* zone : scene.zones) {
    const auto outline =
        internal::ZoneOutline(zone->zone(), frame.low, frame.high);
    if (outline.empty()) continue;
    if (PolygonArea(outline) >= (1 - 1e-9) * plot_area) {
      everywhere.push_back(zone->name());
      continue;
    }
    const std::string points = frame.Points(outline);
    const bool guarded = scene.IsProtected(zone->name());
    svg->Element("polygon", {{"points", points},
                             {"class", guarded ? "protected-zone" : "zone"},
                             {"fill", guarded ? kProtectedFill : kZoneFill},
                             {"fill-opacity", guarded ? "0.6" : "0.8"}});
    svg->Element("polygon", {{"points", points},
                             {"fill", "url(#hatch)"},
                             {"stroke", guarded ? kProtectedInk : kInk},
                             {"stroke-width", guarded ? "2.5" : "1.5"}});
    Vec2 centre = Vec2::Zero();
    for (const Vec2& p : outline) centre += p;
    centre /= static_cast<double>(outline.size());
    labels->push_back({frame.X(centre.x()), frame.Y(centre.y()), 8,
                       guarded ? zone->name() + " (protected)" : zone->name(),
                       true});
  }
  return everywhere;
}

void DrawBounds(const Scene& scene, const Frame& frame, SvgWriter* svg) {
  if (!scene.bounds) return;
  const Vec2 lo = scene.bounds->min().head<2>(),
             hi = scene.bounds->max().head<2>();
  svg->Element("rect", {{"x", SvgNumber(frame.X(lo.x()))},
                        {"y", SvgNumber(frame.Y(hi.y()))},
                        {"width", SvgNumber((hi.x() - lo.x()) * frame.scale)},
                        {"height", SvgNumber((hi.y() - lo.y()) * frame.scale)},
                        {"fill", "none"},
                        {"stroke", kInk},
                        {"stroke-width", "1.2"},
                        {"stroke-dasharray", "6 4"}});
}

void DrawWaypoints(const Problem& problem, const Scene& scene,
                   const Frame& frame, std::vector<LabelRequest>* labels,
                   SvgWriter* svg) {
  for (const WaypointConstraint* w : scene.waypoints) {
    const double x = frame.X(w->point()[0]), y = frame.Y(w->point()[1]);
    const double r = std::max(w->radius() * frame.scale, 4.0);
    svg->Element("circle", {{"cx", SvgNumber(x)},
                            {"cy", SvgNumber(y)},
                            {"r", SvgNumber(r)},
                            {"fill", "#ffffff"},
                            {"fill-opacity", "0.35"},
                            {"stroke", kInk},
                            {"stroke-width", "1.5"},
                            {"stroke-dasharray", "3 2"}});
    svg->Element(
        "path", {{"d", SvgJoin({"M", SvgNumber(x - 3), ",", SvgNumber(y), "h6M",
                                SvgNumber(x), ",", SvgNumber(y - 3), "v6"})},
                 {"stroke", kInk},
                 {"stroke-width", "1.2"}});
    labels->push_back(
        {x, y, r + 3, w->name() + AgentLabel(problem, w->agents())});
  }
}

// Meetings are marked at the step of closest approach within the window;
// labels go where they overprint neither markers nor other labels.
void DrawMeetings(const Scene& scene, const Trajectory& q, const Frame& frame,
                  double dt, std::vector<LabelRequest>* labels,
                  internal::LabelLayout* layout, SvgWriter* svg) {
  for (const MeetingConstraint* m : scene.meetings) {
    const StepWindow window = m->window();
    int best = window.first;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int j = window.first; j <= window.last; ++j) {
      const double d =
          (q.position(m->agent_a(), j) - q.position(m->agent_b(), j)).norm();
      if (d < best_distance) best_distance = d, best = j;
    }
    const Vec2 a = XY(q.at(m->agent_a(), best)),
               b = XY(q.at(m->agent_b(), best));
    const Vec2 mid = 0.5 * (a + b);
    const double x = frame.X(mid.x()), y = frame.Y(mid.y());
    svg->Element("line", {{"x1", SvgNumber(frame.X(a.x()))},
                          {"y1", SvgNumber(frame.Y(a.y()))},
                          {"x2", SvgNumber(frame.X(b.x()))},
                          {"y2", SvgNumber(frame.Y(b.y()))},
                          {"stroke", kInk},
                          {"stroke-width", "1.5"}});
    svg->Element("path",
                 {{"d", SvgJoin({"M", SvgNumber(x), ",", SvgNumber(y - 7),
                                 "l7,7l-7,7l-7,-7z"})},
                  {"fill", "#ffffff"},
                  {"stroke", kInk},
                  {"stroke-width", "1.5"}});
    layout->AddObstacle({x - 7, y - 7, x + 7, y + 7});  // the diamond
    labels->push_back(
        {x, y, 10,
         SvgJoin({m->name(), " @ t=", Format("%g", best * dt), " s (",
                  Format("%.2g", best_distance), " m)"})});
  }
}

// The reach set of one breaching gap (each gap once, however many zones it
// reaches), in the agent's colour, with its observed positions marked.
void DrawReachSet(const Problem& problem, const Trajectory& q,
                  const AuditBreach& b, const Frame& frame, SvgWriter* svg) {
  const double v = problem.max_step(b.agent);
  const int T = problem.horizon();
  internal::Ellipse2 e;
  std::vector<int> seen;
  if (b.step_from >= 0 && b.step_to >= 0) {
    e = internal::ReachEllipse(q.position(b.agent, b.step_from),
                               q.position(b.agent, b.step_to),
                               v * (b.step_to - b.step_from));
    seen = {b.step_from, b.step_to};
  } else {
    const int at = b.step_from >= 0 ? b.step_from : b.step_to;
    const Eigen::VectorXd p = q.position(b.agent, at);
    e = internal::ReachEllipse(p, p,
                               2.0 * v * (b.step_from >= 0 ? T - at : at));
    seen = {at};
  }
  const std::string colour = Hex(internal::AgentColor(b.agent));
  const double cx = frame.X(e.centre.x()), cy = frame.Y(e.centre.y());
  const double degrees =
      -e.angle * 180.0 / std::numbers::pi;  // y points down in SVG
  svg->Element(
      "ellipse",
      {{"class", b.step_from >= 0 && b.step_to >= 0 ? "reach-set"
                                                    : "reach-set open-gap"},
       {"cx", SvgNumber(cx)},
       {"cy", SvgNumber(cy)},
       {"rx", SvgNumber(e.rx * frame.scale)},
       {"ry", SvgNumber(e.ry * frame.scale)},
       {"transform", SvgJoin({"rotate(", SvgNumber(degrees), " ", SvgNumber(cx),
                              " ", SvgNumber(cy), ")"})},
       {"fill", colour},
       {"fill-opacity", "0.12"},
       {"stroke", colour},
       {"stroke-width", "1.5"},
       {"stroke-dasharray", "5 3"}});
  for (int step : seen) {
    svg->Element("circle", {{"class", "observed"},
                            {"cx", SvgNumber(frame.X(q.at(b.agent, step)[0]))},
                            {"cy", SvgNumber(frame.Y(q.at(b.agent, step)[1]))},
                            {"r", "4"},
                            {"fill", "#ffffff"},
                            {"stroke", colour},
                            {"stroke-width", "2"}});
  }
}

void DrawReachSets(const Problem& problem, const Trajectory& q,
                   const Scene& scene, const Frame& frame, SvgWriter* svg) {
  if (scene.audit == nullptr || scene.audit->breaches.empty()) return;
  svg->Open("g", {{"id", "reach-sets"}, {"clip-path", "url(#plot)"}});
  std::vector<std::tuple<int, int, int>> drawn;
  for (const AuditBreach& b : scene.audit->breaches) {
    const std::tuple<int, int, int> gap{b.agent, b.step_from, b.step_to};
    if (std::find(drawn.begin(), drawn.end(), gap) != drawn.end()) continue;
    drawn.push_back(gap);
    DrawReachSet(problem, q, b, frame, svg);
  }
  svg->Close();
}

void DrawAgents(const Problem& problem, const Trajectory& q, const Frame& frame,
                std::vector<LabelRequest>* labels, SvgWriter* svg) {
  for (int a = 0; a < q.num_agents(); ++a) {
    const Rgb colour = internal::AgentColor(a);
    const std::string fill = Hex(colour);
    const char* halo = Halo(colour);
    std::vector<Vec2> path;
    for (int j = 0; j <= q.horizon(); ++j) path.push_back(XY(q.at(a, j)));
    const std::string points = frame.Points(path);
    svg->Open("g", {{"id", "agent-" + std::to_string(a)}});
    svg->Element("polyline", {{"points", points},
                              {"fill", "none"},
                              {"stroke", halo},
                              {"stroke-width", "4"},
                              {"stroke-opacity", "0.7"},
                              {"stroke-linejoin", "round"}});
    svg->Element("polyline", {{"points", points},
                              {"fill", "none"},
                              {"stroke", fill},
                              {"stroke-width", "2"},
                              {"stroke-linejoin", "round"}});
    for (int j = 1; j < q.horizon(); ++j) {
      svg->Element("circle", {{"cx", SvgNumber(frame.X(path[j].x()))},
                              {"cy", SvgNumber(frame.Y(path[j].y()))},
                              {"r", "1.8"},
                              {"fill", fill},
                              {"stroke", halo},
                              {"stroke-width", "0.6"}});
    }
    const Vec2& s = path.front();
    svg->Element("circle", {{"cx", SvgNumber(frame.X(s.x()))},
                            {"cy", SvgNumber(frame.Y(s.y()))},
                            {"r", "6"},
                            {"fill", fill},
                            {"stroke", kInk},
                            {"stroke-width", "1.5"}});
    const Vec2& g = path.back();
    const bool fixed = problem.agent(a).goal.has_value();
    svg->Element("rect", {{"x", SvgNumber(frame.X(g.x()) - 5.5)},
                          {"y", SvgNumber(frame.Y(g.y()) - 5.5)},
                          {"width", "11"},
                          {"height", "11"},
                          {"fill", fixed ? fill : "none"},
                          {"stroke", kInk},
                          {"stroke-width", fixed ? "1.5" : "2.5"}});
    labels->push_back(
        {frame.X(s.x()), frame.Y(s.y()), 9, problem.agent(a).name});
    svg->Close();
  }
}

void DrawAnimation(const Trajectory& q, const Frame& frame,
                   const RenderOptions& options, SvgWriter* svg) {
  const std::string duration = SvgJoin(
      {SvgNumber(std::max(options.seconds_per_step, 0.01) * q.horizon()), "s"});
  for (int a = 0; a < q.num_agents(); ++a) {
    std::string xs, ys;
    for (int j = 0; j <= q.horizon(); ++j) {
      if (j > 0) xs += ';', ys += ';';
      xs += SvgNumber(frame.X(q.at(a, j)[0]));
      ys += SvgNumber(frame.Y(q.at(a, j)[1]));
    }
    svg->Open("circle", {{"r", "7"},
                         {"fill", Hex(internal::AgentColor(a))},
                         {"stroke", kInk},
                         {"stroke-width", "2"},
                         {"cx", SvgNumber(frame.X(q.at(a, 0)[0]))},
                         {"cy", SvgNumber(frame.Y(q.at(a, 0)[1]))}});
    // Equal time per step: values are spaced uniformly over the duration.
    for (const auto& [attribute, values] :
         {std::pair{"cx", xs}, std::pair{"cy", ys}}) {
      svg->Element("animate", {{"attributeName", attribute},
                               {"values", values},
                               {"dur", duration},
                               {"repeatCount", "indefinite"}});
    }
    svg->Close();
  }
}

double DrawLegendRow(SvgWriter* svg, double x, double y,
                     const std::string& text) {
  svg->Element(
      "text",
      {{"x", SvgNumber(x + 30)}, {"y", SvgNumber(y + 4)}, {"font-size", "12"}},
      text);
  return y + 20;
}

void DrawLegend(const Problem& problem, const Scene& scene,
                const std::vector<std::string>& everywhere, double x, double y,
                SvgWriter* svg) {
  svg->Element("text",
               {{"x", SvgNumber(x)},
                {"y", SvgNumber(y)},
                {"font-size", "12"},
                {"font-weight", "bold"}},
               "Legend");
  y += 20;
  for (int a = 0; a < problem.num_agents(); ++a) {
    const Rgb colour = internal::AgentColor(a);
    const char* halo = Halo(colour);
    const std::string d =
        SvgJoin({"M", SvgNumber(x), ",", SvgNumber(y), "h24"});
    svg->Element("path", {{"d", d}, {"stroke", halo}, {"stroke-width", "4"}});
    svg->Element("path",
                 {{"d", d}, {"stroke", Hex(colour)}, {"stroke-width", "2"}});
    y = DrawLegendRow(svg, x, y, problem.agent(a).name);
  }
  const char* grey = "#d0d0d0";
  svg->Element("circle", {{"cx", SvgNumber(x + 12)},
                          {"cy", SvgNumber(y)},
                          {"r", "6"},
                          {"fill", grey},
                          {"stroke", kInk},
                          {"stroke-width", "1.5"}});
  y = DrawLegendRow(svg, x, y, "start");
  if (scene.any_goal) {
    svg->Element("rect", {{"x", SvgNumber(x + 6.5)},
                          {"y", SvgNumber(y - 5.5)},
                          {"width", "11"},
                          {"height", "11"},
                          {"fill", grey},
                          {"stroke", kInk},
                          {"stroke-width", "1.5"}});
    y = DrawLegendRow(svg, x, y, "goal");
  }
  if (scene.any_free_end) {
    svg->Element("rect", {{"x", SvgNumber(x + 6.5)},
                          {"y", SvgNumber(y - 5.5)},
                          {"width", "11"},
                          {"height", "11"},
                          {"fill", "none"},
                          {"stroke", kInk},
                          {"stroke-width", "2.5"}});
    y = DrawLegendRow(svg, x, y, "free end");
  }
  if (scene.any_forbidden_only) {
    for (const char* fill : {kZoneFill, "url(#hatch)"}) {
      svg->Element("rect", {{"x", SvgNumber(x)},
                            {"y", SvgNumber(y - 7)},
                            {"width", "24"},
                            {"height", "14"},
                            {"fill", fill},
                            {"stroke", kInk}});
    }
    y = DrawLegendRow(svg, x, y, "forbidden zone");
  }
  if (scene.any_protected) {
    svg->Element("rect", {{"x", SvgNumber(x)},
                          {"y", SvgNumber(y - 7)},
                          {"width", "24"},
                          {"height", "14"},
                          {"fill", kProtectedFill},
                          {"fill-opacity", "0.6"},
                          {"stroke", kProtectedInk},
                          {"stroke-width", "2"}});
    y = DrawLegendRow(svg, x, y, "protected zone");
  }
  if (scene.audit != nullptr && !scene.audit->breaches.empty()) {
    svg->Element("ellipse", {{"cx", SvgNumber(x + 12)},
                             {"cy", SvgNumber(y)},
                             {"rx", "12"},
                             {"ry", "6"},
                             {"fill", kInk},
                             {"fill-opacity", "0.12"},
                             {"stroke", kInk},
                             {"stroke-dasharray", "5 3"}});
    y = DrawLegendRow(svg, x, y, "reach set (unseen)");
  }
  if (!scene.waypoints.empty()) {
    svg->Element("circle", {{"cx", SvgNumber(x + 12)},
                            {"cy", SvgNumber(y)},
                            {"r", "7"},
                            {"fill", "none"},
                            {"stroke", kInk},
                            {"stroke-width", "1.5"},
                            {"stroke-dasharray", "3 2"}});
    y = DrawLegendRow(svg, x, y, "waypoint (radius)");
  }
  if (!scene.meetings.empty()) {
    svg->Element("path",
                 {{"d", SvgJoin({"M", SvgNumber(x + 12), ",", SvgNumber(y - 7),
                                 "l7,7l-7,7l-7,-7z"})},
                  {"fill", "#ffffff"},
                  {"stroke", kInk},
                  {"stroke-width", "1.5"}});
    y = DrawLegendRow(svg, x, y, "meeting (closest)");
  }
  if (scene.bounds) {
    svg->Element("rect", {{"x", SvgNumber(x)},
                          {"y", SvgNumber(y - 7)},
                          {"width", "24"},
                          {"height", "14"},
                          {"fill", "none"},
                          {"stroke", kInk},
                          {"stroke-dasharray", "6 4"}});
    y = DrawLegendRow(svg, x, y, "keep-in bounds");
  }
  for (const std::string& zone : everywhere) {
    svg->Element("text",
                 {{"class", "zone-everywhere"},
                  {"x", SvgNumber(x)},
                  {"y", SvgNumber(y + 4)},
                  {"font-size", "11"}},
                 zone + " (over all x-y)");
    y += 16;
  }
}

void Definitions(const Frame& frame, SvgWriter* svg) {
  svg->Open("defs");
  svg->Open("clipPath", {{"id", "plot"}});
  svg->Element("rect", {{"x", SvgNumber(frame.left)},
                        {"y", SvgNumber(frame.top)},
                        {"width", SvgNumber(frame.width())},
                        {"height", SvgNumber(frame.height())}});
  svg->Close();
  svg->Open("pattern", {{"id", "hatch"},
                        {"width", "8"},
                        {"height", "8"},
                        {"patternUnits", "userSpaceOnUse"},
                        {"patternTransform", "rotate(45)"}});
  svg->Element("line", {{"x1", "0"},
                        {"y1", "0"},
                        {"x2", "0"},
                        {"y2", "8"},
                        {"stroke", "#404040"},
                        {"stroke-width", "2"}});
  svg->Close();
  svg->Close();
}

}  // namespace

std::string RenderSvg(const Problem& problem, const Trajectory& q,
                      const RenderOptions& options) {
  const Scene scene = Gather(problem, q, options);
  Frame frame;
  std::tie(frame.low, frame.high) = Extent(scene, q);
  const Vec2 span = frame.high - frame.low;
  frame.scale = std::max(options.plot_size, 100) / std::max(span.x(), span.y());
  frame.left = kLeft;
  std::string title = options.title;
  if (problem.dimension() == 3) {
    title +=
        std::string(title.empty() ? "" : " ") + "(3-D, projected onto x-y)";
  }
  frame.top = title.empty() ? 20 : 48;
  const double legend_rows =
      problem.num_agents() + 9 + static_cast<double>(scene.zones.size());
  const double bar = scene.heat ? kBarGap + kBarWidth + kBarLabels : 0;
  const double legend_x = frame.left + frame.width() + bar + 24;
  const double width = legend_x + kLegendWidth + kRight;
  const double height =
      frame.top + std::max(frame.height(), 20 * legend_rows + 10) + kBottom;

  SvgWriter svg(width, height);
  svg.Comment(SvgJoin({"vigil plan figure: x right, y up, 1 m = ",
                       Format("%.6g", frame.scale), " px"}));
  Definitions(frame, &svg);
  svg.Element("rect",
              {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
  if (!title.empty()) {
    svg.Element("text",
                {{"x", SvgNumber(frame.left)},
                 {"y", "30"},
                 {"font-size", "16"},
                 {"font-weight", "bold"}},
                title);
  }
  if (scene.heat) {
    DrawHeatMap(*scene.heat, frame, &svg);
    DrawColourBar(*scene.heat, frame, &svg);
  }
  DrawBounds(scene, frame, &svg);
  internal::LabelLayout layout = LayoutFor(scene, q, frame);
  std::vector<LabelRequest> labels, zone_labels;
  const std::vector<std::string> everywhere =
      DrawZones(scene, frame, &zone_labels, &svg);
  DrawWaypoints(problem, scene, frame, &labels, &svg);
  DrawReachSets(problem, q, scene, frame, &svg);
  DrawAgents(problem, q, frame, &labels, &svg);  // inside the extent
  DrawMeetings(scene, q, frame, options.dt, &labels, &layout, &svg);
  // Zone names last: they may sit over their own zone's paths.
  labels.insert(labels.end(), zone_labels.begin(), zone_labels.end());
  DrawLabels(labels, &layout, &svg);
  if (options.animate) DrawAnimation(q, frame, options, &svg);
  DrawAxes(frame, &svg);
  DrawLegend(problem, scene, everywhere, legend_x, frame.top + 12, &svg);
  return svg.Finish();
}

}  // namespace vigil
