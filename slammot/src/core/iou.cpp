#include "slammot/core/iou.hpp"

#include <algorithm>
#include <vector>

namespace slammot {
namespace {

using Pt = Eigen::Vector2d;

double cross(const Pt& o, const Pt& a, const Pt& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double polygonArea(const std::vector<Pt>& poly) {
  double area2 = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Pt& p = poly[i];
    const Pt& q = poly[(i + 1) % poly.size()];
    area2 += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(area2);
}

// Sutherland-Hodgman: clip `subject` by every edge of the convex, counter-clockwise `clip`.
std::vector<Pt> clipConvex(std::vector<Pt> subject, const std::vector<Pt>& clip) {
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Pt& a = clip[e];
    const Pt& b = clip[(e + 1) % clip.size()];
    std::vector<Pt> out;
    out.reserve(subject.size() + 2);
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const Pt& p = subject[i];
      const Pt& q = subject[(i + 1) % subject.size()];
      const double dp = cross(a, b, p);
      const double dq = cross(a, b, q);
      if (dp >= 0.0) out.push_back(p);
      if ((dp >= 0.0) != (dq >= 0.0)) {
        const double t = dp / (dp - dq);
        out.push_back(p + t * (q - p));
      }
    }
    subject = std::move(out);
  }
  return subject;
}

std::vector<Pt> toPolygon(const Box3& box) {
  const auto c = box.cornersBev();
  return {c.col(0), c.col(1), c.col(2), c.col(3)};
}

double zOverlap(const Box3& a, const Box3& b) {
  const double lo = std::max(a.center_m.z() - 0.5 * a.height_m, b.center_m.z() - 0.5 * b.height_m);
  const double hi = std::min(a.center_m.z() + 0.5 * a.height_m, b.center_m.z() + 0.5 * b.height_m);
  return std::max(0.0, hi - lo);
}

}  // namespace

double intersectionAreaBev(const Box3& a, const Box3& b) {
  // Cheap reject on circumscribed circles before the polygon clip.
  const double ra = 0.5 * std::hypot(a.length_m, a.width_m);
  const double rb = 0.5 * std::hypot(b.length_m, b.width_m);
  if ((a.center_m.head<2>() - b.center_m.head<2>()).norm() > ra + rb) return 0.0;
  const auto inter = clipConvex(toPolygon(a), toPolygon(b));
  return inter.size() < 3 ? 0.0 : polygonArea(inter);
}

double iouBev(const Box3& a, const Box3& b) {
  const double inter = intersectionAreaBev(a, b);
  const double uni = a.length_m * a.width_m + b.length_m * b.width_m - inter;
  return uni > 0.0 ? std::clamp(inter / uni, 0.0, 1.0) : 0.0;
}

double iou3d(const Box3& a, const Box3& b) {
  const double dz = zOverlap(a, b);
  if (dz <= 0.0) return 0.0;
  const double inter = intersectionAreaBev(a, b) * dz;
  const double uni =
      a.length_m * a.width_m * a.height_m + b.length_m * b.width_m * b.height_m - inter;
  return uni > 0.0 ? std::clamp(inter / uni, 0.0, 1.0) : 0.0;
}

}  // namespace slammot
