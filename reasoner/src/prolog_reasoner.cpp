#include "ontological_planner/prolog_reasoner.h"

#include <fstream>

namespace ontological_planner::core
{
namespace
{
const std::string& text(const PrologValue& value)
{
  static const std::string empty;
  const auto* s = std::get_if<std::string>(&value);
  return s ? *s : empty;
}

double number(const PrologValue& value)
{
  const auto* d = std::get_if<double>(&value);
  if (!d)
    throw ReasonerError("reasoner answered '" + text(value) + "' where a number was expected");
  return *d;
}

void requireFile(const std::string& file)
{
  if (!std::ifstream(file).good())
    throw ReasonerError("cannot read file '" + file + "'");
}

/** Throws when a term could not be built (Prolog's stacks are full). */
void built(int ok)
{
  if (!ok)
    throw ReasonerError("out of Prolog stack while building the world");
}

void putFloat(term_t t, double value)
{
  built(PL_put_float(t, value));
}

void putCompound(term_t t, const char* name, int arity, term_t args)
{
  built(PL_cons_functor_v(t, PL_new_functor(PL_new_atom(name), static_cast<size_t>(arity)), args));
}

/** Puts the body's name in t and pose(X, Y, Yaw) in t + 1. */
void putNameAndPose(term_t t, const BodyFacts& body)
{
  if (!PL_put_chars(t, PL_ATOM | REP_UTF8, body.name.size(), body.name.c_str()))
    throw ReasonerError("body name '" + body.name + "' is not valid UTF-8");
  term_t pose = PL_new_term_refs(3);
  putFloat(pose, body.x);
  putFloat(pose + 1, body.y);
  putFloat(pose + 2, body.yaw);
  putCompound(t + 1, "pose", 3, pose);
}

/** Builds body(Name, pose(X, Y, Yaw), size(Hx, Hy, Hz), Mass, Anchored). */
void putBody(term_t t, const BodyFacts& body)
{
  term_t a = PL_new_term_refs(5);
  putNameAndPose(a, body);
  term_t size = PL_new_term_refs(3);
  putFloat(size, body.half_x);
  putFloat(size + 1, body.half_y);
  putFloat(size + 2, body.half_z);
  putCompound(a + 2, "size", 3, size);
  putFloat(a + 3, body.mass);
  built(PL_put_atom_chars(a + 4, body.anchored ? "true" : "false"));
  putCompound(t, "body", 5, a);
}

/** Builds world(Bodies, goal(X, Y), physics(Friction, Gravity)[, bounds(Xmin, Ymin, Xmax, Ymax)]). */
void putWorld(term_t t, const WorldFacts& world)
{
  term_t list = PL_new_term_ref();
  built(PL_put_nil(list));
  term_t body = PL_new_term_ref();
  for (auto it = world.bodies.rbegin(); it != world.bodies.rend(); ++it)
  {
    putBody(body, *it);
    built(PL_cons_list(list, body, list));
  }
  term_t w = PL_new_term_refs(3);
  built(PL_put_term(w, list));
  term_t goal = PL_new_term_refs(2);
  putFloat(goal, world.goal_x);
  putFloat(goal + 1, world.goal_y);
  putCompound(w + 1, "goal", 2, goal);
  term_t physics = PL_new_term_refs(2);
  putFloat(physics, world.friction);
  putFloat(physics + 1, world.gravity);
  putCompound(w + 2, "physics", 2, physics);
  if (!world.has_bounds)
  {
    putCompound(t, "world", 3, w);
    return;
  }
  term_t bounds = PL_new_term_refs(4);
  putFloat(bounds, world.x_min);
  putFloat(bounds + 1, world.y_min);
  putFloat(bounds + 2, world.x_max);
  putFloat(bounds + 3, world.y_max);
  term_t w4 = PL_new_term_refs(4);
  for (int k = 0; k < 3; ++k)
    built(PL_put_term(w4 + k, w + k));
  putCompound(w4 + 3, "bounds", 4, bounds);
  putCompound(t, "world", 4, w4);
}

/** Whether b differs from a in the poses of its bodies at most. */
bool sameButPoses(const WorldFacts& a, const WorldFacts& b)
{
  if (a.bodies.size() != b.bodies.size() || a.goal_x != b.goal_x || a.goal_y != b.goal_y ||
      a.friction != b.friction || a.gravity != b.gravity || a.has_bounds != b.has_bounds || a.x_min != b.x_min ||
      a.y_min != b.y_min || a.x_max != b.x_max || a.y_max != b.y_max)
    return false;
  for (size_t i = 0; i < a.bodies.size(); ++i)
  {
    const BodyFacts& p = a.bodies[i];
    const BodyFacts& q = b.bodies[i];
    if (p.name != q.name || p.half_x != q.half_x || p.half_y != q.half_y || p.half_z != q.half_z ||
        p.mass != q.mass || p.anchored != q.anchored)
      return false;
  }
  return true;
}

bool samePose(const BodyFacts& a, const BodyFacts& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }
}  // namespace

PrologReasoner::PrologReasoner(const std::string& module_dir, const std::vector<std::string>& tbox_files)
  : engine_(PrologEngine::instance())
{
  for (const char* module : {"manipulation.pl", "task.pl", "typed_api.pl", "query_server.pl"})
  {
    const std::string file = module_dir + "/" + module;
    requireFile(file);
    engine_.loadModule(file);
  }
  for (const auto& file : tbox_files)
  {
    requireFile(file);
    engine_.solutions("ontology", "load_ontology", {PrologArg::atom(file)});
  }
}

void PrologReasoner::loadScene(const std::string& owl_file)
{
  const std::string before = sceneName();
  engine_.solutions("ontology", "load_scene", {PrologArg::atom(owl_file)});
  // another scene's world means nothing in this one; the same scene's stays, so that other clients never
  // find the world gone between a client's ~load_scene and its ~update_world
  if (sceneName() != before)
    engine_.solutions("world_state", "clear_world", {});
}

void PrologReasoner::updateWorld(const WorldFacts& world)
{
  const std::lock_guard<std::mutex> lock(world_mutex_);
  if (sent_ && sameButPoses(*sent_, world) && moveBodies(world))
    return;
  sent_.reset();
  std::vector<PrologValue> answer;
  if (!engine_.tryCall("world_state", "replace_world", 2, [&](term_t args) { putWorld(args, world); }, answer))
    throw ReasonerError("world_state:replace_world failed");
  sent_ = world;
  sent_generation_ = static_cast<int64_t>(number(answer[1]));
}

bool PrologReasoner::moveBodies(const WorldFacts& world)
{
  std::vector<PrologValue> answer;
  bool moved = false;
  try
  {
    moved = engine_.tryCall("world_state", "move_bodies", 3, [&](term_t args) {
      built(PL_put_int64(args, sent_generation_));
      term_t list = args + 1;
      built(PL_put_nil(list));
      term_t move = PL_new_term_ref();
      term_t parts = PL_new_term_refs(2);
      for (size_t i = world.bodies.size(); i-- > 0;)
      {
        const BodyFacts& body = world.bodies[i];
        if (samePose(body, sent_->bodies[i]))
          continue;
        putNameAndPose(parts, body);
        putCompound(move, "move", 2, parts);
        built(PL_cons_list(list, move, list));
      }
    }, answer);
  }
  catch (const ReasonerError&)
  {
    sent_.reset();
    throw;
  }
  if (!moved)
    return false;  // another client changed the world since: the whole world goes again
  sent_ = world;
  sent_generation_ = static_cast<int64_t>(number(answer[2]));
  return true;
}

std::vector<ObjectClass> PrologReasoner::objectClassification(const std::string& object, const std::string& object_type,
                                                              const std::string& manip_type)
{
  std::vector<ObjectClass> result;
  for (const auto& row :
       engine_.solutions("manipulation", "object_classification",
                         {PrologArg::atomOrVar(object), PrologArg::atomOrVar(object_type), PrologArg::atomOrVar(manip_type)}))
    result.push_back({text(row[0]), text(row[1]), text(row[2])});
  return result;
}

std::vector<ObjectAction> PrologReasoner::actionTypes(const std::string& object, const std::string& element,
                                                      const std::string& action)
{
  std::vector<ObjectAction> result;
  for (const auto& row :
       engine_.solutions("manipulation", "action_type",
                         {PrologArg::atomOrVar(object), PrologArg::atomOrVar(element), PrologArg::atomOrVar(action)}))
    result.push_back({text(row[0]), text(row[1]), text(row[2])});
  return result;
}

std::vector<ManipulationRegion> PrologReasoner::manipulationRegions()
{
  std::vector<ManipulationRegion> result;
  for (const auto& row : engine_.solutions("typed_api", "region_row",
                                           {PrologArg::var(), PrologArg::var(), PrologArg::var(), PrologArg::var(),
                                            PrologArg::var(), PrologArg::var(), PrologArg::var()}))
    result.push_back({text(row[0]), text(row[1]),
                      {number(row[2]), number(row[3]), number(row[4]), number(row[5]), number(row[6])}});
  return result;
}

std::vector<ManipulationRegion> PrologReasoner::graspRegions()
{
  std::vector<ManipulationRegion> result;
  for (const auto& row : engine_.solutions("typed_api", "grasp_region_row", std::vector<PrologArg>(7, PrologArg::var())))
    result.push_back({text(row[0]), text(row[1]),
                      {number(row[2]), number(row[3]), number(row[4]), number(row[5]), number(row[6])}});
  return result;
}

std::vector<PlaceRegion> PrologReasoner::placeRegionsOf(const std::string& object)
{
  std::vector<PrologArg> args(7, PrologArg::var());
  args[0] = PrologArg::atom(object);
  std::vector<PlaceRegion> result;
  for (const auto& row : engine_.solutions("typed_api", "place_region_row", args))
    result.push_back({text(row[0]), text(row[1]),
                      {number(row[2]), number(row[3]), number(row[4]), number(row[5]), number(row[6])}});
  return result;
}

std::vector<std::string> PrologReasoner::determineGoalRegion(const std::string& object)
{
  std::vector<std::string> result;
  for (const auto& row : engine_.solutions("manipulation", "determine_goal_region", {PrologArg::atomOrVar(object)}))
    result.push_back(text(row[0]));
  return result;
}

std::vector<std::string> PrologReasoner::goalOccupants()
{
  std::vector<std::string> occupants;
  for (const auto& name : determineGoalRegion(""))
    if (name != "null")
      occupants.push_back(name);
  return occupants;
}

std::vector<RegionValidity> PrologReasoner::validRegions(const std::string& object, const std::string& element,
                                                           const std::string& valid)
{
  std::vector<RegionValidity> result;
  for (const auto& row :
       engine_.solutions("manipulation", "valid_region",
                         {PrologArg::atomOrVar(object), PrologArg::atomOrVar(element), PrologArg::atomOrVar(valid)}))
    result.push_back({text(row[0]), text(row[1]), text(row[2]) == "true"});
  return result;
}

TaskKnowledge PrologReasoner::taskKnowledge()
{
  const auto rows = engine_.solutions("manipulation", "task_knowledge",
                                      {PrologArg::var(), PrologArg::var(), PrologArg::var(), PrologArg::var()});
  if (rows.empty())
    throw ReasonerError("task_knowledge/4 has no answer");
  const auto& row = rows.front();
  TaskKnowledge task;
  task.robot = text(row[0]);
  task.goal_radius = number(row[1]);
  task.max_push_force = number(row[2]);
  task.max_speed = number(row[3]);
  const auto gripper = engine_.solutions("typed_api", "gripper_row", std::vector<PrologArg>(4, PrologArg::var()));
  if (!gripper.empty() && text(gripper.front()[0]) == "true")
  {
    task.has_gripper = true;
    task.max_payload = number(gripper.front()[1]);
    task.max_grasp_width = number(gripper.front()[2]);
    task.grasp_region_depth = number(gripper.front()[3]);
  }
  const auto goal = engine_.solutions("typed_api", "goal_object_row", {PrologArg::var()});
  if (!goal.empty())
    task.goal_object = text(goal.front()[0]);
  return task;
}

std::vector<EffectiveClass> PrologReasoner::effectiveClasses(const std::string& object,
                                                            const std::string& effective_class)
{
  std::vector<EffectiveClass> result;
  for (const auto& row : engine_.solutions("task", "effective_class", {PrologArg::atomOrVar(object),
                                                                        PrologArg::atomOrVar(effective_class),
                                                                        PrologArg::var()}))
    result.push_back({text(row[0]), text(row[1]), text(row[2])});
  return result;
}

std::vector<GoalInfeasibility> PrologReasoner::goalInfeasibility()
{
  std::vector<GoalInfeasibility> result;
  for (const auto& row :
       engine_.solutions("typed_api", "infeasibility_row", {PrologArg::var(), PrologArg::var(), PrologArg::var()}))
    result.push_back({text(row[0]), text(row[1]), text(row[2])});
  return result;
}

std::vector<ClearingStep> PrologReasoner::clearingPlan()
{
  std::vector<ClearingStep> result;
  for (const auto& row : engine_.solutions("typed_api", "clearing_step_row", std::vector<PrologArg>(13, PrologArg::var())))
  {
    ClearingStep step;
    step.object = text(row[0]);
    step.element = text(row[1]);
    step.dx = number(row[2]);
    step.dy = number(row[3]);
    step.distance = number(row[4]);
    step.purpose = text(row[5]);
    step.target_is_goal = text(row[6]) == "true";
    step.target = {number(row[7]), number(row[8]), number(row[9]), number(row[10]), number(row[11])};
    step.cost = number(row[12]);
    result.push_back(step);
  }
  return result;
}

std::string PrologReasoner::sceneName()
{
  const auto rows = engine_.solutions("ontology", "scene_loaded", {PrologArg::var()});
  return rows.empty() ? std::string() : text(rows.front()[0]);
}

}  // namespace ontological_planner::core
