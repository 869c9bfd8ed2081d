#ifndef ONTOLOGICAL_PLANNER_PLANAR_NEAREST_NEIGHBORS_H
#define ONTOLOGICAL_PLANNER_PLANAR_NEAREST_NEIGHBORS_H

#include "ontological_planner/world_state_space.h"

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ontological_planner::core
{
/**
 * \brief Exact nearest neighbours of tree states under WorldStateSpace::distance, by a scan of the planar
 * coordinates that differ between them.
 *
 * The distance sums the squared planar offsets of every dynamic body, but in a tree most bodies never move: a
 * coordinate that every stored state holds at the value of the first one adds the same to each distance, so a
 * query adds it once, and the scan runs over the other coordinates only, stored a column each (the robot's, the
 * pushed bodies'). The candidates this ranks first (within a relative 1e-9 of the boundary, for the rounding of
 * another order of summation) are ranked again by the distance function the planner set, so the answers are those
 * of any exact structure, OMPL's GNAT among them. Queries read scratch memory: one thread at a time.
 */
template <typename T>
class PlanarNearestNeighbors : public ompl::NearestNeighbors<T>
{
public:
  using StateOf = std::function<const ompl::base::State*(const T&)>;

  /** \brief Over the planar coordinates of space; state_of: an element's state. */
  PlanarNearestNeighbors(const WorldStateSpace& space, StateOf state_of) : state_of_(std::move(state_of))
  {
    for (const unsigned int x : space.planarOffsets())
      for (const unsigned int offset : {x, x + 1})
        dimensions_.push_back({offset});
  }

  void clear() override
  {
    ++version_;
    elements_.clear();
    slots_.clear();
    columns_.clear();
    for (Dimension& d : dimensions_)
      d.column = kNoColumn;
  }

  bool reportsSortedResults() const override { return true; }

  void add(const T& data) override
  {
    ++version_;
    const double* v = stateValues(state_of_(data));
    if (elements_.empty())
      for (Dimension& d : dimensions_)
        d.first = v[d.offset];
    for (size_t i = 0; i < dimensions_.size(); ++i)
    {
      Dimension& d = dimensions_[i];
      if (d.column == kNoColumn && v[d.offset] != d.first)
      {
        d.column = columns_.size();
        columns_.push_back({i, std::vector<double>(elements_.size(), d.first)});
      }
    }
    for (Column& c : columns_)
      c.values.push_back(v[dimensions_[c.dimension].offset]);
    slots_[data] = elements_.size();
    elements_.push_back(data);
  }

  void add(const std::vector<T>& data) override
  {
    for (const T& d : data)
      add(d);
  }

  bool remove(const T& data) override
  {
    const auto found = slots_.find(data);
    if (found == slots_.end())
      return false;
    ++version_;
    const size_t slot = found->second;
    const size_t last = elements_.size() - 1;
    slots_.erase(found);
    if (slot != last)
    {
      elements_[slot] = elements_[last];
      slots_[elements_[slot]] = slot;
      for (Column& c : columns_)
        c.values[slot] = c.values[last];
    }
    elements_.pop_back();
    for (Column& c : columns_)
      c.values.pop_back();
    return true;
  }

  T nearest(const T& data) const override
  {
    if (elements_.empty())
      throw std::runtime_error("PlanarNearestNeighbors: nearest asked of no elements");
    squaredDistances(data);
    rankExactly(data, kthSquared(1));
    return elements_[ranked_.front().second];
  }

  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override
  {
    nbh.clear();
    if (k == 0 || elements_.empty())
      return;
    squaredDistances(data);
    rankExactly(data, kthSquared(k));
    for (size_t i = 0; i < ranked_.size() && i < k; ++i)
      nbh.push_back(elements_[ranked_[i].second]);
  }

  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override
  {
    nbh.clear();
    if (elements_.empty())
      return;
    squaredDistances(data);
    rankExactly(data, radius * radius);
    for (const auto& [distance, slot] : ranked_)
      if (distance <= radius)
        nbh.push_back(elements_[slot]);
  }

  /** \brief The nearest element that accept takes, as the first such in the answers of nearestK with a k large
   * enough (ranked as nearestK ranks them): one scan instead of one per k tried; none where accept takes none. */
  std::optional<T> nearestAccepted(const T& data, const std::function<bool(const T&)>& accept) const
  {
    if (elements_.empty())
      return std::nullopt;
    squaredDistances(data);
    std::optional<double> bound;  // the least squared sum of an accepted element
    for (size_t i = 0; i < squared_.size(); ++i)
      if ((!bound || squared_[i] < *bound) && accept(elements_[i]))
        bound = squared_[i];
    if (!bound)
      return std::nullopt;
    rankExactly(data, *bound);
    for (const auto& ranked : ranked_)
      if (accept(elements_[ranked.second]))
        return elements_[ranked.second];
    return std::nullopt;
  }

  std::size_t size() const override { return elements_.size(); }

  void list(std::vector<T>& data) const override { data = elements_; }

private:
  static constexpr size_t kNoColumn = static_cast<size_t>(-1);
  static constexpr double kRoundingMargin = 1e-9;

  struct Dimension
  {
    unsigned int offset;      ///< in the state's values
    double first{0.0};        ///< the value of the first element added
    size_t column{kNoColumn};  ///< where the elements' values differ from first: their column
  };
  struct Column
  {
    size_t dimension;
    std::vector<double> values;  ///< one per element, in slot order
  };

  /** squared_[slot]: the squared distance from data's state to the element's, summed column by column; kept from
   * the query before where its state's planar coordinates and the elements are the same (a selection asks the
   * radius and then the nearest accepted). */
  void squaredDistances(const T& data) const
  {
    const double* q = stateValues(state_of_(data));
    bool same_query = squared_version_ == version_;
    last_query_.resize(dimensions_.size());
    for (size_t i = 0; i < dimensions_.size(); ++i)
    {
      same_query = same_query && last_query_[i] == q[dimensions_[i].offset];
      last_query_[i] = q[dimensions_[i].offset];
    }
    if (same_query)
      return;
    squared_version_ = version_;
    double same = 0.0;  // the coordinates every element holds at first
    for (const Dimension& d : dimensions_)
      if (d.column == kNoColumn)
        same += (q[d.offset] - d.first) * (q[d.offset] - d.first);
    squared_.assign(elements_.size(), same);
    double* sum = squared_.data();
    const size_t n = elements_.size();
    for (const Column& c : columns_)
    {
      const double qc = q[dimensions_[c.dimension].offset];
      const double* values = c.values.data();
      for (size_t i = 0; i < n; ++i)
        sum[i] += (qc - values[i]) * (qc - values[i]);
    }
  }

  /** The k-th smallest of squared_ (the largest where fewer), k >= 1. */
  double kthSquared(std::size_t k) const
  {
    if (k == 1)
      return *std::min_element(squared_.begin(), squared_.end());
    kth_.assign(squared_.begin(), squared_.end());
    const auto kth = kth_.begin() + static_cast<std::ptrdiff_t>(std::min(k, kth_.size()) - 1);
    std::nth_element(kth_.begin(), kth, kth_.end());
    return *kth;
  }

  /** ranked_: the elements whose squared sum is within bound (and the rounding margin), by the exact distance
   * (then by slot). */
  void rankExactly(const T& data, double bound) const
  {
    const double limit = bound * (1.0 + kRoundingMargin) + kRoundingMargin;
    ranked_.clear();
    for (size_t i = 0; i < squared_.size(); ++i)
      if (squared_[i] <= limit)
        ranked_.emplace_back(this->distFun_(data, elements_[i]), i);
    std::sort(ranked_.begin(), ranked_.end());
  }

  StateOf state_of_;
  std::vector<Dimension> dimensions_;
  std::vector<Column> columns_;
  std::vector<T> elements_;
  std::unordered_map<T, size_t> slots_;
  uint64_t version_{0};  ///< counts the changes of the elements
  mutable std::vector<double> squared_;
  mutable uint64_t squared_version_{~uint64_t{0}};  ///< the elements' version squared_ was summed for
  mutable std::vector<double> last_query_;         ///< the planar coordinates squared_ was summed from
  mutable std::vector<double> kth_;
  mutable std::vector<std::pair<double, size_t>> ranked_;
};

/**
 * \brief The nearest element of nn that accept takes, none where it takes none: PlanarNearestNeighbors's one scan,
 * else the first accepted of nearestK for k = 1, 6, 11, ... (OMPL's SST asks any structure so).
 */
template <typename T>
std::optional<T> nearestAccepted(const ompl::NearestNeighbors<T>& nn, const T& data,
                                 const std::function<bool(const T&)>& accept)
{
  if (const auto* planar = dynamic_cast<const PlanarNearestNeighbors<T>*>(&nn))
    return planar->nearestAccepted(data, accept);
  std::vector<T> near;
  for (std::size_t k = 1; k <= nn.size() + 4; k += 5)
  {
    nn.nearestK(data, k, near);
    for (const T& candidate : near)
      if (accept(candidate))
        return candidate;
  }
  return std::nullopt;
}

/**
 * \brief The nearest-neighbour structure of planner's tree of Motion: PlanarNearestNeighbors over a
 * WorldStateSpace (its motions' states: motion->state), else OMPL's default for planner.
 *
 * OMPL's default structure there, a GNAT, takes the next seed of OMPL's seed sequence for its pivots; the planar
 * structure takes it too (and uses none of its numbers), so the random generators made after it, and the trees, get
 * the seeds they had with the GNAT.
 */
template <typename Motion>
std::shared_ptr<ompl::NearestNeighbors<Motion*>> treeNearestNeighbors(const ompl::base::Planner* planner)
{
  const auto* space = dynamic_cast<const WorldStateSpace*>(planner->getSpaceInformation()->getStateSpace().get());
  if (!space)
    return std::shared_ptr<ompl::NearestNeighbors<Motion*>>(
        ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(planner));
  const ompl::RNG gnat_seed;
  return std::make_shared<PlanarNearestNeighbors<Motion*>>(*space, [](Motion* const& m) { return m->state; });
}

}  // namespace ontological_planner::core

#endif
