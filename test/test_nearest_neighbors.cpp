// gtest (ROS-free): PlanarNearestNeighbors answers as a scan of every element by the world state distance does.
#include "core_fixture.h"

#include "ontological_planner/planar_nearest_neighbors.h"

#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

using namespace test_support;
using ontological_planner::core::PlanarNearestNeighbors;
using ontological_planner::core::WorldStateSpace;

namespace
{
struct Element
{
  ompl::base::State* state;
};

/** count world states of the paper's room: the robot moved at random, from the add_moving-th on a second body too,
 * every tenth a copy of one before it (ties). */
class Elements
{
public:
  Elements(const WorldStateSpace& space, const ompl::base::State* start, size_t count, size_t add_moving,
           std::uint_fast32_t seed)
    : space_(space)
  {
    rng_.setLocalSeed(seed);
    const auto& planar = space.planarOffsets();
    for (size_t i = 0; i < count; ++i)
    {
      auto* e = new Element{space.cloneState(start)};
      double* v = ontological_planner::core::stateValues(e->state);
      v[planar[0]] += rng_.uniformReal(-2.0, 2.0);
      v[planar[0] + 1] += rng_.uniformReal(-1.5, 1.5);
      if (i >= add_moving)
        v[planar[1]] += rng_.uniformReal(-0.3, 0.3);
      if (i % 10 == 9)
        space.copyState(e->state, elements_[i - 5]->state);
      elements_.push_back(e);
    }
  }
  ~Elements()
  {
    for (Element* e : elements_)
    {
      space_.freeState(e->state);
      delete e;
    }
  }
  Elements(const Elements&) = delete;
  Elements& operator=(const Elements&) = delete;

  const std::vector<Element*>& all() const { return elements_; }

private:
  const WorldStateSpace& space_;
  ompl::RNG rng_;
  std::vector<Element*> elements_;
};

/** The distances from probe to each of nbh, as the space measures them. */
std::vector<double> distancesTo(const WorldStateSpace& space, const Element* probe, const std::vector<Element*>& nbh)
{
  std::vector<double> d;
  for (const Element* e : nbh)
    d.push_back(space.distance(probe->state, e->state));
  return d;
}

void expectTheSameAnswers(const WorldStateSpace& space, const ompl::NearestNeighbors<Element*>& planar,
                          const ompl::NearestNeighbors<Element*>& scan, const std::vector<Element*>& probes)
{
  ASSERT_EQ(planar.size(), scan.size());
  std::vector<Element*> a;
  std::vector<Element*> b;
  for (Element* probe : probes)
  {
    EXPECT_DOUBLE_EQ(space.distance(probe->state, planar.nearest(probe)->state),
                     space.distance(probe->state, scan.nearest(probe)->state));
    for (const size_t k : {1, 4, 9})
    {
      planar.nearestK(probe, k, a);
      scan.nearestK(probe, k, b);
      EXPECT_EQ(distancesTo(space, probe, a), distancesTo(space, probe, b)) << "k " << k;
    }
    for (const double radius : {0.0, 0.3, 1.0})
    {
      planar.nearestR(probe, radius, a);
      scan.nearestR(probe, radius, b);
      EXPECT_EQ(distancesTo(space, probe, a), distancesTo(space, probe, b)) << "radius " << radius;
    }
  }
}

/** PlanarNearestNeighbors::nearestAccepted answers as the first accepted element of a scan's nearestK with every
 * element; here accepted: the elements whose robot lies left of x (the probes' nearest elements are on both sides). */
void expectTheNearestAccepted(const WorldStateSpace& space, const PlanarNearestNeighbors<Element*>& planar,
                              const ompl::NearestNeighbors<Element*>& scan, const std::vector<Element*>& probes,
                              double x)
{
  const unsigned int robot_x = space.planarOffsets()[0];
  const auto accept = [&](Element* const& e) {
    return ontological_planner::core::stateValues(e->state)[robot_x] < x;
  };
  std::vector<Element*> all;
  size_t accepted_first = 0;  // probes whose nearest element is accepted: the radius alone would do for them
  for (Element* probe : probes)
  {
    scan.nearestK(probe, scan.size(), all);
    const auto expected = std::find_if(all.begin(), all.end(), accept);
    const std::optional<Element*> answer = planar.nearestAccepted(probe, accept);
    // any other structure: the first accepted of its growing nearestK
    const std::optional<Element*> scanned = ontological_planner::core::nearestAccepted<Element*>(scan, probe, accept);
    accepted_first += !all.empty() && accept(all.front());
    if (expected == all.end())
    {
      EXPECT_FALSE(answer.has_value());
      EXPECT_FALSE(scanned.has_value());
      continue;
    }
    ASSERT_TRUE(answer.has_value());
    ASSERT_TRUE(scanned.has_value());
    EXPECT_DOUBLE_EQ(space.distance(probe->state, (*answer)->state), space.distance(probe->state, (*expected)->state));
    EXPECT_DOUBLE_EQ(space.distance(probe->state, (*scanned)->state), space.distance(probe->state, (*expected)->state));
    EXPECT_TRUE(accept(*answer));
  }
  EXPECT_LT(accepted_first, probes.size()) << "some probe's nearest element is not accepted";
}
}  // namespace

TEST(PlanarNearestNeighbors, AnswersAsAScanOfEveryElementAsElementsComeAndGo)
{
  PushExperiment e(false);
  const WorldStateSpace& space = e.setup->stateSpace();
  ASSERT_GE(space.planarOffsets().size(), 2u) << "the paper's room has a robot and a body to push";
  // the second body moves only from the 60th element on: its coordinates join the scan then
  const auto start = e.setup->initialState();
  const Elements elements(space, start.get(), 200, 60, 7);
  const Elements probes(space, start.get(), 12, 4, 8);
  const double start_x = ontological_planner::core::stateValues(start.get())[space.planarOffsets()[0]];
  const auto distance = [&](Element* const& a, Element* const& b) { return space.distance(a->state, b->state); };
  PlanarNearestNeighbors<Element*> planar(space, [](Element* const& x) { return x->state; });
  ompl::NearestNeighborsLinear<Element*> scan;
  planar.setDistanceFunction(distance);
  scan.setDistanceFunction(distance);

  for (size_t i = 0; i < elements.all().size(); ++i)
  {
    planar.add(elements.all()[i]);
    scan.add(elements.all()[i]);
    if (i == 30 || i == 120 || i + 1 == elements.all().size())
    {
      expectTheSameAnswers(space, planar, scan, probes.all());
      expectTheNearestAccepted(space, planar, scan, probes.all(), start_x);
    }
  }
  for (size_t i = 0; i < elements.all().size(); i += 3)
  {
    EXPECT_TRUE(planar.remove(elements.all()[i]));
    scan.remove(elements.all()[i]);
  }
  EXPECT_FALSE(planar.remove(elements.all()[0])) << "removed before";
  expectTheSameAnswers(space, planar, scan, probes.all());
  expectTheNearestAccepted(space, planar, scan, probes.all(), start_x);
  EXPECT_FALSE(planar.nearestAccepted(probes.all()[0], [](Element* const&) { return false; }).has_value())
      << "none accepted";
  // a query right after a change sees it, though its probe is the one asked before
  Element* probe = probes.all()[0];
  Element* nearest_before = planar.nearest(probe);
  Element twin{space.cloneState(probe->state)};
  planar.add(&twin);
  EXPECT_EQ(planar.nearest(probe), &twin);
  EXPECT_TRUE(planar.remove(&twin));
  EXPECT_EQ(planar.nearest(probe), nearest_before);
  space.freeState(twin.state);

  std::vector<Element*> listed;
  planar.list(listed);
  EXPECT_EQ(listed.size(), scan.size());
  planar.clear();
  EXPECT_EQ(planar.size(), 0u);
  planar.add(elements.all()[5]);
  EXPECT_EQ(planar.nearest(probes.all()[0]), elements.all()[5]) << "after clear, only what was added since";
}

TEST(PlanarNearestNeighbors, NearestOfNoElementsIsAnError)
{
  PushExperiment e(false);
  PlanarNearestNeighbors<Element*> planar(e.setup->stateSpace(), [](Element* const& x) { return x->state; });
  auto start = e.setup->initialState();
  Element probe{start.get()};
  EXPECT_THROW(planar.nearest(&probe), std::runtime_error);
  std::vector<Element*> nbh{&probe};
  planar.nearestK(&probe, 3, nbh);
  EXPECT_TRUE(nbh.empty());
  EXPECT_FALSE(planar.nearestAccepted(&probe, [](Element* const&) { return true; }).has_value());
}
