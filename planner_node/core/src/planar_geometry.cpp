#include "ontological_planner/planar_geometry.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ontological_planner::core
{
namespace
{
constexpr double kTolerance = 1e-9;

/** A unit vector by its angle's cosine and sine. */
struct Direction
{
  double c, s;
};

Direction directionOf(double angle) { return {std::cos(angle), std::sin(angle)}; }

/** project(), with the cosine and sine of the box's yaw given. */
void projectTurned(const PlanarBox& b, const Direction& yaw, const Direction& u, double& lo, double& hi)
{
  const double centre = b.cx * u.c + b.cy * u.s;
  const double radius = b.hx * std::abs(yaw.c * u.c + yaw.s * u.s) + b.hy * std::abs(-yaw.s * u.c + yaw.c * u.s);
  lo = centre - radius;
  hi = centre + radius;
}

bool overlapOnAxis(const PlanarBox& a, const Direction& a_yaw, const PlanarBox& b, const Direction& b_yaw,
                   const Direction& axis)
{
  double a_lo, a_hi, b_lo, b_hi;
  projectTurned(a, a_yaw, axis, a_lo, a_hi);
  projectTurned(b, b_yaw, axis, b_lo, b_hi);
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

void project(const PlanarBox& b, double ux, double uy, double& lo, double& hi)
{
  projectTurned(b, directionOf(b.yaw), {ux, uy}, lo, hi);
}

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
  // the separating axes are the boxes' own: each cosine and sine is taken once
  const Direction a_yaw = directionOf(a.yaw), b_yaw = directionOf(b.yaw);
  return overlapOnAxis(a, a_yaw, b, b_yaw, a_yaw) && overlapOnAxis(a, a_yaw, b, b_yaw, directionOf(a.yaw + M_PI / 2)) &&
         overlapOnAxis(a, a_yaw, b, b_yaw, b_yaw) && overlapOnAxis(a, a_yaw, b, b_yaw, directionOf(b.yaw + M_PI / 2));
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
