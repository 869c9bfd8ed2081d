#ifndef ONTOLOGICAL_PLANNER_PLAN_PROGRESS_H
#define ONTOLOGICAL_PLANNER_PLAN_PROGRESS_H

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <string>

namespace ontological_planner::core
{
/**
 * \brief What a plan in progress has done so far, for whoever reports on it from another thread (the planner
 * node's action feedback). The planning thread writes it (MotionPlanner, KnowledgeGoal); any thread reads a
 * snapshot. Thread-safe; counting a state costs one relaxed atomic increment.
 */
class PlanProgress
{
public:
  struct Snapshot
  {
    bool planning{false};  ///< the tree is growing
    double elapsed{0.0};   ///< s since the tree began to grow
    unsigned int tree_states{0};  ///< states added to the tree (OMPL's planners test each against the goal)
    double best_goal_distance{std::numeric_limits<double>::infinity()};  ///< lowest goal distance so far
    std::string manipulation_step;  ///< what the guidance leads to in the best state so far
  };

  /** \brief The tree begins to grow now. */
  void started()
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    start_ = std::chrono::steady_clock::now();
    planning_ = true;
  }
  /** \brief The tree stopped growing (solution, time limit or cancellation). */
  void finished()
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    elapsed_at_finish_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    planning_ = false;
  }
  /** \brief One more state in the tree. */
  void stateAdded() { tree_states_.fetch_add(1, std::memory_order_relaxed); }
  /** \brief True when distance is lower than the best so far (then call improved). */
  bool improves(double distance) const { return distance < best_distance_.load(std::memory_order_relaxed); }
  /** \brief A state with a lower goal distance, and the step the guidance leads to there. */
  void improved(double distance, std::string step)
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    best_distance_.store(distance, std::memory_order_relaxed);
    step_ = std::move(step);
  }

  Snapshot snapshot() const
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    Snapshot s;
    s.planning = planning_;
    s.elapsed = planning_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()
                          : elapsed_at_finish_;
    s.tree_states = tree_states_.load(std::memory_order_relaxed);
    s.best_goal_distance = best_distance_.load(std::memory_order_relaxed);
    s.manipulation_step = step_;
    return s;
  }

private:
  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  bool planning_{false};
  double elapsed_at_finish_{0.0};
  std::atomic<unsigned int> tree_states_{0};
  std::atomic<double> best_distance_{std::numeric_limits<double>::infinity()};
  std::string step_;
};

}  // namespace ontological_planner::core

#endif
