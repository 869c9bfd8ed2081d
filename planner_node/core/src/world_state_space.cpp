#include "ontological_planner/world_state_space.h"

#include <cmath>

namespace ontological_planner::core
{
namespace
{
/** Projection of a world state on the robot's planar position. */
class RobotPositionProjection : public ompl::base::ProjectionEvaluator
{
public:
  RobotPositionProjection(const ompl::base::StateSpace* space, unsigned int x_index, double cell)
    : ompl::base::ProjectionEvaluator(space), x_(x_index), cell_(cell)
  {
  }
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {cell_, cell_}; }
  void project(const ompl::base::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override
  {
    const double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    projection[0] = v[x_];
    projection[1] = v[x_ + 1];
  }

private:
  unsigned int x_;
  double cell_;
};

/**
 * Projection on the robot's planar position and on how far the bodies to be pushed have moved, together,
 * along their push directions, so that a robot at the same place before and after a push falls in
 * different cells.
 */
class RobotAndPushProjection : public ompl::base::ProjectionEvaluator
{
public:
  struct Pushed
  {
    unsigned int x;
    WorldStateSpace::PushedBody body;
  };
  RobotAndPushProjection(const ompl::base::StateSpace* space, unsigned int robot_x, std::vector<Pushed> pushed,
                         double cell)
    : ompl::base::ProjectionEvaluator(space), robot_x_(robot_x), pushed_(std::move(pushed)), cell_(cell)
  {
  }
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override { cellSizes_ = {cell_, cell_, cell_}; }
  void project(const ompl::base::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override
  {
    const double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    projection[0] = v[robot_x_];
    projection[1] = v[robot_x_ + 1];
    double moved = 0.0;
    for (const auto& p : pushed_)
      moved += (v[p.x] - p.body.start.x) * p.body.ux + (v[p.x + 1] - p.body.start.y) * p.body.uy;
    projection[2] = moved;
  }

private:
  unsigned int robot_x_;
  std::vector<Pushed> pushed_;
  double cell_;
};
/** Uniform samples of the real-vector bounds with the forbidden-contact flag clear. */
class WorldStateSampler : public ompl::base::RealVectorStateSampler
{
public:
  WorldStateSampler(const ompl::base::StateSpace* space, unsigned int flag)
    : ompl::base::RealVectorStateSampler(space), flag_(flag)
  {
  }

  void sampleUniform(ompl::base::State* state) override
  {
    ompl::base::RealVectorStateSampler::sampleUniform(state);
    stateValues(state)[flag_] = 0.0;
  }

  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override
  {
    ompl::base::RealVectorStateSampler::sampleUniformNear(state, near, distance);
    stateValues(state)[flag_] = 0.0;
  }

  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override
  {
    ompl::base::RealVectorStateSampler::sampleGaussian(state, mean, stdDev);
    stateValues(state)[flag_] = 0.0;
  }

private:
  unsigned int flag_;
};
}  // namespace

WorldStateSpace::~WorldStateSpace() { arena_->release(); }

ompl::base::State* WorldStateSpace::allocState() const { return arena_->allocate(); }

void WorldStateSpace::freeState(ompl::base::State* state) const { StateArena::free(state); }

WorldStateSpace::WorldStateSpace(const PhysicsWorld& physics, const Scene& scene, double max_speed,
                                 double projection_cell, std::vector<PushedBody> pushed)
  : ompl::base::RealVectorStateSpace(static_cast<unsigned int>(physics.stateDimension() + 1))
  , physics_(physics)
  , arena_(StateArena::create(getDimension()))
  , flag_(static_cast<unsigned int>(physics.stateDimension()))
  , projection_cell_(projection_cell)
{
  for (const auto& p : pushed)
    if (physics.stateOffset(p.body) >= 0)
      pushed_.push_back(p);
  setName("World" + getName());
  ompl::base::RealVectorBounds bounds(getDimension());
  const double v_max = std::max(10.0, 5 * max_speed);
  for (size_t body = 0; body < scene.bodies.size(); ++body)
  {
    const int o = physics.stateOffset(body);
    if (o < 0)
      continue;
    const auto u = static_cast<unsigned int>(o);
    planar_.push_back(u);
    bounds.setLow(u, scene.x_min);
    bounds.setHigh(u, scene.x_max);
    bounds.setLow(u + 1, scene.y_min);
    bounds.setHigh(u + 1, scene.y_max);
    bounds.setLow(u + 2, -1.0);
    bounds.setHigh(u + 2, 1.0);
    for (unsigned int k = 3; k < 7; ++k)
    {
      bounds.setLow(u + k, -1.0);
      bounds.setHigh(u + k, 1.0);
    }
    for (unsigned int k = 7; k < 13; ++k)
    {
      bounds.setLow(u + k, -v_max * 10);
      bounds.setHigh(u + k, v_max * 10);
    }
  }
  bounds.setLow(flag_ - 1, 0.0);
  bounds.setHigh(flag_ - 1, 1e9);
  if (physics.hasGripper())  // the held body's index + 1
  {
    bounds.setLow(flag_ - 2, 0.0);
    bounds.setHigh(flag_ - 2, static_cast<double>(scene.bodies.size()));
  }
  bounds.setLow(flag_, 0.0);
  bounds.setHigh(flag_, 1.0);
  setBounds(bounds);
}

double WorldStateSpace::distance(const ompl::base::State* a, const ompl::base::State* b) const
{
  const double* va = a->as<StateType>()->values;
  const double* vb = b->as<StateType>()->values;
  double sum = 0.0;
  for (const unsigned int x : planar_)
  {
    const double dx = va[x] - vb[x], dy = va[x + 1] - vb[x + 1];
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum);
}

double WorldStateSpace::getMaximumExtent() const
{
  double sum = 0.0;
  for (const unsigned int x : planar_)
  {
    const double dx = bounds_.high[x] - bounds_.low[x], dy = bounds_.high[x + 1] - bounds_.low[x + 1];
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum);
}

ompl::base::StateSamplerPtr WorldStateSpace::allocDefaultStateSampler() const
{
  return std::make_shared<WorldStateSampler>(this, flag_);
}

void WorldStateSpace::registerProjections()
{
  const auto x = static_cast<unsigned int>(physics_.stateOffset(physics_.robot()));
  if (!pushed_.empty())
  {
    std::vector<RobotAndPushProjection::Pushed> pushed;
    for (const auto& p : pushed_)
      pushed.push_back({static_cast<unsigned int>(physics_.stateOffset(p.body)), p});
    registerDefaultProjection(std::make_shared<RobotAndPushProjection>(this, x, pushed, projection_cell_));
  }
  else
    registerDefaultProjection(std::make_shared<RobotPositionProjection>(this, x, projection_cell_));
}

}  // namespace ontological_planner::core
