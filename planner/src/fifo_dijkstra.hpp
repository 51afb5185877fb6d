// Dijkstra over a graph whose edges take one of a few fixed weights, as the
// reverse searches of H3 and RunBound are: one FIFO queue per weight. Nodes
// are settled in order of distance and every node relaxed along an edge of
// weight w gets the settled distance plus w, so each queue receives its keys
// in order and the least head is the least key: a step costs a look at each
// queue's head, no heap.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace mapfkc::planner {

template <std::size_t kWeights>
class FifoDijkstra {
 public:
  /// `dist` holds the distances, kInfinity where not reached yet; it is
  /// borrowed for the run.
  FifoDijkstra(std::vector<double>& dist, const std::array<double, kWeights>& weight)
      : dist_(dist), weight_(weight) {}

  /// A source, at distance 0 (before run()).
  void seed(int node) {
    dist_[static_cast<std::size_t>(node)] = 0.0;
    queue_[0].emplace_back(0.0, node);
  }

  /// Offers `node` the distance `from` + the weight of edge kind `edge`.
  void relax(int node, double from, std::size_t edge) {
    const double d = from + weight_[edge];
    if (d < dist_[static_cast<std::size_t>(node)]) {
      dist_[static_cast<std::size_t>(node)] = d;
      queue_[edge].emplace_back(d, node);
    }
  }

  /// Settles the nodes in order of distance; `settle(node, dist)` relaxes
  /// the node's neighbours.
  template <class Settle>
  void run(Settle&& settle) {
    for (;;) {
      std::size_t which = kWeights;
      for (std::size_t q = 0; q < kWeights; ++q) {
        if (head_[q] == queue_[q].size()) continue;
        if (which == kWeights || queue_[q][head_[q]].first < queue_[which][head_[which]].first)
          which = q;
      }
      if (which == kWeights) return;
      const auto [d, node] = queue_[which][head_[which]++];
      if (d > dist_[static_cast<std::size_t>(node)]) continue;  // settled earlier, shorter
      settle(node, d);
    }
  }

 private:
  std::vector<double>& dist_;
  std::array<double, kWeights> weight_;
  std::array<std::vector<std::pair<double, int>>, kWeights> queue_;
  std::array<std::size_t, kWeights> head_{};
};

}  // namespace mapfkc::planner
