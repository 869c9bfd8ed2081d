#ifndef ONTOLOGICAL_PLANNER_PHYSICS_WORLD_H
#define ONTOLOGICAL_PLANNER_PHYSICS_WORLD_H

#include "ontological_planner/abstract_knowledge.h"
#include "ontological_planner/planar_geometry.h"

#include <ode/ode.h>

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
/** \brief Decides, during a step, whether the robot may touch a body (the instantiated knowledge's rules). */
class ContactPolicy
{
public:
  virtual ~ContactPolicy() = default;
  /** \brief May the robot touch body (index into Scene::bodies) at the current poses of world? */
  virtual bool allowed(size_t body, const class PhysicsWorld& world) const = 0;
  /** \brief May the body the robot holds touch body? */
  virtual bool heldMayTouch(size_t body) const = 0;
};

/** \brief What the gripper does at the start of a control (the control's third value, when the robot has one). */
enum class GripperCommand
{
  Keep,
  Grasp,
  Release
};

/** \brief The command a control value stands for: above 1/3 grasp, below -1/3 release, keep in between. */
GripperCommand gripperCommandOf(double value);
/** \brief The control value of a command (the middle of its third of [-1, 1]). */
double gripperValueOf(GripperCommand command);

/**
 * \brief Whether ODE draws its random numbers (QuickStep's reordering of constraints) from a sequence of the
 * calling thread's (ode_random.cpp) rather than from its one global sequence: worlds stepped in several threads
 * then have the futures they would have alone. False only in a program that links libode before op_core.
 */
bool odeRandomPerThread();

/**
 * \brief The ODE world of a scene: planar dynamics, q_{t+1} = f(q_t, u_t).
 *
 * Anchored bodies are static geometry. Every other body moves in the plane with Coulomb floor friction
 * (joint motors with force limit mu*m*g): constraint-oriented bodies on a slider along their allowed
 * direction (the normal of their pushable parts), free ones on a planar joint; the robot is driven by a
 * commanded planar velocity reached with at most its maximum push force.
 *
 * A world state is a vector of stateDimension() doubles: per dynamic body position (3), quaternion (4),
 * linear (3) and angular (3) velocity, then, for a robot with a gripper, the held body (its index + 1, 0 for
 * none), then the time. writeState/readState copy it bit for bit.
 *
 * A robot with a gripper (AbstractKnowledge::canPick) may grasp a body it touches (within kGraspReach) whose
 * mass and narrower width are within the gripper's payload and span: the body is then lifted (its floor
 * friction and slider let go) and rigidly attached to the robot by a fixed joint; it moves with the robot,
 * collides with everything else and never sleeps. The policy decides which of its contacts are forbidden,
 * except with bodies it already touched in the state written (a crate grasped where it leans on a wall).
 * Release puts it down where it is.
 *
 * Bodies at rest sleep: writeState puts every dynamic body whose speeds in the state are at most
 * kRestSpeed to sleep (its body disabled, so that ODE does not integrate it, and its geometry out of the
 * collision space, so that neither the broad phase nor the solver pays for it) unless a moving body is
 * near; before every step a sleeping body is woken as soon as a moving one comes within reach of it in
 * that step (its footprint's box grown by twice its travel in a step plus kWakeMargin), and whoever is
 * woken wakes its neighbours the same way. Which bodies sleep depends on the state alone: the same state
 * has the same future. A body that slept since it was written keeps what ODE holds (writeState skips it).
 */
class PhysicsWorld
{
public:
  PhysicsWorld(const Scene& scene, const AbstractKnowledge& knowledge);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /** \brief Number of doubles of a world state. */
  size_t stateDimension() const { return 13 * dynamic_.size() + (has_gripper_ ? 2 : 1); }
  /** \brief Offset of a dynamic body's block in a state, or -1 for a static body. */
  int stateOffset(size_t body) const { return offset_[body]; }
  /** \brief The scene's initial state. */
  std::vector<double> initialState() const;

  void writeState(const double* state);
  void readState(double* state) const;
  /** \brief Planar poses of all bodies (Scene::bodies order) in a state. */
  void poses(const double* state, std::vector<Pose2D>& out) const;
  /** \brief Planar pose of a body in the ODE world now. */
  Pose2D currentPose(size_t body) const;

  /**
   * \brief Advances one integration step with robot velocity command (vx, vy).
   * \return false if the robot touched a body the policy forbids (the step still happened).
   */
  bool step(double vx, double vy, const ContactPolicy& policy);

  /** \brief Whether the robot has a gripper: then states record the held body. */
  bool hasGripper() const { return has_gripper_; }
  /** \brief The body the robot holds now, if any. */
  std::optional<size_t> held() const { return held_; }
  /** \brief The body the robot holds in a state, if any. */
  std::optional<size_t> heldIn(const double* state) const;
  /** \brief The body the robot could grasp now (touched, within the gripper's limits; the nearest), if any. */
  std::optional<size_t> graspableBody() const;
  /** \brief Attaches body to the robot (it must be graspableBody()). */
  void grasp(size_t body);
  /** \brief Puts the held body down where it is. */
  void release();

  double timeStep() const { return step_; }
  size_t robot() const { return robot_; }
  /** \brief How many dynamic bodies sleep now (at rest and out of reach of every moving body). */
  size_t sleepingBodies() const { return sleeping_.size(); }

  static constexpr double kRestSpeed = 1e-6;   ///< m/s and rad/s: at or below, a body in a state is at rest
  static constexpr double kWakeMargin = 0.02;  ///< m: how near a moving body must come to wake a sleeping one
  static constexpr double kGraspReach = 0.03;  ///< m: gap between the robot's and a body's footprints that still counts as touching

private:
  /** The ODE world: no gravity (planar), the scene's CFM, ERP and QuickStep iterations. */
  void createWorld();
  /** The collision geometry of body i at its start pose. */
  dGeomID createBodyGeom(size_t i);
  /** The rigid body of a non-anchored body i, attached to its geometry. */
  dBodyID createDynamicBody(size_t i, dGeomID geom);
  /** mu * m * g of body i: what the floor's friction can hold. */
  double slideForce(size_t i) const;
  /** A constraint-oriented body: a slider along the face normal of a pushable part, braked by friction. */
  void constrainToSlide(size_t i, dBodyID body, const RegionModel& pushable);
  /** The robot: planar motors that reach the commanded velocity with at most max_push_force. */
  void driveRobot(dBodyID body, double max_push_force);
  /** A free body: planar motors braked by the floor's friction. */
  void letSlideFreely(size_t i, dBodyID body);
  /** Body i goes to sleep: ODE's world forgets a free body's planar joint (its step walks every joint). */
  void putToSleep(size_t i);
  /** Body i wakes: back in ODE's step and broad phase, a free body with its planar joint made again. */
  void wake(size_t i);
  /** Attaches (or, with nullopt, lets go) the held body at the bodies' current poses. */
  void hold(std::optional<size_t> body);
  /** The world box (x_min, y_min, x_max, y_max) of dynamic body i's footprint now, grown by margin. */
  std::array<double, 4> reach(size_t i, double margin) const;
  /** Puts the bodies at rest to sleep, then wakes those near the moving ones. */
  void settle();
  /** Wakes every sleeping body within reach of a moving one in the coming step, and their neighbours. */
  void wakeNear();
  /** Collects the broad phase's candidate pairs into near_pairs_, as body indices, lower first. */
  static void nearCallback(void* self, dGeomID a, dGeomID b);
  void collide(dGeomID a, dGeomID b);

  const Scene& scene_;
  size_t robot_;
  double step_, cfm_, erp_;
  dWorldID world_{nullptr};
  dThreadingImplementationID threading_{nullptr};  ///< the world's own (ODE's default is shared by all worlds)
  dSpaceID space_{nullptr};
  dJointGroupID contacts_{nullptr};
  dJointID robot_drive_{nullptr};
  bool has_gripper_{false};
  double max_payload_{0.0}, max_grasp_width_{0.0};
  std::optional<size_t> held_;
  dJointID grip_{nullptr};            ///< the fixed joint robot - held body
  /// bodies the held body touched in the state written (or when grasped): it leans on them, and touching them
  /// is not a new contact; any other contact the policy forbids is
  std::vector<size_t> resting_contacts_;
  /// per scene body: its slider or planar joint (nullptr when static, and for a free body asleep)
  std::vector<dJointID> floor_joints_;
  std::vector<char> slides_freely_;  ///< per scene body: a free body (its floor joint is letSlideFreely's)
  std::vector<dBodyID> bodies_;  ///< per scene body (nullptr when static)
  std::vector<dGeomID> geoms_;
  std::vector<std::pair<size_t, size_t>> near_pairs_;  ///< this step's candidate pairs (scene body indices)
  std::vector<size_t> dynamic_;  ///< scene indices of dynamic bodies
  std::vector<size_t> moving_;    ///< dynamic bodies awake now (the robot always)
  std::vector<size_t> sleeping_;  ///< dynamic bodies asleep now
  std::vector<char> asleep_;      ///< per scene body: asleep now
  std::vector<std::array<double, 4>> rest_box_;  ///< per scene body: reach(i, 0) when it fell asleep
  /// per scene body: the quaternion poses() last read for it, and its yaw
  mutable std::vector<std::pair<std::array<double, 4>, double>> yaw_of_;
  std::vector<PlanarBox> footprints_;                ///< per scene body
  /** Per scene body: the state block last written to it, and whether ODE has not stepped it since (it
   *  slept): then writing the same block again would change nothing, and writeState leaves it alone. */
  std::vector<std::array<double, 13>> written_;
  std::vector<char> unstepped_;
  std::vector<int> offset_;
  double time_{0.0};
  const ContactPolicy* policy_{nullptr};
  bool forbidden_contact_{false};
};

}  // namespace ontological_planner::core

#endif
