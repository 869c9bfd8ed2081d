// Benchmark (prints numbers, asserts nothing): what a planner's question to the reasoner costs in process, on the
// task-level scenes: the world update with the kappa queries (valid regions and effective classes of the
// constraint-oriented bodies, the goal's occupants), and the clearing plan, at the scene's start and at worlds
// whose bodies are moved and turned at random (normal, 0.03 m / 0.03 rad), median and p90 of each.
//   rosrun ontological_planner task_reasoning_benchmark [worlds]
#include "ontological_planner/prolog_reasoner.h"
#include "ontological_planner/scene.h"

#include <ros/package.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

using namespace ontological_planner::core;
using Clock = std::chrono::steady_clock;

namespace
{
double milliseconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count() * 1e3; }

double quantile(std::vector<double> values, double q)
{
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(q * static_cast<double>(values.size() - 1))];
}

/** The scene's start, then worlds with every body moved and turned at random. */
std::vector<WorldFacts> worldsOf(const Scene& scene, int count)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> shift(0.0, 0.03);
  std::vector<WorldFacts> worlds{scene.initialWorldFacts()};
  while (static_cast<int>(worlds.size()) < count)
  {
    WorldFacts world = scene.initialWorldFacts();
    for (auto& body : world.bodies)
    {
      body.x += shift(rng);
      body.y += shift(rng);
      body.yaw += shift(rng);
    }
    worlds.push_back(world);
  }
  return worlds;
}
}  // namespace

int main(int argc, char** argv)
{
  const int count = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;
  const std::string package = ros::package::getPath("ontological_planner");
  PrologReasoner reasoner(package + "/reasoner", {package + "/owl/manipulation.owl"});
  std::printf("task reasoning in process, %d worlds per scene (the start and moved ones), ms: median / p90\n", count);
  for (const char* name : {"chain_1", "chain_2", "chain_3", "two_occupiers", "clutter_8"})
  {
    const Scene scene = loadScene(package + "/scenes/" + name + "/scene.yaml");
    reasoner.loadScene(scene.owl_file);
    std::vector<std::string> constrained;
    reasoner.updateWorld(scene.initialWorldFacts());
    for (const auto& c : reasoner.objectClassification())
      if (c.manip_type == "constrained")
        constrained.push_back(c.object);
    std::vector<double> kappa, plan;
    size_t planned = 0;
    for (const auto& world : worldsOf(scene, count))
    {
      const auto start = Clock::now();
      reasoner.updateWorld(world);
      for (const auto& object : constrained)
      {
        reasoner.validRegionsOf(object);
        reasoner.effectiveClassOf(object);
      }
      const bool occupied = !reasoner.goalOccupants().empty();
      kappa.push_back(milliseconds(start));
      if (!occupied)
        continue;
      const auto asked = Clock::now();
      planned += reasoner.clearingPlan().empty() ? 0 : 1;
      plan.push_back(milliseconds(asked));
    }
    std::printf("%-14s kappa %.3f / %.3f   clearing_plan %.3f / %.3f  (%zu worlds with the goal occupied, %zu planned)\n",
                name, quantile(kappa, 0.5), quantile(kappa, 0.9), plan.empty() ? 0.0 : quantile(plan, 0.5),
                plan.empty() ? 0.0 : quantile(plan, 0.9), plan.size(), planned);
  }
  return 0;
}
