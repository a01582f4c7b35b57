#include "render/label_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vigil::internal {
namespace {

constexpr double kCell = 24;                 // grid cell, pixels
constexpr double kAscent = 9, kDescent = 3;  // of the 11 px font
constexpr int kRings = 6;                    // candidate distances
constexpr double kRingStep = 12;

PixelBox BoxOf(double x, double y, const char* anchor, double width) {
  const double x0 = anchor[0] == 's'   ? x
                    : anchor[0] == 'e' ? x - width
                                       : x - width / 2;
  return {x0, y - kAscent, x0 + width, y + kDescent};
}

// Liang-Barsky: does the segment a-b meet the box?
bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const PixelBox& box) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - box.x0, box.x1 - a.x(), a.y() - box.y0,
                       box.y1 - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double LabelWidth(const std::string& text) {
  return 6.5 * static_cast<double>(text.size());
}

LabelLayout::LabelLayout(const PixelBox& plot)
    : plot_(plot),
      columns_(std::max(
          1, static_cast<int>(std::ceil((plot.x1 - plot.x0) / kCell)))),
      rows_(std::max(1,
                     static_cast<int>(std::ceil((plot.y1 - plot.y0) / kCell)))),
      cells_(static_cast<size_t>(columns_) * rows_) {}

int LabelLayout::Column(double x) const {  // clamped before the cast
  return static_cast<int>(
      std::clamp(std::floor((x - plot_.x0) / kCell), 0.0, columns_ - 1.0));
}

int LabelLayout::Row(double y) const {
  return static_cast<int>(
      std::clamp(std::floor((y - plot_.y0) / kCell), 0.0, rows_ - 1.0));
}

std::vector<int>& LabelLayout::Cell(int column, int row) {
  return cells_[static_cast<size_t>(row) * columns_ + column];
}

void LabelLayout::AddSegment(const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) {
  if (!(a.allFinite() && b.allFinite())) return;
  const int index = static_cast<int>(from_.size());
  from_.push_back(a);
  to_.push_back(b);
  seen_.push_back(-1);
  const int c0 = Column(std::min(a.x(), b.x())),
            c1 = Column(std::max(a.x(), b.x()));
  const int r0 = Row(std::min(a.y(), b.y())), r1 = Row(std::max(a.y(), b.y()));
  for (int row = r0; row <= r1; ++row) {
    for (int column = c0; column <= c1; ++column) {
      Cell(column, row).push_back(index);
    }
  }
}

void LabelLayout::AddObstacle(const PixelBox& box) { boxes_.push_back(box); }

int LabelLayout::Overlaps(const PixelBox& box) const {
  int count = 0;
  for (const PixelBox& other : boxes_) count += box.Overlaps(other);
  ++query_;  // a segment in several cells counts once
  for (int row = Row(box.y0); row <= Row(box.y1); ++row) {
    for (int column = Column(box.x0); column <= Column(box.x1); ++column) {
      for (int s : cells_[static_cast<size_t>(row) * columns_ + column]) {
        if (seen_[s] == query_) continue;
        seen_[s] = query_;
        count += SegmentMeetsBox(from_[s], to_[s], box);
      }
    }
  }
  return count;
}

LabelPlacement LabelLayout::Place(double x, double y, double offset,
                                  double width, bool centred) {
  struct Candidate {
    double x, y;
    const char* anchor;
  };
  std::vector<Candidate> candidates;
  if (centred) candidates.push_back({x, y + 4, "middle"});
  for (int ring = 0; ring < kRings; ++ring) {
    const double d = offset + ring * kRingStep, e = d * std::sqrt(0.5);
    for (const Candidate& c :
         {Candidate{x + d, y + 4, "start"}, Candidate{x - d, y + 4, "end"},
          Candidate{x, y - d, "middle"},
          Candidate{x, y + d + kAscent, "middle"},
          Candidate{x + e, y - e, "start"}, Candidate{x - e, y - e, "end"},
          Candidate{x + e, y + e + kAscent, "start"},
          Candidate{x - e, y + e + kAscent, "end"}}) {
      candidates.push_back(c);
    }
  }
  LabelPlacement best;
  int best_overlaps = std::numeric_limits<int>::max();
  for (const Candidate& c : candidates) {
    const PixelBox box = BoxOf(c.x, c.y, c.anchor, width);
    if (box.x0 < plot_.x0 || box.x1 > plot_.x1 || box.y0 < plot_.y0 ||
        box.y1 > plot_.y1) {
      continue;
    }
    const int overlaps = Overlaps(box);
    if (overlaps < best_overlaps) {
      best_overlaps = overlaps;
      best = {c.x, c.y, c.anchor, box};
      if (overlaps == 0) break;
    }
  }
  if (best_overlaps == std::numeric_limits<int>::max()) {  // nothing fits
    const Candidate& c = candidates.front();
    best = {c.x, c.y, c.anchor, BoxOf(c.x, c.y, c.anchor, width)};
  }
  boxes_.push_back(best.box);
  return best;
}

}  // namespace vigil::internal
