#ifndef ONTOLOGICAL_PLANNER_PLANAR_GEOMETRY_H
#define ONTOLOGICAL_PLANNER_PLANAR_GEOMETRY_H

#include <array>

namespace ontological_planner::core
{
/** \brief A planar pose. */
struct Pose2D
{
  double x{0.0}, y{0.0}, yaw{0.0};
};

/** \brief An oriented planar box: centre, yaw and half extents along its own axes. */
struct PlanarBox
{
  double cx{0.0}, cy{0.0}, yaw{0.0}, hx{0.0}, hy{0.0};
};

/** \brief The world point of (lx, ly) given in the frame of box (its centre, turned by its yaw). */
std::array<double, 2> pointOf(const PlanarBox& box, double lx, double ly);

/** \brief The point (x, y) in the frame of a body at pose. */
std::array<double, 2> toLocal(const Pose2D& pose, double x, double y);

/** \brief Maps a box given in the frame of a body at pose to the world frame. */
PlanarBox toWorld(const Pose2D& pose, const PlanarBox& local);

/**
 * \brief True when the interiors of two oriented boxes intersect (separating axes).
 * Same tolerance (1e-9 m) as the reasoner's geometry module, so both agree on every situation.
 */
bool boxesOverlap(const PlanarBox& a, const PlanarBox& b);

/** \brief True when a box and the disc of radius r centred at (cx, cy) intersect. */
bool boxCircleOverlap(const PlanarBox& box, double cx, double cy, double r);

/** \brief The interval [lo, hi] the box covers along the unit vector (ux, uy). */
void project(const PlanarBox& box, double ux, double uy, double& lo, double& hi);
/** \brief True when (x, y) lies in the box (boundary included). */
bool pointInBox(double x, double y, const PlanarBox& box);

/** \brief True when the segment from (x0, y0) to (x1, y1) passes through the interior of the box. */
bool segmentCrossesBox(double x0, double y0, double x1, double y1, const PlanarBox& box);

/** \brief How far the box reaches into the disc: r minus the distance from the centre to the box (<= 0 when apart). */
double circlePenetration(const PlanarBox& box, double cx, double cy, double r);

}  // namespace ontological_planner::core

#endif
