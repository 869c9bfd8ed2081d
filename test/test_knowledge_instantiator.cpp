// gtest (ROS-free): kappa from the reasoner, cached by discrete situation, equals asking every time.
#include "core_fixture.h"

#include <gtest/gtest.h>

#include <ompl/util/RandomNumbers.h>

#include <optional>
#include <set>
#include <string>

using namespace test_support;

namespace
{
/** A recorded run: random controls from the start, keeping every valid state reached. */
std::vector<std::vector<Pose2D>> recordRun(PlanningSetup& setup, int propagations)
{
  const auto& si = setup.spaceInformation();
  ompl::RNG rng(42);
  ompl::base::ScopedState<> state = setup.initialState();
  ompl::base::ScopedState<> next(si->getStateSpace());
  ompl::control::Control* control = si->allocControl();
  double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  std::vector<std::vector<Pose2D>> run;
  const double speed = setup.knowledge().task.max_speed;
  const size_t robot = setup.knowledge().robot;
  for (int i = 0; i < propagations; ++i)
  {
    // steer towards the car's rear region half of the time, so that pushes happen
    std::vector<Pose2D> poses;
    setup.physics().poses(state->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
    const Pose2D& r = poses[robot];
    if (rng.uniform01() < 0.5)
    {
      const double dx = 0.45 - r.x, dy = 0.6 - r.y, n = std::max(1e-9, std::hypot(dx, dy));
      u[0] = speed * dx / n;
      u[1] = speed * dy / n;
    }
    else
    {
      u[0] = rng.uniformReal(-speed, speed);
      u[1] = rng.uniformReal(-speed, speed);
    }
    setup.propagator().propagate(state.get(), control, 0.2, next.get());
    if (si->isValid(next.get()))
    {
      state = next;
      setup.physics().poses(state->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
      run.push_back(poses);
    }
  }
  si->freeControl(control);
  return run;
}
}  // namespace

TEST(KnowledgeInstantiator, CachedAndVerifiedKappaAgreeAlongARecordedRun)
{
  PlanningOptions options;
  PlanningSetup setup(paperRoom(), reasoner(), options);
  const auto run = recordRun(setup, 400);
  ASSERT_GT(run.size(), 50u);

  KnowledgeInstantiator cached(reasoner(), paperRoom(), setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
  KnowledgeInstantiator verified(reasoner(), paperRoom(), setup.knowledge(), KnowledgeInstantiator::Mode::Verify);
  for (const auto& poses : run)
  {
    const auto a = cached.instantiate(poses);
    const auto b = verified.instantiate(poses);
    ASSERT_EQ(a->region_valid, b->region_valid);
    ASSERT_EQ(a->goal_occupants, b->goal_occupants);
    ASSERT_EQ(a->effective_class, b->effective_class);
  }
  EXPECT_EQ(verified.statistics().mismatches, 0u);
  EXPECT_EQ(verified.statistics().reasoner_queries, run.size());
  EXPECT_LT(cached.statistics().reasoner_queries, run.size() / 4);
  EXPECT_EQ(cached.statistics().cache_hits + cached.statistics().reasoner_queries, run.size());
}

TEST(KnowledgeInstantiator, SituationChangesWhenTheCarLeavesTheGoal)
{
  PlanningOptions options;
  PlanningSetup setup(paperRoom(), reasoner(), options);
  KnowledgeInstantiator k(reasoner(), paperRoom(), setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
  std::vector<Pose2D> poses;
  setup.physics().poses(setup.initialState()->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
  const size_t car = bodyIndex(paperRoom(), "car");
  const auto on_goal = k.instantiate(poses);
  EXPECT_EQ(on_goal->goal_occupants, std::vector<size_t>{car});
  poses[car].x = 0.2;
  const auto off_goal = k.instantiate(poses);
  EXPECT_TRUE(off_goal->goal_occupants.empty());
  poses[car].x = 2.4;  // front region against the east wall
  const auto jammed = k.instantiate(poses);
  EXPECT_EQ(jammed->region_valid, (std::vector<bool>{false, true}));
  EXPECT_EQ(k.statistics().reasoner_queries, 3u);
}

TEST(KnowledgeInstantiator, KappaCarriesTheReasonersRule5)
{
  PlanningOptions options;
  PlanningSetup setup(paperRoom(), reasoner(), options);
  KnowledgeInstantiator k(reasoner(), paperRoom(), setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
  std::vector<Pose2D> poses;
  setup.physics().poses(setup.initialState()->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
  const size_t car = bodyIndex(paperRoom(), "car"), robot = setup.knowledge().robot;
  EXPECT_EQ(k.instantiate(poses)->effective_class[car], BodyClass::Constrained);
  // both of the car's regions taken by walls moved there: the reasoner says it is fixed now (rule 5)
  poses[bodyIndex(paperRoom(), "wall_east")] = {1.95, 0.6, 0.0};
  poses[bodyIndex(paperRoom(), "wall_west")] = {0.45, 0.6, 0.0};
  const auto blocked = k.instantiate(poses);
  EXPECT_EQ(blocked->effective_class[car], BodyClass::Fixed);
  EXPECT_EQ(blocked->effective_class[robot], BodyClass::Robot);
  EXPECT_EQ(effectiveClass(setup.knowledge(), *blocked, car), BodyClass::Fixed);
}

TEST(Baseline, NoKnowledgeIsComputed)
{
  PlanningOptions options;
  options.use_knowledge = false;
  PlanningSetup setup(paperRoom(), reasoner(), options);
  EXPECT_EQ(setup.instantiator(), nullptr);
  EXPECT_EQ(setup.propagator().knowledgeOf(setup.initialState().get()), nullptr);
}

namespace
{
/** chain_3 at its start, with crate_2 at (x, y, yaw). */
std::vector<Pose2D> chain3WithCrate2At(PlanningSetup& setup, double x, double y, double yaw)
{
  std::vector<Pose2D> poses;
  setup.physics().poses(setup.initialState()->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
  poses[bodyIndex(setup.scene(), "crate_2")] = {x, y, yaw};
  return poses;
}
}  // namespace

TEST(KnowledgeInstantiator, ASituationWithoutAPlanAtItsFirstPosesIsPlannedAgainWhereABodyHasMoved)
{
  const Scene scene = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  PlanningOptions options;
  PlanningSetup setup(scene, reasoner(), options);
  KnowledgeInstantiator k(reasoner(), scene, setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
  // crate_2 turned by a bump reaches into cart_1's front region: no face of it can be pushed clear from there
  const auto turned = chain3WithCrate2At(setup, 1.5588, 1.45, 0.7672);
  const auto turned_a_little_more = chain3WithCrate2At(setup, 1.5588, 1.45, 0.7772);
  const auto nudged = chain3WithCrate2At(setup, 1.56, 1.45, 0.0);  // straight again, 1 cm towards cart_1
  ASSERT_EQ(k.situation(turned), k.situation(nudged));
  EXPECT_TRUE(k.instantiate(turned)->clearing_plan.empty());
  EXPECT_TRUE(k.instantiate(turned_a_little_more)->clearing_plan.empty());
  EXPECT_EQ(k.statistics().reasoner_queries, 1u) << "poses as near as these are not planned again";
  EXPECT_EQ(k.instantiate(nudged)->clearing_plan.size(), 5u);
  EXPECT_EQ(k.statistics().reasoner_queries, 2u);
  EXPECT_EQ(k.instantiate(turned)->clearing_plan.size(), 5u) << "the plan found holds for the situation";
  EXPECT_EQ(k.statistics().reasoner_queries, 2u);
}

TEST(KnowledgeInstantiator, ASituationIsPlannedAgainABoundedNumberOfTimes)
{
  const Scene scene = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  PlanningOptions options;
  PlanningSetup setup(scene, reasoner(), options);
  KnowledgeInstantiator k(reasoner(), scene, setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
  const std::string situation = k.situation(chain3WithCrate2At(setup, 1.56, 1.45, 0.3));
  for (int i = 0; i < 8; ++i)  // each turned or moved far from the others, none planned
  {
    const auto poses = chain3WithCrate2At(setup, 1.56, 1.45 + 0.07 * (i / 4), 0.3 + 0.25 * (i % 4));
    ASSERT_EQ(k.situation(poses), situation);
    ASSERT_TRUE(k.instantiate(poses)->clearing_plan.empty());
  }
  EXPECT_EQ(k.statistics().reasoner_queries, 1 + KnowledgeInstantiator::kReplansPerSituation);
}

TEST(KnowledgeInstantiator, AWorldThatOnlyPropagatesGetsKappaWithoutTheClearingPlan)
{
  // the threads of one tree propagate in worlds of their own: what they read of kappa (rules 4 to 6) is the same,
  // the clearing plan (the guidance's, the reasoner's dearest answer) is not asked for
  const Scene scene = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  PlanningOptions options;
  PlanningSetup setup(scene, reasoner(), options);
  KnowledgeInstantiator guiding(reasoner(), scene, setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
  KnowledgeInstantiator propagating(reasoner(), scene, setup.knowledge(), KnowledgeInstantiator::Mode::Cached,
                                    nullptr, false);
  for (const auto& poses : {chain3WithCrate2At(setup, 1.56, 1.45, 0.0), chain3WithCrate2At(setup, 2.6, 0.4, 0.0)})
  {
    const auto all = guiding.instantiate(poses);
    const auto without_plan = propagating.instantiate(poses);
    EXPECT_EQ(without_plan->region_valid, all->region_valid);
    EXPECT_EQ(without_plan->effective_class, all->effective_class);
    EXPECT_EQ(without_plan->goal_occupants, all->goal_occupants);
    EXPECT_FALSE(all->goal_occupants.empty());
    EXPECT_TRUE(without_plan->clearing_plan.empty());
  }
  EXPECT_EQ(guiding.instantiate(chain3WithCrate2At(setup, 1.56, 1.45, 0.0))->clearing_plan.size(), 5u);
}

TEST(KnowledgeInstantiator, WorldsOfOneRequestAskTheReasonerOncePerSituation)
{
  // what the propagation reads of kappa is the situation's: the second world to meet it is told by the first;
  // a guiding world asks again only for a clearing plan, which no other world is told
  const Scene scene = loadScene(kSource + "/scenes/chain_3/scene.yaml");
  PlanningOptions options;
  PlanningSetup setup(scene, reasoner(), options);
  SharedSituations shared;
  const auto mode = KnowledgeInstantiator::Mode::Cached;
  KnowledgeInstantiator guiding(reasoner(), scene, setup.knowledge(), mode, nullptr, true, &shared);
  KnowledgeInstantiator first(reasoner(), scene, setup.knowledge(), mode, nullptr, false, &shared);
  KnowledgeInstantiator second(reasoner(), scene, setup.knowledge(), mode, nullptr, false, &shared);
  const auto occupied = chain3WithCrate2At(setup, 1.56, 1.45, 0.0);
  auto free = occupied;
  free[bodyIndex(scene, "car")] = {-1.0, 0.6, 0.0};

  const auto asked = first.instantiate(occupied);
  const auto told = second.instantiate(occupied);
  EXPECT_EQ(first.statistics().reasoner_queries, 1u);
  EXPECT_EQ(second.statistics().reasoner_queries, 0u);
  EXPECT_EQ(told->region_valid, asked->region_valid);
  EXPECT_EQ(told->effective_class, asked->effective_class);
  EXPECT_EQ(told->goal_occupants, asked->goal_occupants);
  EXPECT_EQ(guiding.instantiate(occupied)->clearing_plan.size(), 5u);  // its own question: the plan
  EXPECT_EQ(guiding.statistics().reasoner_queries, 1u);

  const auto guided = guiding.instantiate(free);
  EXPECT_TRUE(guided->goal_occupants.empty());
  EXPECT_EQ(second.instantiate(free)->region_valid, guided->region_valid);
  EXPECT_EQ(second.statistics().reasoner_queries, 0u);
  KnowledgeInstantiator later(reasoner(), scene, setup.knowledge(), mode, nullptr, true, &shared);
  EXPECT_EQ(later.instantiate(free)->effective_class, guided->effective_class);  // no plan to ask for: told
  EXPECT_EQ(later.statistics().reasoner_queries, 0u);

  const auto moved = chain3WithCrate2At(setup, 2.6, 0.4, 0.0);  // a guiding world meets it first
  EXPECT_FALSE(guiding.instantiate(moved)->goal_occupants.empty());
  EXPECT_TRUE(second.instantiate(moved)->clearing_plan.empty());
  EXPECT_EQ(second.statistics().reasoner_queries, 0u);
}

TEST(KnowledgeInstantiator, WithAGripperEachWorldAsksForItself)
{
  // the place regions of a situation are those of the poses its world met it at: no world is told another's
  const Scene scene = loadScene(kSource + "/scenes/niche/scene.yaml");
  PlanningOptions options;
  PlanningSetup setup(scene, reasoner(), options);
  ASSERT_TRUE(setup.knowledge().canPick());
  SharedSituations shared;
  const auto mode = KnowledgeInstantiator::Mode::Cached;
  KnowledgeInstantiator first(reasoner(), scene, setup.knowledge(), mode, nullptr, false, &shared);
  KnowledgeInstantiator second(reasoner(), scene, setup.knowledge(), mode, nullptr, false, &shared);
  std::vector<Pose2D> poses;
  setup.physics().poses(setup.initialState()->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
  first.instantiate(poses);
  second.instantiate(poses);
  EXPECT_EQ(first.statistics().reasoner_queries, 1u);
  EXPECT_EQ(second.statistics().reasoner_queries, 1u);
}

TEST(KnowledgeInstantiator, TheSituationKeptFromCallToCallIsTheOneComputedAfresh)
{
  // situation() keeps the characters of the bodies that did not move since its last call. Worlds in which one or
  // two bodies move at a time (into and out of regions and the goal), and jumps back to earlier worlds: each key
  // equals that of an instantiator that never saw poses before
  for (const std::string& name : {std::string("paper_room"), std::string("chain_3"), std::string("carry_to_target")})
  {
    const Scene scene = loadScene(kSource + "/scenes/" + name + "/scene.yaml");
    PlanningOptions options;
    PlanningSetup setup(scene, reasoner(), options);
    std::vector<Pose2D> poses;
    setup.physics().poses(setup.initialState()->as<ompl::base::RealVectorStateSpace::StateType>()->values, poses);
    KnowledgeInstantiator kept(reasoner(), scene, setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
    ompl::RNG rng(3);
    std::vector<std::vector<Pose2D>> worlds;
    std::set<std::string> situations;
    for (int i = 0; i < 600; ++i)
    {
      if (i % 7 == 6)
        poses = worlds[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(worlds.size()) - 1))];
      else
        for (int moved = rng.uniformInt(1, 2); moved > 0; --moved)
        {
          const auto b = static_cast<size_t>(rng.uniformInt(0, static_cast<int>(poses.size()) - 1));
          poses[b] = {scene.goal_x + rng.uniformReal(-1.0, 1.0), scene.goal_y + rng.uniformReal(-1.0, 1.0),
                      rng.uniformReal(-M_PI, M_PI)};
        }
      worlds.push_back(poses);
      const std::optional<size_t> held =
          setup.knowledge().canPick() && i % 3 == 0 ? std::optional<size_t>(1) : std::nullopt;
      KnowledgeInstantiator fresh(reasoner(), scene, setup.knowledge(), KnowledgeInstantiator::Mode::Cached);
      const std::string key = kept.situation(poses, held);
      ASSERT_EQ(key, fresh.situation(poses, held)) << name << ", world " << i;
      situations.insert(key);
    }
    EXPECT_GT(situations.size(), 20u) << name << ": bodies move into and out of regions and the goal";
  }
}
