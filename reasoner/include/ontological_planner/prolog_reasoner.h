#ifndef ONTOLOGICAL_PLANNER_PROLOG_REASONER_H
#define ONTOLOGICAL_PLANNER_PROLOG_REASONER_H

#include "ontological_planner/prolog_engine.h"
#include "ontological_planner/reasoner.h"

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief The reasoner in process: the Prolog modules of reasoner/ over the OWL files, called directly.
 *
 * Used by the reasoner node behind its services, and by tests and benchmarks of the core.
 * The query methods take optional filters (empty = any), like the typed services.
 */
class PrologReasoner : public Reasoner
{
public:
  /**
   * \brief Loads the Prolog modules in module_dir (reasoner/) and the TBox files.
   * \throws ReasonerError naming the file that could not be loaded.
   */
  PrologReasoner(const std::string& module_dir, const std::vector<std::string>& tbox_files);

  void loadScene(const std::string& owl_file) override;
  void updateWorld(const WorldFacts& world) override;
  std::vector<ObjectClass> objectClassification() override { return objectClassification("", "", ""); }
  std::vector<ObjectAction> actionTypes() override { return actionTypes("", "", ""); }
  std::vector<ManipulationRegion> manipulationRegions() override;
  std::vector<ManipulationRegion> graspRegions() override;
  std::vector<PlaceRegion> placeRegionsOf(const std::string& object) override;
  std::vector<std::string> goalOccupants() override;
  std::vector<RegionValidity> validRegions() override { return validRegions("", "", ""); }
  std::vector<RegionValidity> validRegionsOf(const std::string& object) override
  {
    return validRegions(object, "", "");
  }
  TaskKnowledge taskKnowledge() override;
  std::vector<EffectiveClass> effectiveClassOf(const std::string& object) override
  {
    return effectiveClasses(object, "");
  }
  std::vector<GoalInfeasibility> goalInfeasibility() override;
  std::vector<ClearingStep> clearingPlan() override;

  /** \brief object_classification/3 with each argument bound when non-empty. */
  std::vector<ObjectClass> objectClassification(const std::string& object, const std::string& object_type,
                                                const std::string& manip_type);
  /** \brief action_type/3 with each argument bound when non-empty. */
  std::vector<ObjectAction> actionTypes(const std::string& object, const std::string& element,
                                        const std::string& action);
  /** \brief determine_goal_region/1 ("null" when free), with the argument bound when non-empty. */
  std::vector<std::string> determineGoalRegion(const std::string& object);
  /** \brief valid_region/3 with each argument bound when non-empty ("true"/"false" for the validity). */
  std::vector<RegionValidity> validRegions(const std::string& object, const std::string& element,
                                             const std::string& valid);
  /** \brief effective_class/3 with each argument bound when non-empty. */
  std::vector<EffectiveClass> effectiveClasses(const std::string& object, const std::string& effective_class);
  /** \brief Name of the loaded scene ("" when none). */
  std::string sceneName();

private:
  /** Sends only the poses that differ from sent_'s; false when the world is no longer the one sent (unchanged). */
  bool moveBodies(const WorldFacts& world);

  PrologEngine& engine_;
  std::mutex world_mutex_;
  std::optional<WorldFacts> sent_;  ///< the world the reasoner holds, as this object last sent it
  int64_t sent_generation_ = 0;     ///< its number (world_state:replace_world/2, move_bodies/3)
};

}  // namespace ontological_planner::core

#endif
