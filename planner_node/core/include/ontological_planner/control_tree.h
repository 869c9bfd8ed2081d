#ifndef ONTOLOGICAL_PLANNER_CONTROL_TREE_H
#define ONTOLOGICAL_PLANNER_CONTROL_TREE_H

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <limits>
#include <memory>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief What the one-tree planners (BatchRRT, StateGuidedSST, BatchEST, BatchKPIECE1) share of their trees of motions. A Motion has a state, the control
 * and number of propagation steps that reached it from its parent, and its parent (nullptr at the root).
 */
namespace control_tree
{
/** \brief A planner's answer when its tree holds no valid start, logged as OMPL's planners log it. */
inline ompl::base::PlannerStatus invalidStart(const ompl::base::Planner& planner)
{
  OMPL_ERROR("%s: There are no valid initial states!", planner.getName().c_str());
  return ompl::base::PlannerStatus::INVALID_START;
}

/** \brief What a planner's additions came to: the motion that reached the goal, else the one closest to it. */
template <typename Motion>
struct Progress
{
  Motion* solution{nullptr};
  Motion* closest{nullptr};
  double closest_distance{std::numeric_limits<double>::infinity()};

  /** Takes in an added motion at distance from the goal; returns solved. */
  bool record(Motion* motion, bool solved, double distance)
  {
    if (solved)
    {
      solution = motion;
      closest_distance = distance;
    }
    else if (distance < closest_distance)
    {
      closest_distance = distance;
      closest = motion;
    }
    return solved;
  }
  /** The motion the answer ends in: the solution, else the closest (nullptr when nothing was added). */
  Motion* end() const { return solution ? solution : closest; }
};

/** \brief The path from the root to end, its states and controls copied (the tree may drop them later). */
template <typename Motion>
std::shared_ptr<ompl::control::PathControl> pathTo(const ompl::control::SpaceInformationPtr& si, const Motion* end)
{
  std::vector<const Motion*> chain;
  for (const Motion* m = end; m; m = m->parent)
    chain.push_back(m);
  auto path = std::make_shared<ompl::control::PathControl>(si);
  for (auto m = chain.rbegin(); m != chain.rend(); ++m)
    if ((*m)->parent)
      path->append((*m)->state, (*m)->control, (*m)->steps * si->getPropagationStepSize());
    else
      path->append((*m)->state);
  return path;
}

/** \brief Adds the motions to data: the roots as start vertices, every other motion as an edge from its parent. */
template <typename Motion>
void addMotions(const std::vector<Motion*>& motions, double step_size, ompl::base::PlannerData& data)
{
  for (const Motion* m : motions)
  {
    if (!m->parent)
      data.addStartVertex(ompl::base::PlannerDataVertex(m->state));
    else if (data.hasControls())
      data.addEdge(ompl::base::PlannerDataVertex(m->parent->state), ompl::base::PlannerDataVertex(m->state),
                   ompl::control::PlannerDataEdgeControl(m->control, m->steps * step_size));
    else
      data.addEdge(ompl::base::PlannerDataVertex(m->parent->state), ompl::base::PlannerDataVertex(m->state));
  }
}
}  // namespace control_tree

}  // namespace ontological_planner::core

#endif
