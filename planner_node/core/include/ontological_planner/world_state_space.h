#ifndef ONTOLOGICAL_PLANNER_WORLD_STATE_SPACE_H
#define ONTOLOGICAL_PLANNER_WORLD_STATE_SPACE_H

#include "ontological_planner/physics_world.h"
#include "ontological_planner/state_arena.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <optional>

namespace ontological_planner::core
{
/** \brief The doubles of a WorldStateSpace state. */
inline const double* stateValues(const ompl::base::State* state)
{
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

/** \brief The doubles of a WorldStateSpace state. */
inline double* stateValues(ompl::base::State* state)
{
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

/**
 * \brief OMPL state space of world states q_t = {s_0..s_n, t}: the PhysicsWorld state vector followed by
 * one flag set when the propagation that produced the state made a forbidden contact.
 *
 * Distance counts only planar positions (robot and movable bodies), and so does the maximum extent. Samples
 * (the targets RRT, SST and EST grow towards) have the flag clear: a target is not the result of a contact.
 * The default projection (KPIECE1, PDST, EST) is the robot's (x, y), plus, when bodies to push are given
 * (knowledge names them: the constrained body on the goal, or the bodies of a clearing plan), how far they
 * have moved, together, along their push directions.
 */
class WorldStateSpace : public ompl::base::RealVectorStateSpace
{
public:
  /** \brief A body whose displacement from start along (ux, uy) the projection counts. */
  struct PushedBody
  {
    size_t body;
    Pose2D start;
    double ux, uy;
  };

  WorldStateSpace(const PhysicsWorld& physics, const Scene& scene, double max_speed, double projection_cell,
                  std::vector<PushedBody> pushed = {});
  ~WorldStateSpace() override;
  WorldStateSpace(const WorldStateSpace&) = delete;
  WorldStateSpace& operator=(const WorldStateSpace&) = delete;

  /** \brief A state from the space's StateArena (its pages mapped present, reused once freed). */
  ompl::base::State* allocState() const override;
  /** \brief Gives a state back to the arena that allocated it. */
  void freeState(ompl::base::State* state) const override;

  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  /** \brief The offsets of the x of the bodies whose planar positions distance() counts (y follows each). */
  const std::vector<unsigned int>& planarOffsets() const { return planar_; }
  double getMaximumExtent() const override;
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
  void registerProjections() override;

  /** \brief Index of the forbidden-contact flag. */
  unsigned int flagIndex() const { return flag_; }
  /** \brief Index of body's x coordinate (y follows), or -1 for a static body. */
  int positionIndex(size_t body) const { return physics_.stateOffset(body); }

private:
  const PhysicsWorld& physics_;
  StateArena* arena_;  ///< released by the destructor; deletes itself after its last state
  unsigned int flag_;
  double projection_cell_;
  std::vector<PushedBody> pushed_;  ///< the dynamic ones among those given
  std::vector<unsigned int> planar_;  ///< x indices of the dynamic bodies
};

}  // namespace ontological_planner::core

#endif
