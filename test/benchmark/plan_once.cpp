// One planning run, in process (ROS-free): the unit of work of scripts/benchmark_suite.
//   plan_once SCENE_YAML PLANNER knowledge|baseline SEED TIME_LIMIT [HEADING_BIAS|- [THREADS [PARALLEL_MODE
//             [NAME=VALUE ...]]]]
// ("-": the default heading bias; PARALLEL_MODE auto, race or one_tree as PlannerParameters::parallel_mode; NAME=VALUE:
// OMPL parameters of the planner, as PlannerParameters::ompl_parameters). Prints one JSON object with the run's figures; exit 0 whether solved or not, 1 when the run could not be
// made (a broken scene, OWL or request: the message goes to stderr), 2 on bad arguments.
#include "ontological_planner/motion_planner.h"
#include "ontological_planner/prolog_reasoner.h"

#include <ros/package.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace ontological_planner::core;

namespace
{
std::string jsonString(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    if (c == '"' || c == '\\')
      out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}
std::string stepsJson(const PlanResult& result)
{
  std::string out;
  for (const auto& s : result.steps)
  {
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "\"t_start\": %.3f, \"t_end\": %.3f, \"displacement\": %.3f", s.t_start,
                  s.t_end, s.displacement);
    out += std::string(out.empty() ? "" : ", ") + "{\"body\": " + jsonString(s.body) +
           ", \"element\": " + jsonString(s.element) + ", \"action\": " + jsonString(s.action) + ", " + numbers +
           ", \"reason\": " + jsonString(s.reason) + "}";
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc < 6)
  {
    std::fprintf(stderr, "usage: plan_once SCENE_YAML PLANNER knowledge|baseline SEED TIME_LIMIT "
                         "[HEADING_BIAS|- [THREADS [PARALLEL_MODE [NAME=VALUE ...]]]]\n");
    return 2;
  }
  std::vector<std::pair<std::string, std::string>> ompl_parameters;
  for (int i = 9; i < argc; ++i)
  {
    const std::string assignment = argv[i];
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
    {
      std::fprintf(stderr, "plan_once: an OMPL parameter is NAME=VALUE, not '%s'\n", argv[i]);
      return 2;
    }
    ompl_parameters.emplace_back(assignment.substr(0, equals), assignment.substr(equals + 1));
  }
  const std::string mode = argv[3];
  if (mode != "knowledge" && mode != "baseline")
  {
    std::fprintf(stderr, "plan_once: mode must be knowledge or baseline, not '%s'\n", argv[3]);
    return 2;
  }
  try
  {
    const std::string package = ros::package::getPath("ontological_planner");
    PrologReasoner reasoner(package + "/reasoner", {package + "/owl/manipulation.owl"});
    const Scene scene = loadScene(argv[1]);
    PlanRequest request;
    request.planner = argv[2];
    request.use_knowledge = mode == "knowledge";
    request.seed = static_cast<unsigned int>(std::stoul(argv[4]));
    request.time_limit = std::stod(argv[5]);
    if (argc >= 7 && std::string(argv[6]) != "-")
      request.parameters.heading_bias = std::stod(argv[6]);
    if (argc >= 8)
      request.parameters.threads = static_cast<unsigned int>(std::stoul(argv[7]));
    if (argc >= 9)
      request.parameters.parallel_mode = argv[8];
    request.parameters.ompl_parameters = ompl_parameters;
    MotionPlanner planner(scene, reasoner);
    const PlanResult r = planner.plan(request);
    if (!r.attempted)
    {
      std::fprintf(stderr, "plan_once: %s: %s\n", argv[1], r.message.c_str());
      return 1;
    }
    std::printf(
        "{\"scene\": %s, \"planner\": %s, \"mode\": %s, \"seed\": %u, \"threads\": %u, \"parallel_mode\": %s, "
        "\"answer_seed\": %u, "
        "\"time\": %.6f, \"solved\": %s, "
        "\"exact\": %s, \"infeasible\": %s, \"approximate\": %s, \"solution_difference\": %.6f, \"solution_length\": %.6f, "
        "\"graph_states\": %u, \"reasoner_queries\": %zu, \"cache_hits\": %zu, \"message\": %s, \"steps\": [%s]}\n",
        jsonString(scene.name).c_str(), jsonString(request.planner).c_str(), jsonString(mode).c_str(), request.seed,
        request.parameters.threads, jsonString(request.parameters.parallel_mode).c_str(), r.seed, r.planning_time, r.success ? "true" : "false", r.exact ? "true" : "false", r.infeasible ? "true" : "false",
        !r.exact && r.solution_length > 0 ? "true" : "false", r.solution_difference, r.solution_length, r.tree_states,
        r.knowledge.reasoner_queries, r.knowledge.cache_hits, jsonString(r.message).c_str(), stepsJson(r).c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "plan_once: %s\n", e.what());
    return 1;
  }
  return 0;
}
