#ifndef ONTOLOGICAL_PLANNER_PLAN_EXPLANATION_H
#define ONTOLOGICAL_PLANNER_PLAN_EXPLANATION_H

#include "ontological_planner/abstract_knowledge.h"
#include "ontological_planner/motion_planner.h"

#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The manipulations of a re-simulated solution (its trajectory, region validity and manipulation
 * steps per sample), in the order they began: each stretch of samples in which a body other than the robot
 * moved by more than kMinimumDisplacement, with the region of that body the robot was in when it started
 * (none when another body shoved it), and why knowledge allowed it: valid_region/3 of that region then, or
 * the body being free, and the step of the clearing plan it realises. In the baseline the reason is
 * "no knowledge".
 */
std::vector<ExplainedStep> explainSteps(const Scene& scene, const AbstractKnowledge& knowledge,
                                        const PlanResult& result, bool with_knowledge);

/** \brief m: a body that moves less is not said to be manipulated (contact jitter). */
constexpr double kMinimumDisplacement = 0.02;

}  // namespace ontological_planner::core

#endif
