#ifndef ONTOLOGICAL_PLANNER_KNOWLEDGE_PROPAGATOR_H
#define ONTOLOGICAL_PLANNER_KNOWLEDGE_PROPAGATOR_H

#include "ontological_planner/knowledge_instantiator.h"
#include "ontological_planner/world_state_space.h"

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>


namespace ontological_planner::core
{
/** \brief Contact rules with instantiated knowledge: rules 1-5 of the paper on kappa of the state. */
class KnowledgeContactPolicy : public ContactPolicy
{
public:
  KnowledgeContactPolicy(const AbstractKnowledge& knowledge, const InstantiatedKnowledge& kappa)
    : knowledge_(knowledge), kappa_(kappa)
  {
  }
  bool allowed(size_t body, const PhysicsWorld& world) const override;
  /** \brief Rule 1 for what the robot holds: it must not touch a body that is fixed now. */
  bool heldMayTouch(size_t body) const override;

private:
  const AbstractKnowledge& knowledge_;
  const InstantiatedKnowledge& kappa_;
};

/** \brief Contact rule of the knowledge-free baseline: only anchored bodies may not be touched. */
class BaselineContactPolicy : public ContactPolicy
{
public:
  explicit BaselineContactPolicy(const Scene& scene) : scene_(scene) {}
  bool allowed(size_t body, const PhysicsWorld& world) const override;
  bool heldMayTouch(size_t body) const override { return !scene_.bodies[body].anchored; }

private:
  const Scene& scene_;
};

/**
 * \brief Propagate(u, kappa): q_{t+1} = f(q_t, u_t, kappa_t), with kappa_t = xi(q_t) from the instantiator
 * (or none in the baseline). The result carries the forbidden-contact flag (rule 6) for the validity checker.
 *
 * With a gripper, the control's third value is a GripperCommand carried out before the first step: grasp
 * takes PhysicsWorld::graspableBody() (with knowledge only where graspAllowed, else the propagation is
 * invalid), release puts the held body down (with knowledge only where placeAllowed, else invalid). In the
 * baseline a grasp with nothing to grasp does nothing and release is allowed anywhere.
 */
class KnowledgePropagator : public ompl::control::StatePropagator
{
public:
  /** \brief instantiator == nullptr gives the knowledge-free baseline. */
  KnowledgePropagator(const ompl::control::SpaceInformationPtr& si, PhysicsWorld& physics, const Scene& scene,
                      const AbstractKnowledge& knowledge, KnowledgeInstantiator* instantiator);

  void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                 ompl::base::State* result) const override;

  /** \brief kappa of a state (nullptr in the baseline). */
  std::shared_ptr<const InstantiatedKnowledge> knowledgeOf(const ompl::base::State* state) const;

private:
  /** Carries out the gripper command on the world just written; false when kappa's rules forbid it. */
  bool useGripper(GripperCommand command, const InstantiatedKnowledge* kappa) const;

  PhysicsWorld& physics_;
  const Scene& scene_;
  const AbstractKnowledge& knowledge_;
  KnowledgeInstantiator* instantiator_;
  unsigned int flag_;
  mutable std::vector<Pose2D> poses_;
};

/** \brief Valid(q_new): no forbidden contact during its propagation, and within the world bounds. */
class ContactValidityChecker : public ompl::base::StateValidityChecker
{
public:
  ContactValidityChecker(const ompl::base::SpaceInformationPtr& si, unsigned int flag_index)
    : ompl::base::StateValidityChecker(si), flag_(flag_index)
  {
  }
  bool isValid(const ompl::base::State* state) const override;

private:
  unsigned int flag_;
};

}  // namespace ontological_planner::core

#endif
