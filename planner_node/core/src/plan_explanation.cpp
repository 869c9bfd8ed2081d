#include "ontological_planner/plan_explanation.h"

#include <algorithm>
#include <cmath>

namespace ontological_planner::core
{
namespace
{
constexpr double kStillBetweenSamples = 1e-4;  ///< m: below this a body did not move between two samples
constexpr size_t kPauseSamples = 3;            ///< a stop this short does not end a manipulation

double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/** The region of body the robot is in at sample, or K's region count when it is in none. */
size_t robotRegion(const AbstractKnowledge& k, const std::vector<Pose2D>& poses, size_t body)
{
  const Pose2D& robot = poses[k.robot];
  for (const size_t r : k.regionsOf(body))
    if (pointInBox(robot.x, robot.y, toWorld(poses[body], k.regions[r].local)))
      return r;
  return k.regions.size();
}

std::string reasonFor(const Scene& scene, const AbstractKnowledge& k, const PlanResult& result, size_t body,
                      size_t region, size_t sample)
{
  const std::string name = scene.bodies[body].name;
  if (region == k.regions.size())
    return "moved by contact with another body";
  std::string reason;
  if (k.classes[body] == BodyClass::Free)
    reason = "object_classification(" + name + ", manipulatable, free)";
  else
  {
    const bool valid = sample < result.region_validity.size() && region < result.region_validity[sample].size() &&
                       result.region_validity[sample][region];
    reason = "valid_region(" + name + ", " + k.regions[region].element + ", " + (valid ? "true" : "false") + ")";
  }
  const std::string planned = "push '" + name + "' from " + k.regions[region].element;
  if (sample < result.manipulation_steps.size() && result.manipulation_steps[sample].rfind(planned, 0) == 0)
    reason += "; " + result.manipulation_steps[sample];
  return reason;
}

bool heldAt(const PlanResult& result, size_t sample, size_t body)
{
  return sample < result.held.size() && result.held[sample] == static_cast<int>(body);
}

/** The grasp region of body the robot is in at poses ("" when none). */
std::string graspElement(const AbstractKnowledge& k, const std::vector<Pose2D>& poses, size_t body)
{
  const Pose2D& robot = poses[k.robot];
  for (const size_t r : k.graspRegionsOf(body))
    if (pointInBox(robot.x, robot.y, toWorld(poses[body], k.grasp_regions[r].local)))
      return k.grasp_regions[r].element;
  return "";
}

/** A pick (and its place, when the body is put down again) for every stretch of samples holding a body. */
void explainCarries(const Scene& scene, const AbstractKnowledge& k, const PlanResult& result, bool with_knowledge,
                    std::vector<ExplainedStep>& steps)
{
  for (size_t i = 1; i < result.held.size(); ++i)
  {
    if (result.held[i] < 0 || result.held[i] == result.held[i - 1])
      continue;
    const auto body = static_cast<size_t>(result.held[i]);
    size_t end = i;
    while (end + 1 < result.held.size() && heldAt(result, end + 1, body))
      ++end;
    ExplainedStep pick;
    pick.action = "pick";
    pick.body = scene.bodies[body].name;
    pick.element = graspElement(k, result.trajectory[i - 1], body);
    pick.t_start = result.times[i - 1];
    pick.t_end = result.times[end];
    pick.displacement = distance(result.trajectory[i - 1][body], result.trajectory[end][body]);
    pick.reason = !with_knowledge ? "no knowledge"
                                  : "grasp_region(" + pick.body + ", " + pick.element + ") valid; " +
                                        result.manipulation_steps[i - 1];
    steps.push_back(pick);
    if (end + 1 >= result.held.size())
      continue;  // still held at the end
    ExplainedStep place;
    place.action = "place";
    place.body = pick.body;
    place.t_start = place.t_end = result.times[end + 1];
    place.reason = !with_knowledge ? "no knowledge" : "place_region: " + result.manipulation_steps[end];
    steps.push_back(place);
  }
}
}  // namespace

std::vector<ExplainedStep> explainSteps(const Scene& scene, const AbstractKnowledge& knowledge,
                                        const PlanResult& result, bool with_knowledge)
{
  struct Stretch
  {
    size_t body, first, last;
  };
  std::vector<Stretch> stretches;
  const auto& trajectory = result.trajectory;
  for (size_t body = 0; body < scene.bodies.size(); ++body)
  {
    if (body == knowledge.robot || scene.bodies[body].anchored)
      continue;
    std::optional<Stretch> open;
    for (size_t i = 1; i < trajectory.size(); ++i)
    {
      if (distance(trajectory[i - 1][body], trajectory[i][body]) <= kStillBetweenSamples || heldAt(result, i, body) ||
          heldAt(result, i - 1, body))
        continue;  // still, or carried (explainCarries)
      if (open && i - open->last <= kPauseSamples)
        open->last = i;
      else
      {
        if (open)
          stretches.push_back(*open);
        open = Stretch{body, i - 1, i};
      }
    }
    if (open)
      stretches.push_back(*open);
  }
  std::sort(stretches.begin(), stretches.end(), [](const Stretch& a, const Stretch& b) { return a.first < b.first; });
  std::vector<ExplainedStep> steps;
  explainCarries(scene, knowledge, result, with_knowledge, steps);  // first: a release comes before the slide it starts
  for (const auto& s : stretches)
  {
    const double moved = distance(trajectory[s.first][s.body], trajectory[s.last][s.body]);
    if (moved < kMinimumDisplacement)
      continue;
    // the robot's region when the push began: at the first sample of the stretch or the one after
    size_t region = robotRegion(knowledge, trajectory[s.first], s.body);
    if (region == knowledge.regions.size() && s.first + 1 < trajectory.size())
      region = robotRegion(knowledge, trajectory[s.first + 1], s.body);
    ExplainedStep step;
    step.body = scene.bodies[s.body].name;
    step.element = region < knowledge.regions.size() ? knowledge.regions[region].element : "";
    step.t_start = result.times[s.first];
    step.t_end = result.times[s.last];
    step.displacement = moved;
    step.reason = with_knowledge ? reasonFor(scene, knowledge, result, s.body, region, s.first) : "no knowledge";
    steps.push_back(step);
  }
  std::stable_sort(steps.begin(), steps.end(),
                   [](const ExplainedStep& a, const ExplainedStep& b) { return a.t_start < b.t_start; });
  return steps;
}

}  // namespace ontological_planner::core
