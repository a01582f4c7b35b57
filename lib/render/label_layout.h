// Placement of figure labels where they cover neither paths, markers nor
// other labels.
#ifndef VIGIL_RENDER_LABEL_LAYOUT_H_
#define VIGIL_RENDER_LABEL_LAYOUT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace vigil::internal {

// An axis-aligned box in pixels (y down).
struct PixelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Overlaps(const PixelBox& other) const {
    return x0 < other.x1 && other.x0 < x1 && y0 < other.y1 && other.y0 < y1;
  }
};

// A placed label: text x, baseline y and SVG text-anchor.
struct LabelPlacement {
  double x = 0, y = 0;
  const char* anchor = "start";
  PixelBox box;
};

// Width of a label in the figures' 11 px font (an estimate: 6.5 px per
// character).
double LabelWidth(const std::string& text);

// Obstacles (path segments, marker boxes) first, then Place() labels one
// by one: each label takes the first candidate position around its anchor,
// nearest first, whose box stays inside the plot and overlaps no obstacle,
// no segment and no label placed before; when none is clear, the candidate
// with the fewest overlaps.  Segments are bucketed in a grid of cells so
// that a query reads only the segments near the box.
class LabelLayout {
 public:
  explicit LabelLayout(const PixelBox& plot);
  void AddSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void AddObstacle(const PixelBox& box);
  // A label of `width` pixels around the point (x, y), at least `offset`
  // pixels from it; `centred` tries the point itself first (zone names).
  LabelPlacement Place(double x, double y, double offset, double width,
                       bool centred = false);

 private:
  int Overlaps(const PixelBox& box) const;
  int Column(double x) const;  // grid cell of a pixel x, clamped
  int Row(double y) const;
  std::vector<int>& Cell(int column, int row);

  PixelBox plot_;
  int columns_, rows_;
  std::vector<std::vector<int>> cells_;  // segment indices per cell
  std::vector<Eigen::Vector2d> from_, to_;
  std::vector<PixelBox> boxes_;    // obstacles and placed labels
  mutable std::vector<int> seen_;  // per segment: last query that read it
  mutable int query_ = 0;
};

}  // namespace vigil::internal

#endif  // VIGIL_RENDER_LABEL_LAYOUT_H_
