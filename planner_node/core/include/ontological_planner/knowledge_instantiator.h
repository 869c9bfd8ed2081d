#ifndef ONTOLOGICAL_PLANNER_KNOWLEDGE_INSTANTIATOR_H
#define ONTOLOGICAL_PLANNER_KNOWLEDGE_INSTANTIATOR_H

#include "ontological_planner/knowledge_rules.h"

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief kappa of each situation as the first world to meet it was told, for the worlds of one request's threads.
 *
 * What the propagation reads of kappa (rules 4 to 6: region validity, effective classes, goal occupants) is
 * determined by the situation key alone without a gripper (KnowledgeInstantiator), so the worlds planning one
 * tree, or racing, need to ask the reasoner once per situation, not once each. Kept without clearing plans:
 * a plan depends on the poses it was asked at, and each instantiator that guides asks its own. Thread-safe.
 */
class SharedSituations
{
public:
  /** \brief The situation's kappa (no clearing plan), nullptr when no world has asked for it yet. */
  std::shared_ptr<const InstantiatedKnowledge> find(const std::string& situation) const;
  /** \brief Keeps kappa without its clearing plan for the situation, unless a world told it first. */
  void share(const std::string& situation, const InstantiatedKnowledge& kappa);

private:
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const InstantiatedKnowledge>> kappa_;
};

/**
 * \brief xi: computes the instantiated knowledge kappa of a world state by asking the reasoner.
 *
 * A reasoner round trip per propagation step would dominate planning, so answers are cached by the
 * discrete situation that determines them (which body overlaps which manipulation region of a
 * constraint-oriented body -- the only regions the rules consult --, which body overlaps the goal region);
 * the reasoner is asked again only when that situation changes. With a gripper the situation also holds
 * which body overlaps which grasp region and which body is held; the place regions of a situation are those
 * of its first world (a body the carried one shoves aside does not change them until the situation changes). In Verify mode the reasoner is asked
 * every time, as Algorithm 1 does, and its answer is returned; where the cache holds an answer for the
 * same situation, a disagreement is counted (Statistics::mismatches). Not thread-safe: one instantiator
 * per planning thread.
 *
 * The clearing plan is the one answer that depends on the poses beyond the situation (the reasoner plans from
 * them): a situation whose poses gave none while a body occupies the goal is asked again when met with a body
 * moved or turned by more than kReplanShift or kReplanTurn from every pose it was asked at, up to
 * kReplansPerSituation times; the first plan found holds for the situation from then on (the rest of its
 * kappa stays that of its first poses). A crate a push nudged into a corner of a region can leave one situation
 * without a plan at its first poses and with one at the next.
 */
class KnowledgeInstantiator
{
public:
  enum class Mode
  {
    Cached,
    Verify
  };

  /** \brief Counters of the reasoner traffic, and the time it took. */
  struct Statistics
  {
    size_t instantiations{0};
    size_t reasoner_queries{0};
    size_t cache_hits{0};
    size_t mismatches{0};
    double seconds{0.0};  ///< wall time spent in instantiate (situation, cache, reasoner)
    Statistics& operator+=(const Statistics& other);
  };

  /** reasoner_lock, when given, is held while the reasoner is asked (it holds one world): instantiators of
   *  planners racing in threads share it, and the reasoner with it. Without clearing_plans kappa holds no
   *  clearing plan (the guidance's alone; a world that only propagates for another's planner reads none) and
   *  the reasoner is not asked for one, its dearest answer. shared, when given (Cached mode, no gripper: the
   *  place regions depend on the poses), holds the situations other worlds have met: a situation found there is
   *  not asked again unless its clearing plan is needed (a body occupies the goal and clearing_plans). */
  KnowledgeInstantiator(Reasoner& reasoner, const Scene& scene, const AbstractKnowledge& knowledge, Mode mode,
                        std::mutex* reasoner_lock = nullptr, bool clearing_plans = true,
                        SharedSituations* shared = nullptr);

  /** \brief kappa for bodies at poses (indexed as Scene::bodies), the robot holding held. */
  std::shared_ptr<const InstantiatedKnowledge> instantiate(const std::vector<Pose2D>& poses,
                                                           std::optional<size_t> held = std::nullopt);

  /** \brief The discrete situation of poses, as a key: one character per region x body and per body (and the held body).
   * Computed again only where bodies moved since the last call (the same key as from scratch). */
  std::string situation(const std::vector<Pose2D>& poses, std::optional<size_t> held = std::nullopt) const;

  const Statistics& statistics() const { return statistics_; }

  static constexpr double kReplanShift = 0.05;  ///< m a body must have moved for a situation to be planned again
  static constexpr double kReplanTurn = 0.2;    ///< rad a body must have turned for the same
  static constexpr size_t kReplansPerSituation = 4;

private:
  /** situation() in key_, kept from call to call: a key without an allocation of its own. */
  const std::string& situationKey(const std::vector<Pose2D>& poses, std::optional<size_t> held) const;

  /** What the cache holds for a situation. */
  struct CachedSituation
  {
    std::shared_ptr<const InstantiatedKnowledge> kappa;
    /// the poses the reasoner found no clearing plan at while a body occupied the goal (empty once it found one)
    std::vector<std::vector<Pose2D>> unplanned_at;
  };

  /** kappa of poses from another world, nullptr unless shared_ has it and this instantiator needs no plan of it. */
  std::shared_ptr<const InstantiatedKnowledge> sharedAnswer(const std::string& situation) const;
  /** kappa of poses from the reasoner; plan_missing says that a body occupies the goal and no plan clears it. */
  std::shared_ptr<InstantiatedKnowledge> askReasoner(const std::vector<Pose2D>& poses, std::optional<size_t> held,
                                                     bool& plan_missing);
  /** True when the situation's plan is to be asked again at poses (see the class comment). */
  bool replanAt(const CachedSituation& cached, const std::vector<Pose2D>& poses) const;
  /** The body whose place regions kappa holds: the held one, the goal's object, or a pickable goal occupant. */
  std::optional<size_t> bodyToCarry(const InstantiatedKnowledge& kappa, std::optional<size_t> held) const;
  /** The clearing plan's steps on K's regions, each with what the later ones cost (empty for one step). */
  std::vector<PlannedPush> plannedPushes(const std::vector<ClearingStep>& steps) const;

  Reasoner& reasoner_;
  const Scene& scene_;
  const AbstractKnowledge& knowledge_;
  Mode mode_;
  std::mutex* reasoner_lock_;
  bool clearing_plans_;
  SharedSituations* shared_;
  std::vector<PlanarBox> body_boxes_local_;  ///< bounding box of each body in its own frame
  mutable std::vector<Pose2D> box_poses_;    ///< the pose each of world_boxes_ was computed for
  mutable std::vector<PlanarBox> world_boxes_;  ///< each body's box at box_poses_: bodies at rest keep theirs
  /// the regions the key has a row of: manipulation regions of constraint-oriented bodies, then grasp regions
  std::vector<const RegionModel*> key_rows_;
  mutable std::vector<PlanarBox> region_boxes_;  ///< per key row: its region's box at its body's box_poses_
  mutable std::vector<size_t> moved_;            ///< the bodies whose pose differs from box_poses_, this call
  mutable std::string key_;  ///< the last situationKey(), whose characters the next call keeps where nothing moved
  std::unordered_map<std::string, CachedSituation> cache_;
  Statistics statistics_;
};

}  // namespace ontological_planner::core

#endif
