#pragma once
// Exact, deterministic nearest neighbours for Dubins distances.
//
// OMPL 1.5 picks NearestNeighborsSqrtApprox for non-metric spaces such as Dubins (an
// approximation that inspects only sqrt(n) elements), and GNAT relies on the triangle
// inequality, which the asymmetric Dubins distance breaks, and draws random pivots from an
// unseeded generator. This structure is exact and deterministic. A Dubins path is never
// shorter than the straight line between its ends, nor than radius * |heading change| (it
// turns through at least that angle at curvature <= 1 / radius), so the larger of the two is
// a lower bound of the Dubins distance, and an element whose bound already exceeds the best
// Dubins distance found so far cannot be nearer. Elements are OMPL motions whose `state` is
// an SE2 state.
#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>
#include <vector>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

namespace usv::planner {

template <typename Element>
class PlanarBoundNearestNeighbors : public ompl::NearestNeighbors<Element> {
 public:
  /// The turning radius of the Dubins space (0: use the planar bound alone).
  void set_turn_radius(double radius_m) { turn_radius_m_ = radius_m; }
  /// Bounded effort: evaluate the Dubins distance only for the `factor * k` elements with
  /// the lowest bounds (0: all that the bound cannot exclude, i.e. exact). The answer is
  /// still exact whenever the k-th distance found does not exceed the next bound; otherwise
  /// it is the best among the candidates (an approximation, like OMPL's own default for
  /// Dubins spaces, but deterministic and guided by the bound).
  void set_candidate_factor(std::size_t factor) { candidate_factor_ = factor; }

  bool reportsSortedResults() const override { return true; }
  void clear() override {
    elements_.clear();
    xs_.clear();
    ys_.clear();
    headings_.clear();
  }
  void add(const Element& element) override {
    const auto* se2 = element->state->template as<ompl::base::SE2StateSpace::StateType>();
    elements_.push_back(element);
    xs_.push_back(se2->getX());
    ys_.push_back(se2->getY());
    headings_.push_back(se2->getYaw());
  }
  bool remove(const Element& element) override {
    for (std::size_t i = elements_.size(); i-- > 0;) {
      if (elements_[i] == element) {
        elements_.erase(elements_.begin() + static_cast<std::ptrdiff_t>(i));
        xs_.erase(xs_.begin() + static_cast<std::ptrdiff_t>(i));
        ys_.erase(ys_.begin() + static_cast<std::ptrdiff_t>(i));
        headings_.erase(headings_.begin() + static_cast<std::ptrdiff_t>(i));
        return true;
      }
    }
    return false;
  }
  std::size_t size() const override { return elements_.size(); }
  void list(std::vector<Element>& out) const override { out = elements_; }

  Element nearest(const Element& query) const override {
    if (elements_.empty()) throw ompl::Exception("no elements in the nearest-neighbour structure");
    planar_distances(query);
    // Start from the planar nearest: its Dubins distance is usually close to the answer, so
    // most elements are pruned by the bound without a Dubins evaluation.
    std::size_t best = 0;
    for (std::size_t i = 1; i < planar_.size(); ++i) {
      if (planar_[i] < planar_[best]) best = i;
    }
    double best_distance = distance(best, query);
    const std::vector<std::size_t>& candidates = lowest_bounds(candidate_factor_);
    for (std::size_t i : candidates) {
      if (i == best || planar_[i] >= best_distance) continue;
      const double d = distance(i, query);
      if (d < best_distance || (d == best_distance && i < best)) {
        best_distance = d;
        best = i;
      }
    }
    return elements_[best];
  }

  void nearestK(const Element& query, std::size_t k, std::vector<Element>& out) const override {
    out.clear();
    if (k == 0 || elements_.empty()) return;
    planar_distances(query);
    // Seed with the k lowest bounds, then scan the rest against the k-th best distance.
    std::vector<std::size_t> order = lowest_bounds(candidate_factor_ * k);
    const std::size_t seeds = std::min(k, order.size());
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(seeds - 1),
                     order.end(), [&](std::size_t a, std::size_t b) {
                       return planar_[a] < planar_[b] || (planar_[a] == planar_[b] && a < b);
                     });
    using Entry = std::pair<double, std::size_t>;  // (Dubins distance, index): max-heap
    std::priority_queue<Entry> heap;
    for (std::size_t s = 0; s < seeds; ++s) heap.push({distance(order[s], query), order[s]});
    for (std::size_t s = seeds; s < order.size(); ++s) {
      const std::size_t i = order[s];
      if (heap.size() == k && planar_[i] > heap.top().first) continue;
      const Entry entry{distance(i, query), i};
      if (heap.size() < k) {
        heap.push(entry);
      } else if (entry < heap.top()) {
        heap.pop();
        heap.push(entry);
      }
    }
    std::vector<Entry> sorted;
    while (!heap.empty()) {
      sorted.push_back(heap.top());
      heap.pop();
    }
    for (auto it = sorted.rbegin(); it != sorted.rend(); ++it) out.push_back(elements_[it->second]);
  }

  void nearestR(const Element& query, double radius, std::vector<Element>& out) const override {
    out.clear();
    planar_distances(query);
    std::vector<std::pair<double, std::size_t>> within;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      if (planar_[i] > radius) continue;
      const double d = distance(i, query);
      if (d <= radius) within.push_back({d, i});
    }
    std::sort(within.begin(), within.end());
    for (const auto& entry : within) out.push_back(elements_[entry.second]);
  }

 private:
  /// Dubins distance from element i to the query (OMPL's convention: element first).
  double distance(std::size_t i, const Element& query) const {
    return ompl::NearestNeighbors<Element>::distFun_(elements_[i], query);
  }
  /// Indices of the `count` elements with the lowest bounds (all of them for count 0 or
  /// count >= size), in index order beyond that selection.
  const std::vector<std::size_t>& lowest_bounds(std::size_t count) const {
    std::vector<std::size_t>& order = order_;
    order.resize(elements_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (count == 0 || count >= order.size()) return order;
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count - 1),
                     order.end(), [&](std::size_t a, std::size_t b) {
                       return planar_[a] < planar_[b] || (planar_[a] == planar_[b] && a < b);
                     });
    order.resize(count);
    return order;
  }

  void planar_distances(const Element& query) const {
    const auto* se2 = query->state->template as<ompl::base::SE2StateSpace::StateType>();
    planar_.resize(elements_.size());
    constexpr double kPi = 3.14159265358979323846;
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      const double dx = xs_[i] - se2->getX();
      const double dy = ys_[i] - se2->getY();
      double turn = std::abs(se2->getYaw() - headings_[i]);  // yaws lie in [-pi, pi]
      if (turn > kPi) turn = 2.0 * kPi - turn;
      planar_[i] = std::max(std::sqrt(dx * dx + dy * dy), turn_radius_m_ * turn);
    }
  }

  std::vector<Element> elements_;
  std::vector<double> xs_;
  std::vector<double> ys_;
  std::vector<double> headings_;
  double turn_radius_m_ = 0.0;
  std::size_t candidate_factor_ = 0;
  mutable std::vector<std::size_t> order_;  // candidate indices for one query (scratch)
  mutable std::vector<double> planar_;      // lower bounds for one query (scratch)
};

}  // namespace usv::planner
