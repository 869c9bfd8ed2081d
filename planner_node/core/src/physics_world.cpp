#include "ontological_planner/physics_world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace ontological_planner::core
{
namespace
{
constexpr int kMaxContacts = 4;

void initOde()
{
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
}

/** ODE's data for the calling thread (worlds are stepped from the threads of racing planner instances). */
void initOdeThread()
{
  static thread_local const bool ready = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  if (!ready)
    throw std::runtime_error("ODE cannot allocate its data for this thread");
}

dGeomID createGeom(dSpaceID space, const Shape& shape)
{
  switch (shape.type)
  {
    case Shape::Type::Box:
      return dCreateBox(space, shape.size_x, shape.size_y, shape.size_z);
    case Shape::Type::Sphere:
      return dCreateSphere(space, shape.radius);
    case Shape::Type::Cylinder:
      return dCreateCylinder(space, shape.radius, shape.length);
  }
  return nullptr;
}

void setMass(dBodyID body, const BodyModel& model)
{
  dMass mass;
  switch (model.shape.type)
  {
    case Shape::Type::Box:
      dMassSetBoxTotal(&mass, model.mass, model.shape.size_x, model.shape.size_y, model.shape.size_z);
      break;
    case Shape::Type::Sphere:
      dMassSetSphereTotal(&mass, model.mass, model.shape.radius);
      break;
    case Shape::Type::Cylinder:
      dMassSetCylinderTotal(&mass, model.mass, 3, model.shape.radius, model.shape.length);
      break;
  }
  dBodySetMass(body, &mass);
}

void yawQuaternion(double yaw, dQuaternion q)
{
  q[0] = std::cos(yaw / 2);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(yaw / 2);
}

double quaternionYaw(const double* q)
{
  return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
}
}  // namespace

GripperCommand gripperCommandOf(double value)
{
  if (value > 1.0 / 3.0)
    return GripperCommand::Grasp;
  if (value < -1.0 / 3.0)
    return GripperCommand::Release;
  return GripperCommand::Keep;
}

double gripperValueOf(GripperCommand command)
{
  switch (command)
  {
    case GripperCommand::Grasp:
      return 2.0 / 3.0;
    case GripperCommand::Release:
      return -2.0 / 3.0;
    case GripperCommand::Keep:
      break;
  }
  return 0.0;
}

PhysicsWorld::PhysicsWorld(const Scene& scene, const AbstractKnowledge& knowledge)
  : scene_(scene)
  , robot_(knowledge.robot)
  , step_(scene.physics.step)
  , cfm_(scene.physics.cfm)
  , erp_(scene.physics.erp)
  , has_gripper_(knowledge.canPick())
  , max_payload_(knowledge.task.max_payload)
  , max_grasp_width_(knowledge.task.max_grasp_width)
{
  createWorld();
  offset_.assign(scene.bodies.size(), -1);
  floor_joints_.assign(scene.bodies.size(), nullptr);
  slides_freely_.assign(scene.bodies.size(), 0);
  for (const auto& body : scene.bodies)
    footprints_.push_back(body.footprint());
  written_.resize(scene.bodies.size());
  unstepped_.assign(scene.bodies.size(), 0);
  asleep_.assign(scene.bodies.size(), 0);
  rest_box_.resize(scene.bodies.size());
  yaw_of_.assign(scene.bodies.size(), {{std::nan(""), 0.0, 0.0, 0.0}, 0.0});
  for (size_t i = 0; i < scene.bodies.size(); ++i)
  {
    const dGeomID geom = createBodyGeom(i);
    if (scene.bodies[i].anchored)
    {
      bodies_.push_back(nullptr);
      continue;
    }
    const dBodyID body = createDynamicBody(i, geom);
    const auto regions = knowledge.regionsOf(i);
    if (i != robot_ && knowledge.classes[i] == BodyClass::Constrained && !regions.empty())
      constrainToSlide(i, body, knowledge.regions[regions.front()]);
    else if (i == robot_)
      driveRobot(body, knowledge.task.max_push_force);
    else
    {
      slides_freely_[i] = 1;
      letSlideFreely(i, body);
    }
  }
}

void PhysicsWorld::createWorld()
{
  initOde();
  world_ = dWorldCreate();
  // a stepping implementation of the world's own: ODE's default one is shared by every world of the process
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  // sweep and prune along x, then y: it keeps its sort buffers from step to step, where ODE's hash space
  // allocates and frees its table in every collide (about a tenth of a PDST propagation); the pairs it finds are
  // the same (those whose boxes overlap), and step() sorts them
  space_ = dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
  contacts_ = dJointGroupCreate(0);
  dWorldSetGravity(world_, 0, 0, 0);  // planar: floor friction is modelled by joint motors
  dWorldSetCFM(world_, cfm_);
  dWorldSetERP(world_, erp_);
  dWorldSetQuickStepNumIterations(world_, scene_.physics.solver_iterations);
}

dGeomID PhysicsWorld::createBodyGeom(size_t i)
{
  const BodyModel& model = scene_.bodies[i];
  dGeomID geom = createGeom(space_, model.shape);
  dGeomSetData(geom, reinterpret_cast<void*>(i));
  geoms_.push_back(geom);
  dQuaternion q;
  yawQuaternion(model.yaw, q);
  dGeomSetPosition(geom, model.x, model.y, 0.0);
  dGeomSetQuaternion(geom, q);
  return geom;
}

dBodyID PhysicsWorld::createDynamicBody(size_t i, dGeomID geom)
{
  const BodyModel& model = scene_.bodies[i];
  dQuaternion q;
  yawQuaternion(model.yaw, q);
  dBodyID body = dBodyCreate(world_);
  setMass(body, model);
  dBodySetPosition(body, model.x, model.y, 0.0);
  dBodySetQuaternion(body, q);
  dGeomSetBody(geom, body);
  bodies_.push_back(body);
  offset_[i] = static_cast<int>(13 * dynamic_.size());
  dynamic_.push_back(i);
  return body;
}

double PhysicsWorld::slideForce(size_t i) const
{
  return scene_.physics.friction * scene_.physics.gravity * scene_.bodies[i].mass;
}

void PhysicsWorld::constrainToSlide(size_t i, dBodyID body, const RegionModel& pushable)
{
  // a constraint-oriented body rides a slider along the normal of its pushable parts
  const double axis = scene_.bodies[i].yaw + pushable.local.yaw;
  dJointID slider = dJointCreateSlider(world_, nullptr);
  dJointAttach(slider, body, nullptr);
  dJointSetSliderAxis(slider, std::cos(axis), std::sin(axis), 0.0);
  dJointSetSliderParam(slider, dParamVel, 0.0);
  dJointSetSliderParam(slider, dParamFMax, slideForce(i));
  floor_joints_[i] = slider;
}

void PhysicsWorld::driveRobot(dBodyID body, double max_push_force)
{
  // the robot reaches its commanded planar velocity with at most its push force
  dJointID plane = dJointCreatePlane2D(world_, nullptr);
  dJointAttach(plane, body, nullptr);
  robot_drive_ = plane;
  dJointSetPlane2DXParam(plane, dParamFMax, max_push_force);
  dJointSetPlane2DYParam(plane, dParamFMax, max_push_force);
  dJointSetPlane2DAngleParam(plane, dParamFMax, scene_.physics.robot_turn_torque);
}

void PhysicsWorld::letSlideFreely(size_t i, dBodyID body)
{
  // Coulomb floor friction: the planar joint's motors hold the body with at most mu * m * g
  dJointID plane = dJointCreatePlane2D(world_, nullptr);
  dJointAttach(plane, body, nullptr);
  double hx, hy, hz;
  scene_.bodies[i].shape.halfExtents(hx, hy, hz);
  const double slide_force = slideForce(i);
  dJointSetPlane2DXParam(plane, dParamFMax, slide_force);
  dJointSetPlane2DYParam(plane, dParamFMax, slide_force);
  dJointSetPlane2DAngleParam(plane, dParamFMax, slide_force * 0.5 * std::min(hx, hy));
  floor_joints_[i] = plane;
}

PhysicsWorld::~PhysicsWorld()
{
  dJointGroupDestroy(contacts_);
  for (const dGeomID geom : geoms_)
    if (!dSpaceQuery(space_, geom))
      dGeomDestroy(geom);  // a sleeping body's: the space destroys only the geometry it holds
  dSpaceDestroy(space_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

std::vector<double> PhysicsWorld::initialState() const
{
  std::vector<double> state(stateDimension(), 0.0);
  for (const size_t i : dynamic_)
  {
    double* s = state.data() + offset_[i];
    const BodyModel& model = scene_.bodies[i];
    dQuaternion q;
    yawQuaternion(model.yaw, q);
    s[0] = model.x;
    s[1] = model.y;
    for (int k = 0; k < 4; ++k)
      s[3 + k] = q[k];
  }
  return state;
}

void PhysicsWorld::writeState(const double* state)
{
  initOdeThread();
  for (const size_t i : dynamic_)
  {
    const double* s = state + offset_[i];
    if (unstepped_[i] && std::memcmp(s, written_[i].data(), sizeof written_[i]) == 0)
      continue;  // it slept since it was given this very block: ODE holds what writing it would give
    std::copy(s, s + 13, written_[i].begin());
    unstepped_[i] = 1;
    asleep_[i] = 0;  // settle decides anew
    dBodyID b = bodies_[i];
    dBodySetPosition(b, s[0], s[1], s[2]);
    dBodySetQuaternion(b, s + 3);
    dBodySetLinearVel(b, s[7], s[8], s[9]);
    dBodySetAngularVel(b, s[10], s[11], s[12]);
  }
  time_ = state[stateDimension() - 1];
  if (has_gripper_)
    hold(heldIn(state));
  dRandSetSeed(0);  // QuickStep reorders constraints with this thread's random numbers: same state, same future
  settle();
}

std::array<double, 4> PhysicsWorld::reach(size_t i, double margin) const
{
  const dReal* p = dBodyGetPosition(bodies_[i]);
  const dReal* rotation = dBodyGetRotation(bodies_[i]);  // row-major 3x4: cos(yaw) at [0], sin(yaw) at [4]
  const PlanarBox& f = footprints_[i];
  const double c = std::abs(rotation[0]), s = std::abs(rotation[4]);
  const double ex = c * f.hx + s * f.hy + margin, ey = s * f.hx + c * f.hy + margin;
  return {p[0] - ex, p[1] - ey, p[0] + ex, p[1] + ey};
}

void PhysicsWorld::settle()
{
  moving_.clear();
  sleeping_.clear();
  for (const size_t i : dynamic_)
  {
    if (asleep_[i])
    {
      sleeping_.push_back(i);  // writeState left it as it slept
      continue;
    }
    dBodyID b = bodies_[i];
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    bool at_rest = i != robot_ && held_ != i;
    for (int k = 0; k < 3 && at_rest; ++k)
      at_rest = std::abs(v[k]) <= kRestSpeed && std::abs(w[k]) <= kRestSpeed;
    if (!at_rest)
    {
      wake(i);
      moving_.push_back(i);
      continue;
    }
    putToSleep(i);
    rest_box_[i] = reach(i, 0.0);
    sleeping_.push_back(i);
  }
  wakeNear();
}

void PhysicsWorld::putToSleep(size_t i)
{
  asleep_[i] = 1;
  dBodyDisable(bodies_[i]);  // ODE keeps its velocity as it is: readState gives back what writeState got
  if (dSpaceQuery(space_, geoms_[i]))
    dSpaceRemove(space_, geoms_[i]);
  // A planar joint holds no pose of its own: made again on waking, it is the joint it was. The body's joints are
  // its floor joint alone here (contacts last one step), so the woken body lists them in the order it did.
  if (slides_freely_[i] && floor_joints_[i])
  {
    dJointDestroy(floor_joints_[i]);
    floor_joints_[i] = nullptr;
  }
}

void PhysicsWorld::wake(size_t i)
{
  asleep_[i] = 0;
  dBodyEnable(bodies_[i]);
  if (!dSpaceQuery(space_, geoms_[i]))
    dSpaceAdd(space_, geoms_[i]);
  if (slides_freely_[i] && !floor_joints_[i])
    letSlideFreely(i, bodies_[i]);
}

void PhysicsWorld::wakeNear()
{
  // moving_ grows while we go: a woken body wakes its neighbours in turn
  for (size_t m = 0; m < moving_.size() && !sleeping_.empty(); ++m)
  {
    const dReal* v = dBodyGetLinearVel(bodies_[moving_[m]]);
    const double travel = 2.0 * std::hypot(v[0], v[1]) * step_ + kWakeMargin;
    const auto box = reach(moving_[m], travel);
    for (size_t k = 0; k < sleeping_.size();)
    {
      const auto& other = rest_box_[sleeping_[k]];
      if (box[0] > other[2] || other[0] > box[2] || box[1] > other[3] || other[1] > box[3])
      {
        ++k;
        continue;
      }
      const size_t woken = sleeping_[k];
      wake(woken);
      moving_.push_back(woken);
      sleeping_.erase(sleeping_.begin() + static_cast<long>(k));
    }
  }
}

void PhysicsWorld::readState(double* state) const
{
  for (const size_t i : dynamic_)
  {
    double* s = state + offset_[i];
    dBodyID b = bodies_[i];
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int k = 0; k < 3; ++k)
    {
      s[k] = p[k];
      s[7 + k] = v[k];
      s[10 + k] = w[k];
    }
    for (int k = 0; k < 4; ++k)
      s[3 + k] = q[k];
  }
  if (has_gripper_)
    state[13 * dynamic_.size()] = held_ ? static_cast<double>(*held_ + 1) : 0.0;
  state[stateDimension() - 1] = time_;
}

std::optional<size_t> PhysicsWorld::heldIn(const double* state) const
{
  if (!has_gripper_ || state[13 * dynamic_.size()] < 0.5)
    return std::nullopt;
  return static_cast<size_t>(std::lround(state[13 * dynamic_.size()])) - 1;
}

void PhysicsWorld::hold(std::optional<size_t> body)
{
  if (held_ != body)
  {
    if (held_)
    {
      dJointDestroy(grip_);
      grip_ = nullptr;
      dJointEnable(floor_joints_[*held_]);  // on the floor again: friction brakes it, its slider holds it
    }
    held_ = body;
    if (!held_)
      return;
    // grasped where it rested: awake from now on (writeState, which calls this before settle, may have left a body
    // that slept unmarked, but without its planar joint)
    const bool was_asleep = asleep_[*held_];
    wake(*held_);
    if (was_asleep)
    {
      if (const auto it = std::find(sleeping_.begin(), sleeping_.end(), *held_); it != sleeping_.end())
        sleeping_.erase(it);
      moving_.push_back(*held_);
    }
    dJointDisable(floor_joints_[*held_]);  // lifted: no floor friction, no slider
    grip_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(grip_, bodies_[robot_], bodies_[*held_]);
  }
  if (!held_)
    return;
  dJointSetFixed(grip_);  // the grip as the bodies stand now (a state may hold the body another way)
  resting_contacts_.clear();  // what the held body leans on as it stands: lifting it off there hits nothing
  dContactGeom contact;
  for (size_t i = 0; i < geoms_.size(); ++i)
    if (i != *held_ && i != robot_ && dCollide(geoms_[*held_], geoms_[i], 1, &contact, sizeof(dContactGeom)) > 0)
      resting_contacts_.push_back(i);
}

std::optional<size_t> PhysicsWorld::graspableBody() const
{
  if (!has_gripper_ || held_)
    return std::nullopt;
  const Pose2D robot = currentPose(robot_);
  PlanarBox reach = toWorld(robot, footprints_[robot_]);
  reach.hx += kGraspReach;
  reach.hy += kGraspReach;
  std::optional<size_t> nearest;
  double nearest_distance = 0.0;
  for (const size_t i : dynamic_)
  {
    if (i == robot_ || scene_.bodies[i].mass > max_payload_ ||
        2.0 * std::min(footprints_[i].hx, footprints_[i].hy) > max_grasp_width_)
      continue;
    const Pose2D pose = currentPose(i);
    if (!boxesOverlap(reach, toWorld(pose, footprints_[i])))
      continue;
    const double distance = std::hypot(pose.x - robot.x, pose.y - robot.y);
    if (!nearest || distance < nearest_distance)
    {
      nearest = i;
      nearest_distance = distance;
    }
  }
  return nearest;
}

void PhysicsWorld::grasp(size_t body)
{
  hold(body);
}

void PhysicsWorld::release()
{
  hold(std::nullopt);
}

void PhysicsWorld::poses(const double* state, std::vector<Pose2D>& out) const
{
  out.resize(scene_.bodies.size());
  for (size_t i = 0; i < scene_.bodies.size(); ++i)
  {
    if (offset_[i] < 0)
      out[i] = {scene_.bodies[i].x, scene_.bodies[i].y, scene_.bodies[i].yaw};
    else
    {
      const double* s = state + offset_[i];
      std::array<double, 4>& q = yaw_of_[i].first;
      if (std::memcmp(s + 3, q.data(), sizeof q) != 0)  // the same bits (a body at rest): the same yaw
      {
        std::copy(s + 3, s + 7, q.begin());
        yaw_of_[i].second = quaternionYaw(s + 3);
      }
      out[i] = {s[0], s[1], yaw_of_[i].second};
    }
  }
}

Pose2D PhysicsWorld::currentPose(size_t body) const
{
  if (!bodies_[body])
    return {scene_.bodies[body].x, scene_.bodies[body].y, scene_.bodies[body].yaw};
  const dReal* p = dBodyGetPosition(bodies_[body]);
  return {p[0], p[1], quaternionYaw(dBodyGetQuaternion(bodies_[body]))};
}

bool PhysicsWorld::step(double vx, double vy, const ContactPolicy& policy)
{
  dJointSetPlane2DXParam(robot_drive_, dParamVel, vx);
  dJointSetPlane2DYParam(robot_drive_, dParamVel, vy);
  dJointSetPlane2DAngleParam(robot_drive_, dParamVel, 0.0);
  policy_ = &policy;
  forbidden_contact_ = false;
  wakeNear();
  for (const size_t i : moving_)
    unstepped_[i] = 0;
  near_pairs_.clear();
  dSpaceCollide(space_, this, &PhysicsWorld::nearCallback);
  // The space hands out pairs in an order that depends on which geoms moved earlier, and QuickStep's
  // answer depends on the order of its contacts: sorted by body index, the next state depends on the
  // state alone, whatever was simulated before.
  std::sort(near_pairs_.begin(), near_pairs_.end());
  for (const auto& [a, b] : near_pairs_)
    collide(geoms_[a], geoms_[b]);
  dWorldQuickStep(world_, step_);
  dJointGroupEmpty(contacts_);
  time_ += step_;
  return !forbidden_contact_;
}

void PhysicsWorld::nearCallback(void* self, dGeomID a, dGeomID b)
{
  const auto index_a = reinterpret_cast<size_t>(dGeomGetData(a));
  const auto index_b = reinterpret_cast<size_t>(dGeomGetData(b));
  static_cast<PhysicsWorld*>(self)->near_pairs_.emplace_back(std::min(index_a, index_b), std::max(index_a, index_b));
}

void PhysicsWorld::collide(dGeomID a, dGeomID b)
{
  dBodyID body_a = dGeomGetBody(a);
  dBodyID body_b = dGeomGetBody(b);
  if (!body_a && !body_b)
    return;  // static against static: walls meeting at corners
  dContact contact[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
  if (n == 0)
    return;
  const auto index_a = reinterpret_cast<size_t>(dGeomGetData(a));
  const auto index_b = reinterpret_cast<size_t>(dGeomGetData(b));
  if (held_ && (index_a == robot_ || index_b == robot_) && (index_a == *held_ || index_b == *held_))
    return;  // the robot and the body it holds are one
  if (index_a == robot_ || index_b == robot_)
  {
    const size_t other = index_a == robot_ ? index_b : index_a;
    if (!policy_->allowed(other, *this))
      forbidden_contact_ = true;
  }
  else if (held_ && (index_a == *held_ || index_b == *held_))
  {
    const size_t other = index_a == *held_ ? index_b : index_a;
    if (!policy_->heldMayTouch(other) &&
        std::find(resting_contacts_.begin(), resting_contacts_.end(), other) == resting_contacts_.end())
      forbidden_contact_ = true;
  }
  for (int k = 0; k < n; ++k)
  {
    contact[k].surface.mode = dContactSoftCFM | dContactSoftERP | dContactApprox1;
    contact[k].surface.mu = scene_.physics.contact_friction;
    contact[k].surface.soft_cfm = cfm_;
    contact[k].surface.soft_erp = erp_;
    dJointID joint = dJointCreateContact(world_, contacts_, &contact[k]);
    dJointAttach(joint, body_a, body_b);
  }
}

}  // namespace ontological_planner::core
