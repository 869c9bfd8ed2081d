#include "ontological_planner/knowledge_instantiator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace ontological_planner::core
{
std::shared_ptr<const InstantiatedKnowledge> SharedSituations::find(const std::string& situation) const
{
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto known = kappa_.find(situation);
  return known == kappa_.end() ? nullptr : known->second;
}

void SharedSituations::share(const std::string& situation, const InstantiatedKnowledge& kappa)
{
  auto without_plan = std::make_shared<InstantiatedKnowledge>(kappa);
  without_plan->clearing_plan.clear();
  const std::lock_guard<std::mutex> lock(mutex_);
  kappa_.emplace(situation, std::move(without_plan));
}

KnowledgeInstantiator::Statistics& KnowledgeInstantiator::Statistics::operator+=(const Statistics& other)
{
  instantiations += other.instantiations;
  reasoner_queries += other.reasoner_queries;
  cache_hits += other.cache_hits;
  mismatches += other.mismatches;
  seconds += other.seconds;
  return *this;
}

KnowledgeInstantiator::KnowledgeInstantiator(Reasoner& reasoner, const Scene& scene, const AbstractKnowledge& knowledge,
                                             Mode mode, std::mutex* reasoner_lock, bool clearing_plans,
                                             SharedSituations* shared)
  : reasoner_(reasoner)
  , scene_(scene)
  , knowledge_(knowledge)
  , mode_(mode)
  , reasoner_lock_(reasoner_lock)
  , clearing_plans_(clearing_plans)
  , shared_(mode == Mode::Cached && !knowledge.canPick() ? shared : nullptr)
{
  for (const auto& body : scene.bodies)
    body_boxes_local_.push_back(body.footprint());
  for (const auto& region : knowledge.regions)
    if (knowledge.classes[region.body] == BodyClass::Constrained)
      key_rows_.push_back(&region);  // the rules consult region validity of constraint-oriented bodies only
  for (const auto& region : knowledge.grasp_regions)
    key_rows_.push_back(&region);
  region_boxes_.resize(key_rows_.size());
  // no body has a box yet: the first key computes every character
  box_poses_.assign(scene.bodies.size(), Pose2D{std::nan(""), 0.0, 0.0});
  world_boxes_.resize(scene.bodies.size());
  key_.assign((key_rows_.size() + 1) * scene.bodies.size(), '0');
}

std::string KnowledgeInstantiator::situation(const std::vector<Pose2D>& poses, std::optional<size_t> held) const
{
  return situationKey(poses, held);
}

const std::string& KnowledgeInstantiator::situationKey(const std::vector<Pose2D>& poses,
                                                       std::optional<size_t> held) const
{
  const size_t n = box_poses_.size();
  key_.resize((key_rows_.size() + 1) * n);  // without the held body of the last call
  const auto regionBit = [&](size_t row, size_t b) {
    const bool overlaps = b != key_rows_[row]->body && b != knowledge_.robot &&
                          boxesOverlap(region_boxes_[row], world_boxes_[b]);
    key_[row * n + b] = overlaps ? '1' : '0';
  };
  // a character changes only with the bodies it is of: those of the bodies that moved are computed again
  moved_.clear();
  for (size_t b = 0; b < n; ++b)
    if (!(poses[b].x == box_poses_[b].x && poses[b].y == box_poses_[b].y && poses[b].yaw == box_poses_[b].yaw))
    {
      box_poses_[b] = poses[b];
      world_boxes_[b] = toWorld(poses[b], body_boxes_local_[b]);
      moved_.push_back(b);
    }
  const double radius = knowledge_.task.goal_radius;
  for (const size_t b : moved_)
  {
    for (size_t row = 0; row < key_rows_.size(); ++row)
      if (key_rows_[row]->body == b)
        region_boxes_[row] = toWorld(poses[b], key_rows_[row]->local);
    key_[key_rows_.size() * n + b] =
        b != knowledge_.robot && boxCircleOverlap(world_boxes_[b], scene_.goal_x, scene_.goal_y, radius) ? '1' : '0';
  }
  for (size_t row = 0; row < key_rows_.size(); ++row)
  {
    if (std::find(moved_.begin(), moved_.end(), key_rows_[row]->body) != moved_.end())
      for (size_t b = 0; b < n; ++b)  // the region moved: its row
        regionBit(row, b);
    else
      for (const size_t b : moved_)
        regionBit(row, b);
  }
  if (knowledge_.canPick())
    key_ += held ? std::to_string(*held) : std::string("-");
  return key_;
}

namespace
{
/** Adds the lifetime of the scope to a counter of seconds. */
class ScopeTimer
{
public:
  explicit ScopeTimer(double& seconds) : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~ScopeTimer() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopeTimer(const ScopeTimer&) = delete;
  ScopeTimer& operator=(const ScopeTimer&) = delete;

private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

std::shared_ptr<const InstantiatedKnowledge> KnowledgeInstantiator::instantiate(const std::vector<Pose2D>& poses,
                                                                                std::optional<size_t> held)
{
  const ScopeTimer timer(statistics_.seconds);
  ++statistics_.instantiations;
  const std::string& key = situationKey(poses, held);
  const auto hit = cache_.find(key);
  bool plan_missing = false;
  if (hit != cache_.end() && mode_ == Mode::Cached)
  {
    CachedSituation& cached = hit->second;
    if (!replanAt(cached, poses))
      ++statistics_.cache_hits;
    else
    {
      const auto answer = askReasoner(poses, held, plan_missing);
      if (plan_missing)
        cached.unplanned_at.push_back(poses);
      else
      {
        // the plan, and nothing else: the rest of kappa stays that of the situation's first poses
        auto planned = std::make_shared<InstantiatedKnowledge>(*cached.kappa);
        planned->clearing_plan = answer->clearing_plan;
        cached.kappa = std::move(planned);
        cached.unplanned_at.clear();
      }
    }
    return cached.kappa;
  }
  if (hit == cache_.end())
    if (auto known = sharedAnswer(key))
    {
      ++statistics_.cache_hits;
      cache_[key].kappa = known;
      return known;
    }
  auto answer = askReasoner(poses, held, plan_missing);
  if (shared_)
    shared_->share(key, *answer);
  if (hit != cache_.end())
  {
    ++statistics_.cache_hits;
    const InstantiatedKnowledge& cached = *hit->second.kappa;
    if (cached.region_valid != answer->region_valid || cached.goal_occupants != answer->goal_occupants ||
        cached.effective_class != answer->effective_class || cached.grasp_valid != answer->grasp_valid)
      ++statistics_.mismatches;
    return answer;
  }
  CachedSituation& cached = cache_[key];
  cached.kappa = answer;
  if (plan_missing)
    cached.unplanned_at.push_back(poses);
  return answer;
}

std::shared_ptr<const InstantiatedKnowledge> KnowledgeInstantiator::sharedAnswer(const std::string& situation) const
{
  if (!shared_)
    return nullptr;
  auto known = shared_->find(situation);
  return known && (!clearing_plans_ || known->goal_occupants.empty()) ? known : nullptr;
}

bool KnowledgeInstantiator::replanAt(const CachedSituation& cached, const std::vector<Pose2D>& poses) const
{
  if (cached.unplanned_at.empty() || cached.unplanned_at.size() > kReplansPerSituation)
    return false;
  for (const auto& asked : cached.unplanned_at)
  {
    bool moved = false;
    for (size_t b = 0; b < poses.size() && !moved; ++b)
      moved = b != knowledge_.robot &&
              (std::hypot(poses[b].x - asked[b].x, poses[b].y - asked[b].y) > kReplanShift ||
               std::abs(std::remainder(poses[b].yaw - asked[b].yaw, 2.0 * M_PI)) > kReplanTurn);
    if (!moved)
      return false;
  }
  return true;
}

std::vector<PlannedPush> KnowledgeInstantiator::plannedPushes(const std::vector<ClearingStep>& steps) const
{
  std::vector<PlannedPush> plan;
  if (steps.size() < 2)  // one push of the occupier: rule 7 already leads there
    return plan;
  for (const auto& step : steps)
  {
    PlannedPush push;
    push.region = knowledge_.regions.size();
    for (size_t r = 0; r < knowledge_.regions.size(); ++r)
      if (knowledge_.regions[r].element == step.element && scene_.bodies[knowledge_.regions[r].body].name == step.object)
        push.region = r;
    if (push.region == knowledge_.regions.size())
      throw ReasonerError("clearing_plan/2 pushes '" + step.object + "' from '" + step.element +
                          "', which is no manipulation region of K");
    push.target_is_goal = step.target_is_goal;
    push.target = step.target;
    push.purpose = step.purpose;
    plan.push_back(push);
  }
  double later = 0.0;
  for (size_t i = steps.size(); i-- > 0;)
  {
    plan[i].later_cost = later;
    later += steps[i].cost;
  }
  return plan;
}

std::optional<size_t> KnowledgeInstantiator::bodyToCarry(const InstantiatedKnowledge& kappa,
                                                         std::optional<size_t> held) const
{
  if (held)
    return held;
  if (knowledge_.goal_object)
    return knowledge_.graspRegionsOf(*knowledge_.goal_object).empty() ? std::nullopt : knowledge_.goal_object;
  for (const size_t occupant : kappa.goal_occupants)
    if (!knowledge_.graspRegionsOf(occupant).empty())
      return occupant;
  return std::nullopt;
}

std::shared_ptr<InstantiatedKnowledge> KnowledgeInstantiator::askReasoner(const std::vector<Pose2D>& poses,
                                                                         std::optional<size_t> held, bool& plan_missing)
{
  plan_missing = false;
  ++statistics_.reasoner_queries;
  std::unique_lock<std::mutex> lock;
  if (reasoner_lock_)
    lock = std::unique_lock<std::mutex>(*reasoner_lock_);
  WorldFacts facts = scene_.initialWorldFacts();
  for (size_t b = 0; b < poses.size(); ++b)
  {
    facts.bodies[b].x = poses[b].x;
    facts.bodies[b].y = poses[b].y;
    facts.bodies[b].yaw = poses[b].yaw;
  }
  reasoner_.updateWorld(facts);
  auto kappa = std::make_shared<InstantiatedKnowledge>();
  kappa->region_valid.assign(knowledge_.regions.size(), false);
  // the robot, and bodies no answer names, keep their class in K; rule 5 can change constrained bodies only
  kappa->effective_class = knowledge_.classes;
  for (size_t body = 0; body < scene_.bodies.size(); ++body)
  {
    if (knowledge_.classes[body] != BodyClass::Constrained)
      continue;
    for (const auto& answer : reasoner_.validRegionsOf(scene_.bodies[body].name))
      for (const size_t r : knowledge_.regionsOf(body))
        if (knowledge_.regions[r].element == answer.element)
          kappa->region_valid[r] = answer.valid;
    for (const auto& answer : reasoner_.effectiveClassOf(scene_.bodies[body].name))
      kappa->effective_class[body] = bodyClassNamed(answer.effective_class);
  }
  for (const auto& name : reasoner_.goalOccupants())
    for (size_t b = 0; b < scene_.bodies.size(); ++b)
      if (scene_.bodies[b].name == name)
        kappa->goal_occupants.push_back(b);
  if (clearing_plans_ && !kappa->goal_occupants.empty())
  {
    const auto steps = reasoner_.clearingPlan();
    plan_missing = steps.empty();
    kappa->clearing_plan = plannedPushes(steps);
  }
  if (!knowledge_.canPick())
    return kappa;
  kappa->grasp_valid.assign(knowledge_.grasp_regions.size(), false);
  std::vector<bool> asked(scene_.bodies.size(), false);
  for (const auto& region : knowledge_.grasp_regions)
  {
    if (asked[region.body])
      continue;
    asked[region.body] = true;
    for (const auto& answer : reasoner_.validRegionsOf(scene_.bodies[region.body].name))
      for (const size_t r : knowledge_.graspRegionsOf(region.body))
        if (knowledge_.grasp_regions[r].element == answer.element)
          kappa->grasp_valid[r] = answer.valid;
  }
  kappa->carried = bodyToCarry(*kappa, held);
  if (kappa->carried)
    for (const auto& place : reasoner_.placeRegionsOf(scene_.bodies[*kappa->carried].name))
    {
      kappa->target_first = kappa->target_first || (kappa->place_regions.empty() && place.kind == "target");
      kappa->place_regions.push_back(place.box);
    }
  return kappa;
}

}  // namespace ontological_planner::core
