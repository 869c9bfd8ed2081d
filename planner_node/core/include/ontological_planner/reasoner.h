#ifndef ONTOLOGICAL_PLANNER_REASONER_H
#define ONTOLOGICAL_PLANNER_REASONER_H

#include "ontological_planner/planar_geometry.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/** \brief An error reported by the reasoner: bad input, unknown object, broken OWL, lost connection. */
class ReasonerError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** \brief What the reasoner needs to know of one body at time t (from its URDF and the world state). */
struct BodyFacts
{
  std::string name;  ///< scene individual name, e.g. "car"
  double x{0.0}, y{0.0}, yaw{0.0};
  double half_x{0.0}, half_y{0.0}, half_z{0.0};  ///< bounding-box half extents in the body frame
  double mass{0.0};
  bool anchored{false};  ///< fixed to the world in its URDF
};

/** \brief The instantiated world facts sent to the reasoner. */
struct WorldFacts
{
  std::vector<BodyFacts> bodies;
  double goal_x{0.0}, goal_y{0.0};
  double friction{0.0};
  double gravity{9.81};
  /// the bounds the planner moves in (Scene bounds): the free floor where a held body may be put down
  bool has_bounds{false};
  double x_min{0.0}, y_min{0.0}, x_max{0.0}, y_max{0.0};
};

/** \brief One answer of object_classification/3. */
struct ObjectClass
{
  std::string object, object_type, manip_type;
};

/** \brief One answer of action_type/3. */
struct ObjectAction
{
  std::string object, element, action;
};

/** \brief The manipulation region of a pushable element, in the frame of its object. */
struct ManipulationRegion
{
  std::string object, element;
  PlanarBox local;
};

/** \brief One answer of place_region/3: where a held object may be put down, in the world. */
struct PlaceRegion
{
  std::string object;
  std::string kind;  ///< "target" (the task's target region) or "floor" (a free cell)
  PlanarBox box;
};

/** \brief One answer of valid_region/3. */
struct RegionValidity
{
  std::string object, element;
  bool valid{false};
};

/** \brief One answer of effective_class/3: the class an object has at the current world (after rule 5). */
struct EffectiveClass
{
  std::string object, effective_class, reason;
};

/** \brief One answer of goal_infeasible/2: an object on the goal that can never be moved off it, and why. */
struct GoalInfeasibility
{
  std::string object;
  std::string reason;       ///< the Prolog term, as text
  std::string explanation;  ///< in words
};

/** \brief One step of clearing_plan/2: push object from element along (dx, dy) by at least distance. */
struct ClearingStep
{
  std::string object, element;
  double dx{0.0}, dy{0.0}, distance{0.0};
  std::string purpose;      ///< in words: "to clear the goal", "to clear car_front of 'car'", ...
  bool target_is_goal{false};  ///< the step frees the goal; otherwise object must leave target
  PlanarBox target;         ///< world box the object must leave (when not the goal)
  double cost{0.0};         ///< approach + push, m
};

/** \brief Facts of the task: the robot, the goal region's radius, the robot's limits and gripper, what the goal asks. */
struct TaskKnowledge
{
  std::string robot;
  double goal_radius{0.0};
  double max_push_force{0.0};
  double max_speed{0.0};
  /// gripper/3: a robot without (one of maxPayload, maxGraspWidth, graspRegionDepth) cannot pick
  bool has_gripper{false};
  double max_payload{0.0};         ///< kg
  double max_grasp_width{0.0};     ///< m
  double grasp_region_depth{0.0};  ///< m
  std::string goal_object;  ///< goal_object/1: the object the goal asks for in the goal region; empty: the robot's goal
};

/**
 * \brief The knowledge-based reasoning engine as the planner sees it.
 *
 * The core's seam to the reasoner (header-only: whoever uses the core links no reasoner). Two
 * implementations run the same Prolog predicates: PrologReasoner in process (library op_reasoning), and
 * the planner node's ROS client of the reasoner node. Every call throws ReasonerError on failure.
 */
class Reasoner
{
public:
  virtual ~Reasoner() = default;

  /**
   * \brief Loads a scene's OWL individuals, replacing the previous scene; the world facts are cleared when it
   * is another scene than the one loaded, and kept (until the next updateWorld) when it is the same.
   */
  virtual void loadScene(const std::string& owl_file) = 0;
  /** \brief Replaces the instantiated world facts. */
  virtual void updateWorld(const WorldFacts& world) = 0;
  /** \brief All answers of object_classification(O, T, M). */
  virtual std::vector<ObjectClass> objectClassification() = 0;
  /** \brief All answers of action_type(O, E, A). */
  virtual std::vector<ObjectAction> actionTypes() = 0;
  /** \brief The manipulation regions of all pushable elements (object frame). */
  virtual std::vector<ManipulationRegion> manipulationRegions() = 0;
  /** \brief The grasp regions of all elements that admit pick (object frame; grasp_region/4). */
  virtual std::vector<ManipulationRegion> graspRegions() = 0;
  /** \brief The answers of place_region(object, K, B) at the current world, the target first. */
  virtual std::vector<PlaceRegion> placeRegionsOf(const std::string& object) = 0;
  /** \brief The objects occupying the goal region (empty when it is free). */
  virtual std::vector<std::string> goalOccupants() = 0;
  /** \brief All answers of valid_region(O, E, V). */
  virtual std::vector<RegionValidity> validRegions() = 0;
  /** \brief The answers of valid_region(object, E, V). */
  virtual std::vector<RegionValidity> validRegionsOf(const std::string& object) = 0;
  /** \brief The task's robot, goal radius and robot limits. */
  virtual TaskKnowledge taskKnowledge() = 0;
  /** \brief The answers of effective_class(object, C, R) at the current world. */
  virtual std::vector<EffectiveClass> effectiveClassOf(const std::string& object) = 0;
  /** \brief All answers of goal_infeasible(O, R) at the current world: empty unless the goal provably cannot be freed. */
  virtual std::vector<GoalInfeasibility> goalInfeasibility() = 0;
  /** \brief The steps of clearing_plan/2 at the current world, in order (empty when there is none). */
  virtual std::vector<ClearingStep> clearingPlan() = 0;
};

}  // namespace ontological_planner::core

#endif
