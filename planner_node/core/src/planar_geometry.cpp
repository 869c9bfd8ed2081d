#include "ontological_planner/planar_geometry.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ontological_planner::core
{
void project(const PlanarBox& b, double ux, double uy, double& lo, double& hi)
{
  const double centre = b.cx * ux + b.cy * uy;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double radius = b.hx * std::abs(c * ux + s * uy) + b.hy * std::abs(-s * ux + c * uy);
  lo = centre - radius;
  hi = centre + radius;
}

namespace
{
constexpr double kTolerance = 1e-9;

bool overlapOnAxis(const PlanarBox& a, const PlanarBox& b, double angle)
{
  const double ux = std::cos(angle), uy = std::sin(angle);
  double a_lo, a_hi, b_lo, b_hi;
  project(a, ux, uy, a_lo, a_hi);
  project(b, ux, uy, b_lo, b_hi);
  return a_lo < b_hi - kTolerance && b_lo < a_hi - kTolerance;
}

void localPoint(const PlanarBox& b, double x, double y, double& lx, double& ly)
{
  const double dx = x - b.cx, dy = y - b.cy;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  lx = c * dx + s * dy;
  ly = -s * dx + c * dy;
}

double distanceToBox(const PlanarBox& box, double x, double y)
{
  double lx, ly;
  localPoint(box, x, y, lx, ly);
  const double qx = std::clamp(lx, -box.hx, box.hx), qy = std::clamp(ly, -box.hy, box.hy);
  return std::hypot(lx - qx, ly - qy);
}
}  // namespace

std::array<double, 2> pointOf(const PlanarBox& box, double lx, double ly)
{
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  return {box.cx + c * lx - s * ly, box.cy + s * lx + c * ly};
}

std::array<double, 2> toLocal(const Pose2D& pose, double x, double y)
{
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double dx = x - pose.x, dy = y - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

PlanarBox toWorld(const Pose2D& pose, const PlanarBox& local)
{
  const auto [x, y] = pointOf({pose.x, pose.y, pose.yaw, 0.0, 0.0}, local.cx, local.cy);
  return {x, y, pose.yaw + local.yaw, local.hx, local.hy};
}

bool boxesOverlap(const PlanarBox& a, const PlanarBox& b)
{
  // boxes whose circumcircles are apart cannot overlap: most pairs end here, without a sine
  const double dx = a.cx - b.cx, dy = a.cy - b.cy;
  const double reach = std::sqrt(a.hx * a.hx + a.hy * a.hy) + std::sqrt(b.hx * b.hx + b.hy * b.hy);
  if (dx * dx + dy * dy >= reach * reach)
    return false;
  for (const double angle : {a.yaw, a.yaw + M_PI / 2, b.yaw, b.yaw + M_PI / 2})
    if (!overlapOnAxis(a, b, angle))
      return false;
  return true;
}

bool boxCircleOverlap(const PlanarBox& box, double cx, double cy, double r)
{
  const double dx = box.cx - cx, dy = box.cy - cy;
  const double reach = std::sqrt(box.hx * box.hx + box.hy * box.hy) + r;
  if (dx * dx + dy * dy >= reach * reach)
    return false;
  const double d = distanceToBox(box, cx, cy);
  return d * d < (r - kTolerance) * (r - kTolerance) && r > kTolerance;
}

bool pointInBox(double x, double y, const PlanarBox& box)
{
  double lx, ly;
  localPoint(box, x, y, lx, ly);
  return std::abs(lx) <= box.hx && std::abs(ly) <= box.hy;
}

bool segmentCrossesBox(double x0, double y0, double x1, double y1, const PlanarBox& box)
{
  double ax, ay, bx, by;
  localPoint(box, x0, y0, ax, ay);
  localPoint(box, x1, y1, bx, by);
  // clip the segment a + t (b - a), t in [0, 1], to the slabs of the box shrunk by the tolerance
  double enter = 0.0, leave = 1.0;
  for (const auto& [from, delta, half] : {std::tuple{ax, bx - ax, box.hx}, std::tuple{ay, by - ay, box.hy}})
  {
    const double h = half - kTolerance;
    if (std::abs(delta) < kTolerance)
    {
      if (std::abs(from) >= h)
        return false;
      continue;
    }
    double t0 = (-h - from) / delta, t1 = (h - from) / delta;
    if (t0 > t1)
      std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter >= leave)
      return false;
  }
  return true;
}

double circlePenetration(const PlanarBox& box, double cx, double cy, double r)
{
  return r - distanceToBox(box, cx, cy);
}

}  // namespace ontological_planner::core
