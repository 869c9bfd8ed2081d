#ifndef ONTOLOGICAL_PLANNER_SCENE_H
#define ONTOLOGICAL_PLANNER_SCENE_H

#include "ontological_planner/reasoner.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/** \brief A scene file, URDF or OWL reference that is missing or malformed; the message names file and element. */
class SceneError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** \brief Collision geometry of a body, from its URDF. */
struct Shape
{
  enum class Type
  {
    Box,
    Sphere,
    Cylinder
  };
  Type type{Type::Box};
  double size_x{0.0}, size_y{0.0}, size_z{0.0};  ///< box edge lengths (m)
  double radius{0.0}, length{0.0};               ///< sphere / cylinder (m)

  /** \brief Half extents of the axis-aligned bounding box in the body frame. */
  void halfExtents(double& hx, double& hy, double& hz) const;
};

/** \brief A body of the scene: name (the OWL individual), URDF model and initial planar pose. */
struct BodyModel
{
  std::string name;
  std::string urdf_file;
  Shape shape;
  double mass{0.0};
  bool anchored{false};  ///< the URDF fixes its link to the "world" link
  double x{0.0}, y{0.0}, yaw{0.0};

  /** \brief The planar bounding box of the body in its own frame. */
  PlanarBox footprint() const;
};

/** \brief Physics settings of a scene. */
struct PhysicsSettings
{
  double friction{0.5};           ///< floor friction coefficient mu (bodies slide against mu * m * g)
  double gravity{9.81};           ///< m/s^2
  double step{0.01};              ///< ODE integration step (s)
  double cfm{1e-5};               ///< ODE constraint force mixing
  double erp{0.2};                ///< ODE error reduction parameter
  double contact_friction{0.3};   ///< friction coefficient of body-body contacts
  int solver_iterations{20};      ///< ODE QuickStep iterations per step
  double robot_turn_torque{1e3};  ///< N m, largest torque that keeps the robot from turning
};

/** \brief A scene: bodies with URDF models and poses, goal, physics, and its OWL individuals file. */
struct Scene
{
  std::string name;
  std::string file;  ///< the scene.yaml it was read from
  std::string directory;
  std::string owl_file;
  double x_min{0.0}, x_max{0.0}, y_min{0.0}, y_max{0.0};
  PhysicsSettings physics;
  double goal_x{0.0}, goal_y{0.0};  ///< the robot's goal, or the target of goal_object
  /// the body the goal asks for resting within goal_object_radius of (goal_x, goal_y); empty: the robot's goal
  std::string goal_object;
  double goal_object_radius{0.0};
  std::vector<BodyModel> bodies;

  /** \brief The body called name; throws SceneError if there is none. */
  const BodyModel& body(const std::string& name) const;
  /** \brief World facts for the reasoner at the scene's initial poses. */
  WorldFacts initialWorldFacts() const;
};

/**
 * \brief Reads scenes/<name>/scene.yaml, its URDF files and checks them.
 * \throws SceneError naming the file, element and problem.
 */
Scene loadScene(const std::string& scene_yaml);

}  // namespace ontological_planner::core

#endif
